# Python tests, run with /usr/bin/python3 (the pyenv python on PATH has no VTK)
# against the package in the build tree.
set(python_test_environment
  ${densecorr_test_environment}
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${DENSECORR_PYTHON_DESTINATION}"
  "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  "DENSECORR_APP=$<TARGET_FILE:densecorr>")
file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test IN LISTS python_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME Python.${name}
    COMMAND /usr/bin/python3 -m unittest -v "${name}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(Python.${name} PROPERTIES
    ENVIRONMENT "${python_test_environment}"
    LABELS "python")
endforeach()
