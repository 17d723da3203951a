# The ParaView plugin "DenseCorrespondence": one XML proxy per filter, over
# the same VTK modules the Python package wraps.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/DenseCorrespondence/paraview.plugin"
  PROVIDES_PLUGINS densecorr_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS ${densecorr_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins")
# Where the plugin lands in the build tree, for the tests and the README.
set(DENSECORR_PLUGIN_PATH
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/DenseCorrespondence/DenseCorrespondence.so"
  CACHE INTERNAL "The built ParaView plugin")

# The GUI macros (Macros > Import new macro...), beside the plugin in the
# build tree and installed with it.
set(densecorr_macros "${CMAKE_CURRENT_SOURCE_DIR}/Macros/DC_Add_Landmark.py")
file(COPY ${densecorr_macros}
  DESTINATION "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/densecorr/paraview-macros")
install(FILES ${densecorr_macros} DESTINATION "${CMAKE_INSTALL_DATADIR}/densecorr/paraview-macros")
