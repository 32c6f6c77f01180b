# Pictures of worlds, plans and plots (cairo: SVG, PNG, PDF), and the replay page.
add_library(tilt_render
  image_format.cpp
  color.cpp
  detail/canvas.cpp
  plot.cpp
  frames.cpp
  world_picture.cpp
)
target_include_directories(tilt_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tilt_render PUBLIC tilt_core PRIVATE PkgConfig::CAIRO)
