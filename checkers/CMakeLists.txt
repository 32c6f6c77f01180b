# Independent checkers: the reference simulator and plan validator (own simulator, never
# the fast engine), and the bound checkers.
add_library(tilt_checkers reference_simulator.cpp plan_validator.cpp)
target_include_directories(tilt_checkers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tilt_checkers PUBLIC tilt_core)
