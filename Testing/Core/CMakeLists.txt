foreach(area IN ITEMS Common Segmentation Parameterization Correspondence)
  add_subdirectory(${area})
endforeach()
