# libFuzzer harnesses (issue 11), one per input format densecorr parses:
#   FuzzOFFReader   densecorr::readOFF                  corpus/off
#   FuzzLandmarks   densecorr::parseLandmarks, resolve  corpus/landmarks
#   FuzzMeshReader  densecorr::vtk::readMesh front end  corpus/mesh
#
# With DENSECORR_FUZZ (clang) they link libFuzzer: Scripts/fuzz.sh runs the
# open-ended search. Otherwise each is a plain program (FuzzRegressionMain.cxx)
# that runs its input once per corpus file; ctest runs it over its corpus as
# Fuzz.<target>.corpus (label "fuzz"), so that every input found once stays a
# regression test. Reproducers of fixed findings go into the corpus too.
set(densecorr_fuzz_corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")

# densecorr_add_fuzzer(<name> CORPUS <dir> LIBRARIES <target>...)
function(densecorr_add_fuzzer name)
  cmake_parse_arguments(arg "" "CORPUS" "LIBRARIES" ${ARGN})
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  set(corpus "${densecorr_fuzz_corpus}/${arg_CORPUS}")
  if(DENSECORR_FUZZ)
    target_link_options(${name} PRIVATE ${DENSECORR_FUZZ_LINK_FLAGS})
    # -runs=0: only the corpus, no search.
    add_test(NAME Fuzz.${name}.corpus COMMAND ${name} -runs=0 "${corpus}")
  else()
    target_sources(${name} PRIVATE FuzzRegressionMain.cxx)
    add_test(NAME Fuzz.${name}.corpus COMMAND ${name} "${corpus}")
  endif()
  set_tests_properties(Fuzz.${name}.corpus PROPERTIES
    LABELS "fuzz"
    ENVIRONMENT "${DENSECORR_SANITIZER_ENVIRONMENT}"
    TIMEOUT 300)
endfunction()

densecorr_add_fuzzer(FuzzOFFReader CORPUS off LIBRARIES DenseCorr::Core)
densecorr_add_fuzzer(FuzzLandmarks CORPUS landmarks LIBRARIES DenseCorr::Core)
if(NOT DENSECORR_CORE_ONLY)
  densecorr_add_fuzzer(FuzzMeshReader CORPUS mesh
    LIBRARIES DenseCorr::Common VTK::CommonCore VTK::CommonDataModel)
  # The readers of VTK's IO modules register through the object factories.
  vtk_module_autoinit(TARGETS FuzzMeshReader MODULES DenseCorr::Common)
endif()
