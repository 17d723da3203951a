# `densecorr benchmark` on the small suite (label "benchmark"): every case
# runs through map and evaluate, and the table holds what was measured.
add_test(NAME App.benchmark_small
  COMMAND /usr/bin/python3 -m unittest -v test_benchmark
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(App.benchmark_small PROPERTIES
  ENVIRONMENT "DENSECORR_APP=$<TARGET_FILE:densecorr>;DENSECORR_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/Output"
  LABELS "benchmark"
  TIMEOUT 600)
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Output")
