# One GoogleTest executable per part. tilt_test_support holds shared helpers
# (random worlds, shared-data lookup).
add_library(tilt_test_support STATIC support/test_support.cpp)
target_include_directories(tilt_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(tilt_test_support PUBLIC tilt_core GTest::gtest)
target_compile_definitions(tilt_test_support PUBLIC TILT_SHARED_DIR="${TILT_SHARED_DIR}"
  TILT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# tilt_add_test(NAME SOURCES... LIBS ...): a GoogleTest executable registered with CTest.
function(tilt_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE tilt_test_support GTest::gtest_main ${T_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(part core io checkers analysis geometry plan smt generate render reductions cli limits bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
