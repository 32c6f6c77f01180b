# The sweep runner (src/tilt/experiments): rows, inputs, child processes, the units of the other sweeps.
tilt_add_test(test_bench SOURCES bench_rows_test.cpp bench_inputs_test.cpp child_pool_test.cpp bench_runner_test.cpp
  unit_sweep_test.cpp
  LIBS tilt_experiments tilt_io tilt_generate nlohmann_json::nlohmann_json)
# The fake sweep as a program, for the test that runs it under mpirun.
add_executable(bench_fake_sweep fake_sweep.cpp)
target_include_directories(bench_fake_sweep PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_fake_sweep PRIVATE tilt_experiments tilt_core)
add_dependencies(test_bench bench_fake_sweep)
target_compile_definitions(test_bench PRIVATE BENCH_FAKE_SWEEP="$<TARGET_FILE:bench_fake_sweep>" TILT_MPIEXEC="${TILT_MPIEXEC}")
# The program as a process (serial, --jobs, shards, MPI, resuming, report).
if(TARGET tiltlab)
  tilt_add_cli_test(test_bench_cli SOURCES bench_cli_test.cpp LIBS tilt_experiments)
  target_compile_definitions(test_bench_cli PRIVATE TILT_MPIEXEC="${TILT_MPIEXEC}")
endif()
# bench/published_beam.sh (the published Beam search beside ours) against a stub solver.
if(TARGET tiltlab)
  add_test(NAME bench_published_beam_script COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/published_beam_script_test.sh
           $<TARGET_FILE:tiltlab> ${PROJECT_SOURCE_DIR})
endif()
