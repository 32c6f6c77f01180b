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
