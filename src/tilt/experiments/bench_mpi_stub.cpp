// A tiltlab built without MPI: never started by mpirun as far as the runner is concerned
// (run_bench refuses a multi-rank launch instead of letting every rank run the whole sweep).
#include <stdexcept>

#include "tilt/experiments/bench_mpi.hpp"

namespace tilt::experiments::detail {

std::optional<MpiWorld> mpi_start() { return std::nullopt; }
void mpi_finish() {}
void mpi_dispatch(const std::vector<std::size_t>&, const std::function<void(const std::string&)>&) {
  throw std::logic_error("tiltlab was built without MPI");
}
void mpi_serve(const std::function<std::string(std::size_t)>&) { throw std::logic_error("tiltlab was built without MPI"); }

}  // namespace tilt::experiments::detail
