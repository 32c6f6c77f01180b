add_executable(test_smt cnf_solver_test.cpp bounded_planner_test.cpp exits_smt_test.cpp)
target_link_libraries(test_smt PRIVATE tilt_test_support GTest::gtest_main tilt_smt tilt_analysis tilt_checkers tilt_io)
# Default run: everything except the LongSweep cases (label `long`, run with ctest -L long).
gtest_discover_tests(test_smt TEST_FILTER "-*LongSweep*" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
gtest_discover_tests(test_smt TEST_FILTER "*LongSweep*" TEST_PREFIX "long." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 3600 LABELS long)
