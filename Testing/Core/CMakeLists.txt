foreach(area IN ITEMS Common Segmentation Parameterization)
  add_subdirectory(${area})
endforeach()
