tilt_add_test(test_geometry SOURCES geometry_test.cpp LIBS tilt_geometry tilt_io)
