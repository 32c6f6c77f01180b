# TEMPORARY (lead removes once the io engineer lands common.cpp): skip the program until then.
if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/common.cpp)
  return()
endif()
# The `tiltlab` program: main.cpp plus one file per command (see commands.hpp).
add_executable(tiltlab
  main.cpp
  common.cpp
  cmd_info.cpp
  cmd_simulate.cpp
  cmd_convert.cpp
)
target_include_directories(tiltlab PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tiltlab PRIVATE
  tilt_core tilt_io tilt_checkers
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
