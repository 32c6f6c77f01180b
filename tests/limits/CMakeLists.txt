# Limits under load, determinism and independent replay, all through the `tiltlab` program
# (tilt_add_cli_test from tests/cli). The limit tests take a few seconds each (2 s limits).
if(NOT COMMAND tilt_add_cli_test OR NOT TARGET tiltlab)
  return()
endif()
tilt_add_cli_test(test_limits SOURCES limits_test.cpp determinism_test.cpp replay_test.cpp allocation_test.cpp
  LIBS tilt_io tilt_checkers tilt_geometry)
target_include_directories(test_limits PRIVATE ${PROJECT_SOURCE_DIR}/tests)
