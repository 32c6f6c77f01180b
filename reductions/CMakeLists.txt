# tilt_reductions: 3SAT -> full-tilt gadget worlds, the DIMACS reader, certificates both
# ways and the exhaustive delivery search that verifies them. Depends on core and io only
# ("a generator never trusts a solver").
add_library(tilt_reductions
  cnf.cpp
  dimacs.cpp
  swarm.cpp
  world_search.cpp
  sat_to_tilt.cpp
  certificates.cpp
)
target_include_directories(tilt_reductions PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tilt_reductions PUBLIC tilt_core PRIVATE tilt_io)
