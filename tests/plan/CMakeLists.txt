tilt_add_test(test_plan SOURCES exact_test.cpp LIBS tilt_plan tilt_checkers)
