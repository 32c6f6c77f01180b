// The MPI side of `tiltlab bench` (bench_mpi.hpp): a work queue on rank 0. Messages:
// a rank sends tag `result` (its previous row's JSON text; empty on its first request) and
// rank 0 answers tag `task` (an index) or tag `stop`.
#define OMPI_SKIP_MPICXX 1  // the C API only
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <cstdint>
#include <stdexcept>

#include "tilt/experiments/bench_mpi.hpp"

namespace tilt::experiments::detail {
namespace {

constexpr int tag_result = 1, tag_task = 2, tag_stop = 3;

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

}  // namespace

std::optional<MpiWorld> mpi_start() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) check(MPI_Init(nullptr, nullptr), "MPI_Init");
  MpiWorld w;
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &w.size);
  return w;
}

void mpi_finish() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Finalize();
}

void mpi_dispatch(const std::vector<std::size_t>& todo, const std::function<void(const std::string&)>& record) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::size_t next = 0;
  int serving = size - 1;  // ranks not yet told to stop
  std::string text;
  while (serving > 0) {
    MPI_Status st;
    check(MPI_Probe(MPI_ANY_SOURCE, tag_result, MPI_COMM_WORLD, &st), "MPI_Probe");
    int count = 0;
    MPI_Get_count(&st, MPI_CHAR, &count);
    text.assign(static_cast<std::size_t>(count), '\0');
    check(MPI_Recv(text.data(), count, MPI_CHAR, st.MPI_SOURCE, tag_result, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
    if (next < todo.size()) {
      const auto task = static_cast<std::uint64_t>(todo[next++]);
      check(MPI_Send(&task, 1, MPI_UINT64_T, st.MPI_SOURCE, tag_task, MPI_COMM_WORLD), "MPI_Send");
    } else {
      check(MPI_Send(nullptr, 0, MPI_UINT64_T, st.MPI_SOURCE, tag_stop, MPI_COMM_WORLD), "MPI_Send");
      --serving;
    }
    if (!text.empty()) record(text);  // after the answer, so the rank is not kept waiting on a write
  }
}

void mpi_serve(const std::function<std::string(std::size_t)>& run) {
  std::string result;
  while (true) {
    check(MPI_Send(result.data(), static_cast<int>(result.size()), MPI_CHAR, 0, tag_result, MPI_COMM_WORLD), "MPI_Send");
    MPI_Status st;
    std::uint64_t task = 0;
    check(MPI_Recv(&task, 1, MPI_UINT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &st), "MPI_Recv");
    if (st.MPI_TAG == tag_stop) return;
    result = run(static_cast<std::size_t>(task));
  }
}

}  // namespace tilt::experiments::detail
