vtk_module_add_module(DenseCorr::Alignment
  CLASSES vtkDCBoundaryTransfer vtkDCCageDeformer vtkDCMapRefiner)
vtk_module_link(DenseCorr::Alignment PRIVATE DenseCorr::Core)
