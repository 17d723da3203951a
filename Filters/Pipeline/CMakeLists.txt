vtk_module_add_module(DenseCorr::Pipeline
  CLASSES vtkDCDenseCorrespondence
  SOURCES vtkDCJobReport.cxx
  NOWRAP_HEADERS vtkDCJobReport.h)
vtk_module_link(DenseCorr::Pipeline PRIVATE DenseCorr::Core nlohmann_json::nlohmann_json)
