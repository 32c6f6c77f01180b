# libFuzzer targets, one per external input. Built with -DTILT_FUZZ=ON and clang
# (scripts/fuzz.sh does both and runs each target for a given time).
add_custom_target(fuzzers)
function(tilt_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name})
endfunction()

tilt_add_fuzzer(fuzz_plan SOURCES fuzz_plan.cpp LIBS tilt_core tilt_checkers)
tilt_add_fuzzer(fuzz_tilt SOURCES fuzz_tilt.cpp LIBS tilt_core tilt_io)
tilt_add_fuzzer(fuzz_map SOURCES fuzz_map.cpp LIBS tilt_core tilt_io)
tilt_add_fuzzer(fuzz_image SOURCES fuzz_image.cpp LIBS tilt_core tilt_io)
tilt_add_fuzzer(fuzz_wkt SOURCES fuzz_wkt.cpp LIBS tilt_core tilt_geometry)
tilt_add_fuzzer(fuzz_cnf SOURCES fuzz_cnf.cpp LIBS tilt_core tilt_reductions)
# Option values: compiles the CLI's common.cpp (parse_cell, load_world's --crop/--resize, option
# registration) into the target; CLI11 and nlohmann-json are header-only.
tilt_add_fuzzer(fuzz_options SOURCES fuzz_options.cpp ${PROJECT_SOURCE_DIR}/src/cli/common.cpp
  LIBS tilt_core tilt_io tilt_geometry tilt_reductions CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(fuzz_options PRIVATE ${PROJECT_SOURCE_DIR}/src)
