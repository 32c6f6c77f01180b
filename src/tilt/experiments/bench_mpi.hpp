#pragma once
// Internal to the sweep runner: the MPI side of `tiltlab bench` (bench_mpi.cpp, built when
// CMake finds MPI; bench_mpi_stub.cpp otherwise). Rank 0 hands out runs one at a time to
// whichever rank asks next (dynamic load balancing: a long run holds up only its rank) and
// records the rows the ranks send back; the other ranks only run.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tilt::experiments::detail {

/// This process's place among the ranks.
struct MpiWorld {
  int rank = 0;
  int size = 1;
};

/// Starts MPI when mpirun launched this process (else nothing).
std::optional<MpiWorld> mpi_start();
/// Ends MPI (after mpi_start).
void mpi_finish();
/// Rank 0: sends every task of `todo` to a rank that asks, calls `record` with each row text
/// returned, then tells every rank to stop. With `todo` empty it only stops the ranks (also
/// the way to release them when rank 0 fails before handing out work).
void mpi_dispatch(const std::vector<std::size_t>& todo, const std::function<void(const std::string&)>& record);
/// Other ranks: asks rank 0 for tasks and sends back run(task) until told to stop.
void mpi_serve(const std::function<std::string(std::size_t)>& run);

}  // namespace tilt::experiments::detail
