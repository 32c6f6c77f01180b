tilt_add_test(test_analysis SOURCES pair_graph_test.cpp verdict_test.cpp LIBS tilt_analysis tilt_checkers)
