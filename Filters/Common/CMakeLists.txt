set(classes
  vtkDCAlgorithm
  vtkDCLandmarkReader
  vtkDCLandmarkWriter
  vtkDCMeshReader
  vtkDCPairAlgorithm
  vtkDCPickedLandmarks)
vtk_module_add_module(DenseCorr::Common
  CLASSES ${classes}
  SOURCES vtkDCPolyDataConversion.cxx vtkDCSchema.cxx
  NOWRAP_HEADERS vtkDCPolyDataConversion.h vtkDCSchema.h)
# Core's types appear in the unwrapped conversion header, so Core is public.
vtk_module_link(DenseCorr::Common PUBLIC DenseCorr::Core)
