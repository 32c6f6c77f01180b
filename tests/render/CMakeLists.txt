tilt_add_test(test_render SOURCES plot_test.cpp world_picture_test.cpp progress_test.cpp replay_page_test.cpp LIBS tilt_render tilt_checkers tilt_bound_checkers PkgConfig::CAIRO)

# `tiltlab render` / `replay` / `experiment` as processes (the io engineer's harness,
# tests/cli/run_program.hpp; registered here because tests/render is configured first).
if(TARGET tiltlab AND EXISTS ${PROJECT_SOURCE_DIR}/tests/cli/run_program.hpp)
  foreach(t cli_render cli_experiment)
    add_executable(test_${t} ${t}_test.cpp)
    target_link_libraries(test_${t} PRIVATE tilt_test_support GTest::gtest_main nlohmann_json::nlohmann_json
      PkgConfig::CAIRO)
    target_compile_definitions(test_${t} PRIVATE TILTLAB_EXE="$<TARGET_FILE:tiltlab>"
      TILT_CLI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(test_${t} tiltlab)
  endforeach()
  gtest_discover_tests(test_cli_render DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  gtest_discover_tests(test_cli_experiment DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS long)
endif()

# The headless-browser test of the replay page lives in tests/browser (label `browser`).
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/browser ${CMAKE_BINARY_DIR}/tests/browser)
# The replay page's own JavaScript simulator under node (a stub DOM, no browser): exits,
# lost counts and sensitive-cell flags against tiltlab simulate. Skipped without node.
find_program(TILT_NODE node)
if(TILT_NODE AND TARGET tiltlab)
  add_test(NAME replay_page_node
           COMMAND ${TILT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/replay_node_test.mjs $<TARGET_FILE:tiltlab>
                   ${CMAKE_CURRENT_BINARY_DIR}/replay_node_work)
  set_tests_properties(replay_page_node PROPERTIES TIMEOUT 300)
endif()
