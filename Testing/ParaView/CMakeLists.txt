# ParaView plugin tests, run by pvbatch without a display.
find_program(PVBATCH_EXECUTABLE pvbatch REQUIRED)
set(plugin_test_environment
  ${densecorr_test_environment} "DENSECORR_PLUGIN=${DENSECORR_PLUGIN_PATH}")
if(DENSECORR_WRAP_PYTHON)
  # The Python package too, so that pvbatch's client-side objects are the
  # densecorr classes, with their own methods (GetStage, GetMaximumIterations).
  list(APPEND plugin_test_environment
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${DENSECORR_PYTHON_DESTINATION}"
    "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
endif()
file(GLOB plugin_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test IN LISTS plugin_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME ParaView.${name}
    COMMAND "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${test}")
  set_tests_properties(ParaView.${name} PROPERTIES
    ENVIRONMENT "${plugin_test_environment}"
    LABELS "paraview"
    SKIP_RETURN_CODE 77)
endforeach()

# The real GUI under Xvfb: the pipeline built in paraview itself and its
# render view compared with a baseline image.
add_test(NAME ParaView.gui
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.py")
set_tests_properties(ParaView.gui PROPERTIES
  ENVIRONMENT "${plugin_test_environment};DENSECORR_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/Output"
  LABELS "paraview"
  SKIP_RETURN_CODE 77
  TIMEOUT 300)
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Output")
