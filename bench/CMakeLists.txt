# Google Benchmark programs; results and the commands that produce them: docs/benchmarks.md.
function(tilt_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${B_LIBS})
  target_compile_definitions(${name} PRIVATE TILT_SHARED_DIR="${TILT_SHARED_DIR}")
endfunction()

# One line per benchmark program:
tilt_add_bench(engine_bench SOURCES engine_bench.cpp LIBS tilt_core tilt_io tilt_checkers)
tilt_add_bench(exact_bench SOURCES exact_bench.cpp LIBS tilt_plan tilt_generate)
tilt_add_bench(analysis_bench SOURCES analysis_bench.cpp LIBS tilt_analysis tilt_io)
tilt_add_bench(smt_bench SOURCES smt_bench.cpp LIBS tilt_smt tilt_plan tilt_io)
tilt_add_bench(heuristic_bench SOURCES heuristic_bench.cpp LIBS tilt_plan tilt_io tilt_checkers tilt_analysis tilt_generate)
tilt_add_bench(reductions_bench SOURCES reductions_bench.cpp LIBS tilt_reductions)
tilt_add_bench(thorough_bench SOURCES thorough_bench.cpp LIBS tilt_plan tilt_io tilt_checkers tilt_render)
tilt_add_bench(scale_bench SOURCES scale_bench.cpp LIBS tilt_plan tilt_analysis tilt_io tilt_checkers tilt_generate tilt_render)
tilt_add_bench(exits_bench SOURCES exits_bench.cpp LIBS tilt_plan tilt_io)
tilt_add_bench(beam_lookahead SOURCES beam_lookahead.cpp LIBS tilt_plan tilt_io tilt_checkers)
