# The command-line app: build/bin/densecorr, a thin main() over the library
# densecorrApp, which holds every command. The library is also what the
# Python package's densecorr.batch() runs, in its own process (so that under
# `pvbatch --mpi` the batch joins ParaView's MPI job).
add_library(densecorrApp SHARED
  BatchCommand.cxx
  BatchManifest.cxx
  BatchRanks.cxx
  BatchShapeModel.cxx
  BenchmarkCommand.cxx
  CommandDispatch.cxx
  CommandLine.cxx
  CutCommand.cxx
  EvaluateCommand.cxx
  FlattenCommand.cxx
  LandmarkInputs.cxx
  LandmarksCommand.cxx
  LibraryEntry.cxx
  MapCommand.cxx
  MapJob.cxx
  MapPictures.cxx
  Messages.cxx
  Output.cxx
  Pictures.cxx
  Progress.cxx
  StageOptions.cxx
  SuiteCommand.cxx
  TransferCommand.cxx)
set(densecorr_app_modules
  DenseCorr::Common DenseCorr::Segmentation DenseCorr::Parameterization DenseCorr::Correspondence
  DenseCorr::Pipeline DenseCorr::Evaluation)
target_link_libraries(densecorrApp PRIVATE
  ${densecorr_app_modules}
  DenseCorr::Core
  nlohmann_json::nlohmann_json
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersCore
  VTK::FiltersSources
  VTK::IOImage
  VTK::IOXML
  VTK::RenderingCore
  VTK::RenderingAnnotation
  VTK::RenderingFreeType
  VTK::InteractionStyle
  VTK::RenderingOpenGL2)
# densecorr batch on MPI (mpirun -np N densecorr batch ...); the same binary
# runs without mpirun.
find_package(MPI COMPONENTS C)
option(DENSECORR_USE_MPI "Distribute densecorr batch's targets over MPI ranks" ${MPI_C_FOUND})
if(DENSECORR_USE_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(densecorrApp PRIVATE MPI::MPI_C)
  target_compile_definitions(densecorrApp PRIVATE DENSECORR_USE_MPI)
endif()
vtk_module_autoinit(TARGETS densecorrApp
  MODULES ${densecorr_app_modules} VTK::IOXML VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
add_executable(densecorr main.cxx)
target_link_libraries(densecorr PRIVATE densecorrApp DenseCorr::Core)
install(TARGETS densecorrApp LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(TARGETS densecorr RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
