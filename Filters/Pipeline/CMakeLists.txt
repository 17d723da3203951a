vtk_module_add_module(DenseCorr::Pipeline
  CLASSES vtkDCDenseCorrespondence)
vtk_module_link(DenseCorr::Pipeline PRIVATE DenseCorr::Core)
