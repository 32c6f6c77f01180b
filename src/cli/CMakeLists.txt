# The `tiltlab` program: main.cpp plus one file per command (see commands.hpp).
add_executable(tiltlab
  main.cpp
  common.cpp
  cmd_info.cpp
  cmd_simulate.cpp
  cmd_convert.cpp
  cmd_render.cpp
  cmd_replay.cpp
  cmd_analyze.cpp
)
target_include_directories(tiltlab PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tiltlab PRIVATE
  tilt_core tilt_io tilt_checkers tilt_analysis tilt_geometry
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
target_sources(tiltlab PRIVATE cmd_smt.cpp)  # smt
target_link_libraries(tiltlab PRIVATE tilt_smt)  # smt
target_link_libraries(tiltlab PRIVATE tilt_render)  # render, replay, experiment
target_sources(tiltlab PRIVATE cmd_experiment.cpp)  # experiment
target_link_libraries(tiltlab PRIVATE tilt_experiments)  # experiment
set_source_files_properties(cmd_experiment.cpp PROPERTIES COMPILE_DEFINITIONS "TILT_SHARED_DIR=\"${TILT_SHARED_DIR}\"")  # experiment
target_sources(tiltlab PRIVATE cmd_generate.cpp cmd_check.cpp)  # generate, check
target_link_libraries(tiltlab PRIVATE tilt_generate tilt_bound_checkers)  # generate, check
target_sources(tiltlab PRIVATE cmd_collect.cpp cmd_repair.cpp)  # collect, repair
target_link_libraries(tiltlab PRIVATE tilt_plan)  # collect
target_sources(tiltlab PRIVATE cmd_reduce.cpp)  # reduce
target_link_libraries(tiltlab PRIVATE tilt_reductions tilt_reduction_checkers tilt_smt tilt_render)  # reduce
target_sources(tiltlab PRIVATE cmd_repair.cpp)  # repair
target_sources(tiltlab PRIVATE cmd_bench.cpp)  # bench
target_link_libraries(tiltlab PRIVATE tilt_experiments)  # bench
# The program sits at the top of the build folder: build/tiltlab (README.md, scripts/).
set_target_properties(tiltlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
