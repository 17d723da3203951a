# One GoogleTest program for the area; each Test*.cxx tests one Core file.
file(GLOB area_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
if(area_tests)
  densecorr_add_gtest(TestCorePipeline SOURCES ${area_tests})
endif()
