# Sanitizer and fuzzing builds (issue 11), included by the top-level
# CMakeLists.txt before any project target is defined, so that the flags below
# reach every target of the project (Core, the VTK modules, the wrapping, the
# apps and the tests) and nothing else: VTK, CGAL's libraries, OpenBLAS, ...
# stay as Debian built them, uninstrumented.
#
#   DENSECORR_SANITIZE=address,undefined   (any -fsanitize= list, gcc or clang)
#     -fsanitize=<list> -fno-omit-frame-pointer on compile and link lines, and
#     -fno-sanitize-recover=undefined so that a UBSan report fails the test.
#   DENSECORR_FUZZ=ON   (clang only)
#     project code gets -fsanitize=fuzzer-no-link,address,undefined (coverage
#     for libFuzzer); the harnesses of Testing/Fuzz link with
#     -fsanitize=fuzzer,address,undefined (DENSECORR_FUZZ_LINK_FLAGS).

set(DENSECORR_SANITIZE "" CACHE STRING
  "Sanitizers for project code, as for -fsanitize= (e.g. address,undefined); empty: none")
option(DENSECORR_FUZZ
  "Build the libFuzzer harnesses of Testing/Fuzz (clang; project code with ASan, UBSan and coverage)" OFF)

# Both "address,undefined" and the CMake list "address;undefined" are accepted.
string(REPLACE ";" "," densecorr_sanitize "${DENSECORR_SANITIZE}")
string(STRIP "${densecorr_sanitize}" densecorr_sanitize)
if(densecorr_sanitize MATCHES "^(OFF|off|NO|no|FALSE|false|0)$")
  set(densecorr_sanitize "")
endif()

if(DENSECORR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DENSECORR_FUZZ needs clang (libFuzzer), e.g. "
      "CC=clang-14 CXX=clang++-14 cmake -DDENSECORR_FUZZ=ON ...; found ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(densecorr_sanitize)
    message(FATAL_ERROR "DENSECORR_FUZZ already builds with address,undefined; "
      "leave DENSECORR_SANITIZE empty")
  endif()
  set(densecorr_sanitize "address,undefined")
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(DENSECORR_FUZZ_LINK_FLAGS -fsanitize=fuzzer,address,undefined)
endif()

if(densecorr_sanitize)
  if(CMAKE_VERSION VERSION_LESS 3.18)
    message(FATAL_ERROR "sanitizer builds need CMake >= 3.18 (densecorr_sanitizer_exceptions)")
  endif()
  add_compile_options(-fsanitize=${densecorr_sanitize} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${densecorr_sanitize})
  if(densecorr_sanitize MATCHES "undefined")
    # UBSan only prints and goes on by default: make each report an abort.
    add_compile_options(-fno-sanitize-recover=undefined)
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      # The vptr check compares type_info of classes whose key function lives
      # in gcc-built VTK; clang cannot link its own UBSan C++ runtime into
      # shared libraries either. It gives false reports there: off.
      add_compile_options(-fno-sanitize=vptr)
    endif()
  endif()
  message(STATUS "densecorr: sanitizers ${densecorr_sanitize} on project code")
endif()
set(DENSECORR_SANITIZERS "${densecorr_sanitize}")

# The environment a test needs when a process that is not itself sanitized
# (/usr/bin/python3, pvbatch) loads our sanitized libraries: the runtimes
# preloaded, leak checks off (CPython and VTK's Python keep memory on purpose
# until exit).
set(DENSECORR_SANITIZER_PRELOAD_ENVIRONMENT "")
# Options every test of a sanitized build runs with. Leak reports are on for
# our own executables; lsan.supp names the third-party leaks it ignores.
set(DENSECORR_SANITIZER_ENVIRONMENT "")
if(densecorr_sanitize)
  set(densecorr_ubsan_options "print_stacktrace=1:halt_on_error=1")
  set(densecorr_asan_options "strict_string_checks=1:check_initialization_order=1")
  set(DENSECORR_SANITIZER_ENVIRONMENT
    "ASAN_OPTIONS=${densecorr_asan_options}:detect_leaks=1"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan.supp:print_suppressions=0"
    "UBSAN_OPTIONS=${densecorr_ubsan_options}")
  set(densecorr_runtimes "")
  if(densecorr_sanitize MATCHES "address")
    list(APPEND densecorr_runtimes asan) # first: ASan must come first in LD_PRELOAD
  endif()
  if(densecorr_sanitize MATCHES "undefined")
    list(APPEND densecorr_runtimes ubsan)
  endif()
  set(densecorr_preload "")
  foreach(runtime IN LISTS densecorr_runtimes)
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      if(runtime STREQUAL "ubsan")
        set(runtime "ubsan_standalone")
      endif()
      set(library "libclang_rt.${runtime}-${CMAKE_SYSTEM_PROCESSOR}.so")
    else()
      set(library "lib${runtime}.so")
    endif()
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=${library}
      OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${path}" OR NOT EXISTS "${path}")
      message(FATAL_ERROR "densecorr: cannot find the sanitizer runtime ${library} (got '${path}')")
    endif()
    get_filename_component(path "${path}" REALPATH)
    list(APPEND densecorr_preload "${path}")
  endforeach()
  list(JOIN densecorr_preload ":" densecorr_preload)
  set(DENSECORR_SANITIZER_PRELOAD_ENVIRONMENT
    "LD_PRELOAD=${densecorr_preload}"
    "ASAN_OPTIONS=${densecorr_asan_options}:detect_leaks=0"
    "UBSAN_OPTIONS=${densecorr_ubsan_options}")
endif()

# densecorr_sanitizer_exceptions(): called once DenseCorrCore exists. Checks
# turned off for single files, each for a bug of a third-party header that
# the file instantiates (not a bug of ours), with the reason:
# - GeodesicDistance.cxx, UBSan "bool": CGAL 5.5.1's Eigen_sparse_matrix
#   default constructor leaves m_is_symmetric uninitialised and its swap()
#   (CGAL/Eigen_sparse_matrix.h:107) copies it, which the heat method
#   (Heat_method_3/Surface_mesh_geodesic_distances_3.h:522, :590) does on
#   every build: "load of value 102, which is not a valid value for type
#   'bool'". A runtime suppression cannot catch it (the report is an abort
#   and the innermost frame is std::swap<bool>). Every other check stays on.
function(densecorr_sanitizer_exceptions)
  if(DENSECORR_SANITIZERS MATCHES "undefined")
    set_source_files_properties(
      "${PROJECT_SOURCE_DIR}/Core/Evaluation/GeodesicDistance.cxx"
      TARGET_DIRECTORY DenseCorrCore
      PROPERTIES COMPILE_OPTIONS "-fno-sanitize=bool")
  endif()
endfunction()
