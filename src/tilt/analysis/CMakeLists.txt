# tilt_analysis: feasibility and impossibility analysis (Boost.Graph kept out of headers).
add_library(tilt_analysis
  transition_graph.cpp
  verdict.cpp
  pair_graph.cpp
  decide.cpp
  constrained_search.cpp
)
target_include_directories(tilt_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tilt_analysis PUBLIC tilt_core PRIVATE Boost::boost)
# The front door (decide.cpp) replays every plan with the independent validator.
target_link_libraries(tilt_analysis PRIVATE tilt_checkers)
