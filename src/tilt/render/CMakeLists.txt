# Pictures of worlds, plans and plots (cairo: SVG, PNG, PDF), and the replay page.
# The replay page's HTML/JS lives in replay_template.html and is compiled in as a string.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/replay_template.html TILT_REPLAY_TEMPLATE)
configure_file(replay_template.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tilt/render/replay_template.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS replay_template.html replay_template.hpp.in)

add_library(tilt_render
  image_format.cpp
  color.cpp
  detail/canvas.cpp
  plot.cpp
  frames.cpp
  world_picture.cpp
  plan_file.cpp
  replay_page.cpp
)
target_include_directories(tilt_render PUBLIC ${PROJECT_SOURCE_DIR}/src
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tilt_render PUBLIC tilt_core PRIVATE tilt_io PkgConfig::CAIRO nlohmann_json::nlohmann_json)
