foreach(area IN ITEMS Common Segmentation Parameterization Alignment Correspondence Evaluation
    Pipeline)
  add_subdirectory(${area})
endforeach()
