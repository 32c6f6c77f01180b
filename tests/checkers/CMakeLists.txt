tilt_add_test(test_bounds SOURCES bounds_test.cpp LIBS tilt_bound_checkers)
