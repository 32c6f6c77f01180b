tilt_add_test(test_bounds SOURCES bounds_test.cpp LIBS tilt_bound_checkers)

# The program as a process (docs/bounds.md). The quick sweep is part of the default suite;
# the full sweep (tables and plots of docs/bounds.md) carries the label `long`.
if(TARGET tiltlab)
  add_test(NAME check_bounds_quick COMMAND tiltlab check bounds --quick --json)
  set_tests_properties(check_bounds_quick PROPERTIES PASS_REGULAR_EXPRESSION "\"holds\":true" TIMEOUT 300)
  add_test(NAME check_bounds_full COMMAND tiltlab check bounds --seeds 3
           --csv ${CMAKE_CURRENT_BINARY_DIR}/bounds_full.csv --plot ${CMAKE_CURRENT_BINARY_DIR}/bounds.svg)
  set_tests_properties(check_bounds_full PROPERTIES LABELS long TIMEOUT 7200)
  add_test(NAME check_worst_quick COMMAND tiltlab check worst --sizes 3..4 --iterations 60 --json)
  set_tests_properties(check_worst_quick PROPERTIES PASS_REGULAR_EXPRESSION "\"valid\":true" FAIL_REGULAR_EXPRESSION "\"valid\":false")
  add_test(NAME generate_json COMMAND tiltlab generate maze --size 5 --seed 3 --loops 0 --json)
  set_tests_properties(generate_json PROPERTIES PASS_REGULAR_EXPRESSION "\"free_cells\":49")
  add_test(NAME generate_bad_family COMMAND tiltlab generate nope --size 5)
  set_tests_properties(generate_bad_family PROPERTIES WILL_FAIL TRUE)
  add_test(NAME check_bounds_bad_sizes COMMAND tiltlab check bounds --sizes 9..3)
  set_tests_properties(check_bounds_bad_sizes PROPERTIES WILL_FAIL TRUE)
endif()

# The questions moved out of the program (smt, simulate, check, info, experiment), through the library.
tilt_add_test(test_questions SOURCES questions_test.cpp
  LIBS tilt_smt tilt_checkers tilt_bound_checkers tilt_geometry tilt_experiments tilt_plan tilt_generate tilt_io)
