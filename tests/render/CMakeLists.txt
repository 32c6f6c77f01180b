tilt_add_test(test_render SOURCES plot_test.cpp world_picture_test.cpp progress_test.cpp LIBS tilt_render tilt_checkers PkgConfig::CAIRO)
