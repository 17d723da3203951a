vtk_module_add_module(DenseCorr::Alignment
  CLASSES vtkDCBoundaryTransfer vtkDCCageDeformer
  PRIVATE_HEADERS vtkDCFlatPair.h
  SOURCES vtkDCFlatPair.cxx)
vtk_module_link(DenseCorr::Alignment PRIVATE DenseCorr::Core)
