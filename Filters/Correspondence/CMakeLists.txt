vtk_module_add_module(DenseCorr::Correspondence
  CLASSES vtkDCCorrespondenceExtractor vtkDCAttributeTransfer vtkDCMorph)
vtk_module_link(DenseCorr::Correspondence PRIVATE DenseCorr::Core)
