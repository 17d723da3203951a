foreach(area IN ITEMS Common Segmentation Parameterization Correspondence Evaluation)
  add_subdirectory(${area})
endforeach()
