# One GoogleTest program for the area; each Test*.cxx tests one Core file.
file(GLOB area_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
if(area_tests)
  densecorr_add_gtest(TestCoreCommon SOURCES ${area_tests})
endif()
# parallelFor's tasks must open single-threaded OpenMP regions: the test
# opens one, so it needs OpenMP itself.
find_package(OpenMP COMPONENTS CXX)
if(TARGET TestCoreCommon AND OpenMP_CXX_FOUND)
  target_link_libraries(TestCoreCommon PRIVATE OpenMP::OpenMP_CXX)
  target_compile_definitions(TestCoreCommon PRIVATE DENSECORR_TEST_OPENMP)
endif()
