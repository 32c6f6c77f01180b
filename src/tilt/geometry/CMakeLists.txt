# tilt_geometry: CGAL — free space as polygons with holes, WKT workspaces and their
# rasterisation. CGAL stays in the .cpp files.
add_library(tilt_geometry free_space.cpp wkt.cpp)
target_include_directories(tilt_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tilt_geometry PUBLIC tilt_core PRIVATE CGAL::CGAL)
