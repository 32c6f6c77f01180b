add_library(tilt_core world.cpp engine.cpp direction.cpp model.cpp progress.cpp)
target_include_directories(tilt_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
