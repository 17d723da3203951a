vtk_module_add_module(DenseCorr::Evaluation
  CLASSES vtkDCIsopointEvaluator)
vtk_module_link(DenseCorr::Evaluation PRIVATE DenseCorr::Core)
