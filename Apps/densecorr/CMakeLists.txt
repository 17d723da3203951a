# The command-line app: build/bin/densecorr.
add_executable(densecorr
  main.cxx
  CommandLine.cxx
  CutCommand.cxx
  FlattenCommand.cxx
  Output.cxx
  Progress.cxx)
target_link_libraries(densecorr PRIVATE
  ${densecorr_modules}
  DenseCorr::Core
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOXML)
vtk_module_autoinit(TARGETS densecorr MODULES ${densecorr_modules} VTK::IOXML)
install(TARGETS densecorr RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
