# Z3 bounded-horizon encodings and the CNF oracle. The only part that includes z3++.h;
# Z3 is linked PRIVATE so no Z3 type leaks through the public headers.
add_library(tilt_smt
  cnf_solver.cpp
  cnf_builder.cpp
  encoding.cpp
  bounded_planner.cpp
  question.cpp
)
target_include_directories(tilt_smt PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tilt_smt PUBLIC tilt_core PRIVATE PkgConfig::Z3 Threads::Threads)
# The smt question (question.cpp) replays every plan with the independent validator.
target_link_libraries(tilt_smt PRIVATE tilt_checkers)
