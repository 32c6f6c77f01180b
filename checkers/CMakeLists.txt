# Independent checkers: the reference simulator and plan validator (own simulator, never
# the fast engine), and the bound checkers.
add_library(tilt_checkers reference_simulator.cpp plan_validator.cpp simulation.cpp)
target_include_directories(tilt_checkers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tilt_checkers PUBLIC tilt_core)
# Bound checkers (issue 7): they run the planners, so they live in their own library and
# tilt_checkers stays independent of what it checks.
add_library(tilt_bound_checkers bound_stats.cpp bound_checkers.cpp bound_plot.cpp worst_search.cpp check_questions.cpp)
target_include_directories(tilt_bound_checkers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tilt_bound_checkers PUBLIC tilt_checkers tilt_plan tilt_generate tilt_io PRIVATE tilt_render)
# The reduction verifier (`reduce --verify`): Z3 on the formula, the search on the world,
# certificates replayed by the validator.
add_library(tilt_reduction_checkers reduction_verifier.cpp)
target_include_directories(tilt_reduction_checkers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tilt_reduction_checkers PUBLIC tilt_checkers tilt_reductions tilt_smt)
