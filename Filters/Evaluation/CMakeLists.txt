vtk_module_add_module(DenseCorr::Evaluation CLASSES vtkDCIsopointEvaluator SOURCES
                        vtkDCMeshMap.cxx NOWRAP_HEADERS vtkDCMeshMap.h)
#Core's types appear in the unwrapped mapping header, so Core is public.
  vtk_module_link(DenseCorr::Evaluation PUBLIC DenseCorr::Core)
