tilt_add_test(test_smt SOURCES cnf_solver_test.cpp LIBS tilt_smt)
