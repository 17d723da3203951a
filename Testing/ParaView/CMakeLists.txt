# ParaView plugin tests, run by pvbatch without a display.
find_program(PVBATCH_EXECUTABLE pvbatch REQUIRED)
file(GLOB plugin_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test IN LISTS plugin_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME ParaView.${name}
    COMMAND "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${test}")
  set_tests_properties(ParaView.${name} PROPERTIES
    ENVIRONMENT "${densecorr_test_environment};DENSECORR_PLUGIN=${DENSECORR_PLUGIN_PATH}"
    LABELS "paraview")
endforeach()
