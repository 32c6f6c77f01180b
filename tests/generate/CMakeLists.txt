tilt_add_test(test_generate SOURCES polyomino_test.cpp families_test.cpp vascular_oracle_test.cpp LIBS tilt_generate)
