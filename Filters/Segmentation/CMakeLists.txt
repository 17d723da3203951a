vtk_module_add_module(DenseCorr::Segmentation
  CLASSES vtkDCPathCutter)
vtk_module_link(DenseCorr::Segmentation PRIVATE DenseCorr::Core)
