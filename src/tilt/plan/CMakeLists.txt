# Collection planners. Each planner family adds its sources to the list below.
add_library(tilt_plan
  plan_result.cpp
  free_space.cpp collect_ab.cpp sticky_target.cpp merge_words.cpp greedy.cpp plan_shortening.cpp beam.cpp
  bfs.cpp exact_search.cpp scale_planner.cpp scale_bounds.cpp
  exact/automaton.cpp exact/merge_tables.cpp exact/quadruples.cpp exact/bounds.cpp exact/upper_bounds.cpp
  exact/small_search.cpp exact/large_search.cpp
  anytime.cpp
  collect.cpp repair.cpp constrained_heuristics.cpp
)
target_include_directories(tilt_plan PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tilt_plan PUBLIC tilt_core tilt_analysis Threads::Threads)
# The front door (collect.cpp) replays every plan with the independent validator.
target_link_libraries(tilt_plan PRIVATE tilt_checkers)
