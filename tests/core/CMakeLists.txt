tilt_add_test(test_core SOURCES engine_differential_test.cpp world_test.cpp config_bfs_test.cpp slip_test.cpp LIBS tilt_checkers)
