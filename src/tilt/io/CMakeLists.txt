# tilt_io: world formats (.tilt, Moving AI .map, PBM/PGM/PNG, synchro DFA text) and the
# free-space summary (components, exact diameter) that `tiltlab info` reports.
add_library(tilt_io
  parse_util.cpp
  tilt_format.cpp
  map_format.cpp
  image_format.cpp
  synchro_format.cpp
  world_io.cpp
  world_summary.cpp
  format_loss.cpp
)
target_include_directories(tilt_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tilt_io PUBLIC tilt_core PRIVATE PNG::PNG)
