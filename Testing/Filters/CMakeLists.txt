# GoogleTest programs for the VTK filters, one per module. The modules are
# listed in pipeline order; each test program links its module and the
# modules upstream of it, which its tests use to make their inputs.
set(upstream "")
foreach(area IN ITEMS Common Segmentation Parameterization Alignment Correspondence Evaluation
    Pipeline)
  list(APPEND upstream DenseCorr::${area})
  file(GLOB area_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/Test*.cxx")
  if(area_tests)
    densecorr_add_gtest(TestFilters${area} SOURCES ${area_tests}
      LIBRARIES ${upstream} VTK::CommonDataModel VTK::IOXML VTK::IOPLY)
    vtk_module_autoinit(TARGETS TestFilters${area} MODULES ${upstream} VTK::IOXML)
  endif()
endforeach()
