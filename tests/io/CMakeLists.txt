tilt_add_test(test_io SOURCES formats_test.cpp summary_test.cpp shared_worlds_test.cpp file_io_test.cpp LIBS tilt_io)
