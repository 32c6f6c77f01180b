tilt_add_test(test_reductions
  SOURCES dimacs_test.cpp swarm_test.cpp reduction_test.cpp
  LIBS tilt_reductions tilt_checkers)
# The 1002-formula sweep and anomaly's forward certificate take minutes: a separate executable whose test carries the label
# `long` (ctest -L long; the default run is ctest -LE long).
add_executable(test_reductions_long reduction_test.cpp)
target_link_libraries(test_reductions_long PRIVATE tilt_test_support GTest::gtest_main tilt_reductions tilt_checkers)
target_compile_definitions(test_reductions_long PRIVATE TILT_REDUCTIONS_LONG=1)
gtest_discover_tests(test_reductions_long DISCOVERY_TIMEOUT 60 TEST_FILTER "ReductionLong.*" PROPERTIES LABELS long TIMEOUT 7200)
