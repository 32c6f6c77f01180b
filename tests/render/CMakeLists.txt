tilt_add_test(test_render SOURCES plot_test.cpp LIBS tilt_render PkgConfig::CAIRO)
