# Seeded world families (depends on core only).
add_library(tilt_generate
  polyomino.cpp
  grid_builder.cpp
  families.cpp
)
target_include_directories(tilt_generate PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tilt_generate PUBLIC tilt_core)
