# Tests that run the `tiltlab` program as a process (exit codes, JSON, error lines).
# tilt_add_cli_test(NAME SOURCES ... [LIBS ...]): a GoogleTest executable that knows the
# program's path (TILTLAB_EXE) and the source folder (TILT_SOURCE_DIR, from test support);
# use tests/cli/run_program.hpp to run it.
function(tilt_add_cli_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE tilt_test_support GTest::gtest_main nlohmann_json::nlohmann_json ${T_LIBS})
  target_compile_definitions(${name} PRIVATE TILTLAB_EXE="$<TARGET_FILE:tiltlab>"
    TILT_CLI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} tiltlab)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

if(NOT TARGET tiltlab)
  return()
endif()

# One line per command's test program:
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli_io_test.cpp)
  tilt_add_cli_test(test_cli_io SOURCES cli_io_test.cpp bad_input_test.cpp shared_worlds_test.cpp)
endif()
tilt_add_cli_test(test_cli_smt SOURCES ${PROJECT_SOURCE_DIR}/tests/smt/smt_cli_test.cpp)  # smt (source kept with tests/smt)
tilt_add_cli_test(test_cli_analysis SOURCES ${PROJECT_SOURCE_DIR}/tests/analysis/analyze_cli_test.cpp)  # analyze, info holes, convert WKT (source kept with tests/analysis)
tilt_add_cli_test(test_cli_reduce SOURCES ${PROJECT_SOURCE_DIR}/tests/reductions/reduce_cli_test.cpp)  # reduce (source kept with tests/reductions)
tilt_add_cli_test(test_cli_collect SOURCES collect_cli_test.cpp front_door_test.cpp)  # collect, the front door
# Every command's --json through its schema (schemas/, docs/json.md); Debian's python3-jsonschema.
add_test(NAME cli_json_schemas COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema_test.py
         $<TARGET_FILE:tiltlab> ${PROJECT_SOURCE_DIR})
