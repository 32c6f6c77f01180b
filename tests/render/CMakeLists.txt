tilt_add_test(test_render SOURCES plot_test.cpp world_picture_test.cpp progress_test.cpp replay_page_test.cpp LIBS tilt_render tilt_checkers PkgConfig::CAIRO)
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/browser ${CMAKE_BINARY_DIR}/tests/browser)
