tilt_add_test(test_plan SOURCES exact_test.cpp LIBS tilt_plan tilt_checkers tilt_generate)
tilt_add_test(test_plan_heuristics SOURCES heuristics_test.cpp LIBS tilt_plan tilt_checkers tilt_analysis tilt_generate)
tilt_add_test(test_plan_anytime SOURCES anytime_test.cpp LIBS tilt_plan tilt_checkers tilt_generate tilt_io)
# Every shared world, the big ones included (minutes): label `long`.
add_executable(test_plan_anytime_long anytime_test.cpp)
target_link_libraries(test_plan_anytime_long PRIVATE tilt_test_support GTest::gtest_main tilt_plan tilt_checkers tilt_generate tilt_io)
target_compile_definitions(test_plan_anytime_long PRIVATE TILT_ANYTIME_LONG=1)
gtest_discover_tests(test_plan_anytime_long TEST_FILTER "ThoroughSharedWorlds.*" DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long TIMEOUT 7200)
