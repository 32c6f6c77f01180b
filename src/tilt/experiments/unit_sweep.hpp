#pragma once
// The sweeps other than `tiltlab bench` — `check bounds`, `check worst` and `experiment
// paper` — are lists of independent units whose outputs the command joins (fits, tables,
// figures). unit_map spreads such a list over every core (--jobs), over MPI ranks (mpirun),
// or over the tasks of a job array (--shard K/N --units-out FILE, then --merge FILE...),
// on the same runner as bench (run_in_children, mpi_dispatch / mpi_serve). docs/bench.md
// "Other sweeps" describes the options and the units file.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tilt::experiments {

/// How a command runs its units.
struct UnitOptions {
  unsigned jobs = 1;                ///< units at once on this machine, each in its own process
  unsigned shard = 0, shards = 0;   ///< --shard K/N: only units i with i % N == K - 1 (0/0: all)
  std::string units_out;            ///< --units-out FILE.jsonl: write the units there and stop
  std::vector<std::string> merge;   ///< --merge FILE...: take every unit from these files, run none
  bool progress = false;            ///< units done/total on stderr while they run in children or on ranks
};

/// Thrown on an MPI rank other than 0 by a unit map once rank 0 has no more units for it:
/// the rank has done its share and ends quietly (exit 0, nothing printed).
struct RankServed {};

/// Thrown by a unit map with --units-out once the shard's units are all in its file: the
/// command ends there (exit 0) and prints `message` on stderr ("check bounds: shard 2/3: 14
/// units, 0 already in s2.jsonl, 14 run now").
struct ShardWritten {
  std::size_t units = 0, skipped = 0, done = 0;
  std::string message;
};

/// How a sweep's units are run: map(n, work) returns work(i)'s text for every i < n, in
/// index order (the same type as checkers::TaskMap, which the checkers take). Empty: the
/// caller runs the units one after another in its own process.
using UnitMap = std::function<std::vector<std::string>(std::size_t, const std::function<std::string(std::size_t)>&)>;

/// The map of a sweep's units. work(i) must return JSON text (an object or array).
/// - plain: under mpirun with more than one rank, rank 0 hands the units out one at a time
///   to the ranks that ask (each unit in a child there; the other ranks end with
///   RankServed); otherwise `jobs` children at once; for jobs 1, an empty map (the caller
///   runs the units itself, in this process).
/// - with `units_out` (and optionally a shard): runs the shard's units that the file does
///   not hold yet (as above: children or MPI ranks), appends one JSON line per unit as each
///   ends — {"sweep": settings, "unit": i, "units": n, "result": work(i)} — and throws
///   ShardWritten. A rerun skips the units already in the file.
/// - with `merge`: runs nothing and returns every unit's result from the files (a unit in
///   two files: the later file's line); InputError naming the units no file holds.
/// `settings` is the sweep's identity (the options that decide its units and their
/// results): a unit line counts only for the same settings and unit count. `what` names a
/// unit in errors ("check bounds: unit"). A unit whose child fails ends the map with
/// std::runtime_error naming it (with --units-out, after the other units were written).
/// InputError for a bad combination (--shard without --units-out, --merge with --shard or
/// under mpirun, a units file that is not .jsonl) and under mpirun without MPI built in.
UnitMap unit_map(const UnitOptions& options, const std::string& what, const nlohmann::json& settings);

}  // namespace tilt::experiments
