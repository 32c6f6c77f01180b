# The sweep runner (src/tilt/experiments): rows, inputs, child processes.
tilt_add_test(test_bench SOURCES bench_rows_test.cpp bench_inputs_test.cpp child_pool_test.cpp bench_runner_test.cpp
  LIBS tilt_experiments tilt_io tilt_generate nlohmann_json::nlohmann_json)
