vtk_module_add_module(DenseCorr::Correspondence
  CLASSES vtkDCCorrespondenceExtractor)
vtk_module_link(DenseCorr::Correspondence PRIVATE DenseCorr::Core)
