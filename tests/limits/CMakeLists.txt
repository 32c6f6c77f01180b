# Peak memory of the readers on adversarial input (operator new counts live bytes; a
# library test, so it does not need the program).
tilt_add_test(test_reader_memory SOURCES reader_memory_test.cpp LIBS tilt_io tilt_reductions)

# Limits under load, determinism and independent replay, all through the `tiltlab` program
# (tilt_add_cli_test from tests/cli). The limit tests take a few seconds each (2 s limits).
if(NOT COMMAND tilt_add_cli_test OR NOT TARGET tiltlab)
  return()
endif()
tilt_add_cli_test(test_limits SOURCES limits_test.cpp determinism_test.cpp replay_test.cpp allocation_test.cpp command_budget_test.cpp
  reader_limits_test.cpp
  LIBS tilt_io tilt_checkers tilt_geometry)
target_include_directories(test_limits PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# info's defaults on an open 8000 x 8000 world (64 M cells: minutes, 3.4 GB): label `long`.
add_test(NAME limits_info_8000 COMMAND test_limits --gtest_filter=CommandBudget.InfoDefaultsFinishOnAnOpen8000Square)
set_tests_properties(limits_info_8000 PROPERTIES ENVIRONMENT TILT_LONG=1 LABELS long TIMEOUT 1800)
# render --frames option values (cli::parse_frames_every, compiled from the CLI's common.cpp
# as fuzz_options does).
tilt_add_test(test_frames_option SOURCES frames_option_test.cpp ${PROJECT_SOURCE_DIR}/src/cli/common.cpp
  LIBS tilt_core tilt_io tilt_geometry CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(test_frames_option PRIVATE ${PROJECT_SOURCE_DIR}/src)
