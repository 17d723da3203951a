# A fuzzing build (DENSECORR_FUZZ, clang) builds the libFuzzer harnesses only.
if(DENSECORR_FUZZ)
  add_subdirectory(Fuzz)
  return()
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

# Real meshes for the tests: CGAL's demo meshes, in the repository
# (Testing/Data/cgal, see its LICENSE.md), so that testing needs no network
# and no package manager.
set(densecorr_cgal_meshes "${CMAKE_CURRENT_SOURCE_DIR}/Data/cgal")

set(densecorr_test_environment
  "DENSECORR_CGAL_MESHES=${densecorr_cgal_meshes}"
  "DENSECORR_DATA=${PROJECT_SOURCE_DIR}/Data"
  "DENSECORR_TESTING_DATA=${CMAKE_CURRENT_SOURCE_DIR}/Data"
  "DENSECORR_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/Output")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Output")
# In a sanitizer build (DENSECORR_SANITIZE) our own, sanitized executables run
# with leak checks on (densecorr_sanitized_test_environment); the Python and
# pvbatch tests get the runtimes preloaded further down.
set(densecorr_sanitized_test_environment
  ${densecorr_test_environment} ${DENSECORR_SANITIZER_ENVIRONMENT})

add_library(DenseCorrTestSupport INTERFACE)
target_include_directories(DenseCorrTestSupport INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/Support")
target_link_libraries(DenseCorrTestSupport INTERFACE DenseCorr::Core GTest::gtest GTest::gtest_main)

# densecorr_add_gtest(<name> SOURCES <file>... [LIBRARIES <target>...])
# One GoogleTest program per tested area; every test case becomes a ctest test.
function(densecorr_add_gtest name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE DenseCorrTestSupport ${arg_LIBRARIES})
  # gtest_discover_tests keeps only the first entry of an ENVIRONMENT list, so
  # the environment is set by running each test through `cmake -E env`.
  set_target_properties(${name} PROPERTIES
    CROSSCOMPILING_EMULATOR "${CMAKE_COMMAND};-E;env;${densecorr_sanitized_test_environment}")
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES
      LABELS "cxx")
endfunction()

add_subdirectory(Core)
if(NOT DENSECORR_CORE_ONLY)
  add_subdirectory(Filters)
  add_subdirectory(Apps)
endif()
# The harnesses of Testing/Fuzz as plain programs over their seed corpora
# (tests Fuzz.<target>.corpus, label "fuzz"): CI's fuzzing regression run.
add_subdirectory(Fuzz)
# /usr/bin/python3 and pvbatch are not sanitized but load our sanitized
# libraries: they need the sanitizer runtimes preloaded (empty otherwise).
list(APPEND densecorr_test_environment ${DENSECORR_SANITIZER_PRELOAD_ENVIRONMENT})
if(DENSECORR_WRAP_PYTHON)
  add_subdirectory(Python)
endif()
if(DENSECORR_USE_PARAVIEW)
  add_subdirectory(ParaView)
endif()
if(DENSECORR_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()
