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
  # --jobs 2 (units in child processes), mpirun -np 3 (units handed out by rank 0; when
  # built with MPI) and three shards (--shard K/3 --units-out, one rerun that must skip
  # everything, then --merge) write the same JSON and CSV as --jobs 1.
  add_test(NAME check_bounds_quick_jobs COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:tiltlab>
           "-DARGS=check;bounds;--quick;--json" -DDIR=${CMAKE_CURRENT_BINARY_DIR}/bounds_jobs "-DMPIEXEC=${TILT_MPIEXEC}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/same_with_jobs.cmake)
  add_test(NAME check_worst_jobs COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:tiltlab>
           "-DARGS=check;worst;--sizes;3..6;--iterations;200;--json" -DDIR=${CMAKE_CURRENT_BINARY_DIR}/worst_jobs "-DMPIEXEC=${TILT_MPIEXEC}"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/same_with_jobs.cmake)
  set_tests_properties(check_bounds_quick_jobs check_worst_jobs PROPERTIES TIMEOUT 300)
  # The same for `experiment paper --quick` (../shared's maps, or the stand-ins without it):
  # every table and figure of --jobs 2, mpirun -np 3 and three shards + --merge is that of
  # --jobs 1, the seconds aside. The serial run is a fixture, so that each test runs one
  # or two more. --max-seconds 1000 (quick: 10): the exact solver gives its upper-bound
  # beams and bound tables a share of the time left, so on a starved machine a 10 s limit
  # can change its node counts (not its optimum) from one run to the next; the quick runs
  # take milliseconds, and with that limit no share is ever reached.
  foreach(way serial jobs shards)
    set(ways ${way})
    if(way STREQUAL "serial")
      set(ways jobs1)
    elseif(way STREQUAL "jobs")
      set(ways jobs2 mpi)
    endif()
    add_test(NAME experiment_paper_${way} COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:tiltlab>
             "-DARGS=experiment;paper;--quick;--max-seconds;1000;--no-png;--quiet;--json" -DDIR=${CMAKE_CURRENT_BINARY_DIR}/paper_units
             -DOUTPUT=folder "-DWAYS=${ways}" "-DMPIEXEC=${TILT_MPIEXEC}" -P ${CMAKE_CURRENT_SOURCE_DIR}/same_with_jobs.cmake)
  endforeach()
  set_tests_properties(experiment_paper_serial PROPERTIES FIXTURES_SETUP paper_serial TIMEOUT 300)
  set_tests_properties(experiment_paper_jobs experiment_paper_shards PROPERTIES FIXTURES_REQUIRED paper_serial TIMEOUT 300)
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
