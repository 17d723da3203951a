# GoogleTest programs for the VTK filters, one per module.
foreach(area IN ITEMS Common Segmentation Parameterization Alignment)
  file(GLOB area_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/Test*.cxx")
  if(area_tests)
    densecorr_add_gtest(TestFilters${area} SOURCES ${area_tests}
      LIBRARIES ${densecorr_modules} VTK::CommonDataModel VTK::IOXML VTK::IOPLY)
    vtk_module_autoinit(TARGETS TestFilters${area} MODULES ${densecorr_modules} VTK::IOXML)
  endif()
endforeach()
