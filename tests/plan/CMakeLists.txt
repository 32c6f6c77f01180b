tilt_add_test(test_plan SOURCES exact_test.cpp LIBS tilt_plan tilt_checkers)
tilt_add_test(test_plan_heuristics SOURCES heuristics_test.cpp LIBS tilt_plan tilt_checkers tilt_analysis tilt_generate)
