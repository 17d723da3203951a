vtk_module_add_module(DenseCorr::Parameterization
  CLASSES vtkDCABFFlattener)
vtk_module_link(DenseCorr::Parameterization PRIVATE DenseCorr::Core)
