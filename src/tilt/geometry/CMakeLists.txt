# tilt_geometry: CGAL — free space as polygons with holes, WKT workspaces and their
# rasterisation. CGAL stays in the .cpp files; tilt_io only reads the WKT file (the shared
# checked reader, tilt/io/file_io.hpp).
add_library(tilt_geometry free_space.cpp wkt.cpp world_info.cpp)
target_include_directories(tilt_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tilt_geometry PUBLIC tilt_core PRIVATE tilt_io CGAL::CGAL)
