#pragma once
// Runs tasks in child processes, at most `jobs` at once (fork, then a pipe carries the
// task's text result back). A child has its own address space, so a run's memory limit
// (RLIMIT_AS) and a crash or a kill touch only that run; the parent stays small and
// single-threaded. Used by `tiltlab bench` for --jobs and by each MPI rank, and by the
// other sweeps (check bounds, check worst, experiment paper) through unit_map (unit_sweep.hpp).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tilt::experiments {

/// Hard limits for each child (0 = none).
struct ChildLimits {
  double kill_after_seconds = 0;      ///< SIGKILL a child that runs longer (a hang, a runaway)
  std::uint64_t address_space_mb = 0; ///< RLIMIT_AS of the child
};

/// How one task ended.
struct ChildOutcome {
  std::size_t task = 0;
  bool ok = false;      ///< the child exited 0 after writing its result
  std::string output;   ///< what the child wrote (its result) when ok
  std::string failure;  ///< why not ok: "killed by signal 11", "exit status 3", "killed after 30 s"
  double seconds = 0;   ///< wall-clock time of the child
};

/// Runs work(task) for every task in its own child process, `jobs` at a time, and calls
/// done() in the parent as each one ends (in completion order). `work` runs in the child
/// and returns the text to send back; an exception in it ends the child with status 3 and
/// its message on stderr.
void run_in_children(const std::vector<std::size_t>& tasks, unsigned jobs, const ChildLimits& limits,
                     const std::function<std::string(std::size_t)>& work,
                     const std::function<void(const ChildOutcome&)>& done);

}  // namespace tilt::experiments
