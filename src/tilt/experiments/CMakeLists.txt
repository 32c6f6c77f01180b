# Sweeps over many worlds (`tiltlab bench`): inputs, rows, child processes, MPI (when found).
add_library(tilt_experiments
  bench_inputs.cpp
  bench_rows.cpp
  child_pool.cpp
)
target_include_directories(tilt_experiments PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tilt_experiments PUBLIC tilt_core nlohmann_json::nlohmann_json
  PRIVATE tilt_io tilt_generate)
