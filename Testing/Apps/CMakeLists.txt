# The densecorr app's tests: each test_*.py runs the app as a user would.
# `densecorr benchmark` on the small suite has the label "benchmark".
set(app_test_environment
  ${densecorr_test_environment}
  "DENSECORR_APP=$<TARGET_FILE:densecorr>"
  "DENSECORR_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/Output")
file(GLOB app_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test IN LISTS app_tests)
  get_filename_component(name "${test}" NAME_WE)
  string(REGEX REPLACE "^test_" "" label "${name}")
  add_test(NAME App.${label}
    COMMAND /usr/bin/python3 -m unittest -v "${name}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(App.${label} PROPERTIES
    ENVIRONMENT "${app_test_environment}"
    LABELS "app"
    TIMEOUT 600)
endforeach()
set_tests_properties(App.benchmark PROPERTIES LABELS "benchmark")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Output")
