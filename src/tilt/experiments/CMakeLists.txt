# Sweeps over many worlds (`tiltlab bench`): inputs, rows, child processes, the runner, and
# its MPI side when CMake finds MPI (the program works the same without it); the paper's
# experiments (`tiltlab experiment paper`, paper.cpp).
option(TILT_MPI "Build MPI support into tiltlab bench when MPI is found" ON)
add_library(tilt_experiments
  bench_inputs.cpp
  bench_rows.cpp
  child_pool.cpp
  unit_sweep.cpp
  bench.cpp
  bench_report.cpp
  bench_collect.cpp
  paper.cpp
)
target_include_directories(tilt_experiments PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tilt_experiments PUBLIC tilt_core nlohmann_json::nlohmann_json
  PRIVATE tilt_plan tilt_io tilt_generate tilt_render tilt_checkers)
target_compile_definitions(tilt_experiments PRIVATE TILT_VERSION="${PROJECT_VERSION}")
if(TILT_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(TILT_MPI AND MPI_CXX_FOUND)
  message(STATUS "tiltlab bench: MPI support (${MPI_CXX_LIBRARIES})")
  target_sources(tilt_experiments PRIVATE bench_mpi.cpp)
  target_link_libraries(tilt_experiments PRIVATE MPI::MPI_CXX)
  target_compile_definitions(tilt_experiments PRIVATE TILT_HAVE_MPI)
  set(TILT_MPIEXEC "${MPIEXEC_EXECUTABLE}" CACHE INTERNAL "mpirun for the bench tests")
else()
  target_sources(tilt_experiments PRIVATE bench_mpi_stub.cpp)
  set(TILT_MPIEXEC "" CACHE INTERNAL "mpirun for the bench tests")
endif()
