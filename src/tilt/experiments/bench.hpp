#pragma once
// `tiltlab bench`: the runner of sweeps (OMPL's benchmark tool and the SAT competitions'
// runners are the model). A sweep is the cross product worlds × algorithms × models ×
// particle kinds × seeds under one limit set; each run is one call of the collection front
// door (plan::collect, which also validates every plan), made in a child process, and
// becomes one row (bench_rows.hpp). Rows are appended and flushed as runs end, so a rerun
// of the same command skips what is done; `--jobs N` runs N at once, `--shard K/N` runs
// every N-th run, and under `mpirun` rank 0 hands runs to the other ranks one at a time.
// docs/bench.md describes the command and every column.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tilt/core/limits.hpp"
#include "tilt/experiments/bench_inputs.hpp"

namespace tilt::experiments {

/// What a sweep runs.
struct BenchSettings {
  std::vector<std::string> inputs;      ///< worlds, folders, globs, families, @lists
  std::vector<std::string> algorithms;  ///< plan::Algorithm names, optionally NAME:STRATEGY
  std::vector<std::string> models{"discrete"};
  std::vector<std::string> particles{"small"};
  std::vector<std::uint64_t> seeds{1};  ///< the request's seed (collect_ab's random pair choice)
  Limits limits;                        ///< the same for every run
  unsigned threads = 1;                 ///< exact search threads per run (parallelism comes from jobs)
};

/// One run of the cross product.
struct RunSpec {
  std::size_t world = 0;  ///< index into Sweep::worlds()
  std::string algorithm;
  std::string model;
  std::string particles;
  std::uint64_t seed = 1;
};

/// What a run does: `check` refuses an algorithm name it does not know (InputError), and
/// `run` computes the result columns of a row (status, length, ...; bench_rows.hpp) in the
/// run's child process.
struct RunKind {
  std::function<void(const std::string& algorithm)> check;
  std::function<nlohmann::json(const World& world, const RunSpec& run, const BenchSettings& settings)> run;
};
/// Runs through the collection front door, plan::collect (which validates every plan): the
/// result columns come from plan::to_json, the vocabulary of `tiltlab collect --json`. A
/// request the world or model does not allow (collect_ab with large particles) gives status
/// "error" with the message in `note`.
RunKind collect_runs();

/// The worlds and runs of a sweep, in a fixed order (worlds outermost, then algorithms,
/// models, particle kinds and seeds), the same on every rank and shard.
class Sweep {
 public:
  /// Loads every world and checks every name; throws InputError.
  explicit Sweep(BenchSettings settings, RunKind kind = collect_runs());
  const BenchSettings& settings() const { return settings_; }
  const std::vector<WorldSource>& worlds() const { return worlds_; }
  const std::vector<RunSpec>& runs() const { return runs_; }
  /// The columns that name a run (identity, settings, version, host); results are null.
  nlohmann::json settings_row(std::size_t run) const;
  /// Makes one run (RunKind::run) and returns its complete row.
  nlohmann::json run(std::size_t run) const;

 private:
  BenchSettings settings_;
  RunKind kind_;
  std::vector<WorldSource> worlds_;
  std::vector<std::string> hashes_;
  std::vector<RunSpec> runs_;
};

/// How to execute a sweep.
struct ExecOptions {
  unsigned jobs = 1;                 ///< runs at once on this machine (each rank under MPI)
  unsigned shard = 1, shards = 1;    ///< run only the runs i with i % shards == shard - 1
  std::vector<std::string> outputs;  ///< .csv / .jsonl files; none: CSV on stdout (no resuming)
  bool progress = true;              ///< the progress line on stderr
  bool retry_failed = false;         ///< run again the rows whose status is error or crashed
};

/// What a sweep did.
struct BenchSummary {
  std::size_t runs = 0;     ///< runs of this shard
  std::size_t skipped = 0;  ///< already in the output
  std::size_t done = 0;     ///< run now
  std::size_t failed = 0;   ///< of those: status error or crashed
};

/// Runs a sweep (see the header comment); under mpirun with more than one rank, only rank 0
/// writes and its summary counts the whole sweep. Throws InputError for bad options.
BenchSummary run_bench(const Sweep& sweep, const ExecOptions& options);

/// The runs of shard `shard` of `shards` (1-based) among `count`.
std::vector<std::size_t> shard_runs(std::size_t count, unsigned shard, unsigned shards);

/// Joins shard files (CSV or JSON Lines) into `output`: every row once (by its run's key;
/// later files win), sorted by the `run` column. Returns the rows written.
std::size_t merge_rows(const std::vector<std::string>& inputs, const std::string& output);

/// What `bench sbatch` needs besides the sweep's own arguments.
struct SbatchOptions {
  unsigned shards = 1;                ///< array tasks
  unsigned cpus = 1;                  ///< cpus per task (= --jobs of each task)
  std::string output = "results.csv"; ///< the merged file; shards go beside it
  std::string time;                   ///< Slurm --time per task; empty: estimated from the limits
  std::string program = "tiltlab";    ///< how to call tiltlab on the cluster
};
/// A Slurm array script: task K runs `bench ARGS --shard K/N --jobs C --out OUT.shardK.csv`,
/// and the last lines say how to merge. `args` are the sweep's arguments, quoted as needed.
std::string sbatch_script(const std::vector<std::string>& args, const SbatchOptions& options, std::size_t run_count,
                          double max_seconds);

/// Whether this process was started by mpirun with more than one rank.
bool launched_by_mpi();
/// Whether this tiltlab was built with MPI.
bool mpi_built();

/// The tiltlab version (the `tiltlab_version` column).
std::string tiltlab_version();

}  // namespace tilt::experiments
