vtk_module_add_module(DenseCorr::Segmentation
  CLASSES vtkDCPathCutter
  SOURCES vtkDCSegmentedMesh.cxx
  NOWRAP_HEADERS vtkDCSegmentedMesh.h)
vtk_module_link(DenseCorr::Segmentation PRIVATE DenseCorr::Core)
