tilt_add_test(test_analysis SOURCES pair_graph_test.cpp verdict_test.cpp instances_test.cpp shared_worlds_test.cpp
  LIBS tilt_analysis tilt_checkers tilt_io)
target_compile_definitions(test_analysis PRIVATE TILT_ANALYSIS_LONG=0)
# The big shared worlds take minutes: a separate executable whose tests carry the label `long`.
add_executable(test_analysis_long shared_worlds_test.cpp)
target_link_libraries(test_analysis_long PRIVATE tilt_test_support GTest::gtest_main tilt_analysis tilt_checkers tilt_io)
target_compile_definitions(test_analysis_long PRIVATE TILT_ANALYSIS_LONG=1)
gtest_discover_tests(test_analysis_long DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long TIMEOUT 3600)
