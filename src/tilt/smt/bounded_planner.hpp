#pragma once
// Bounded-horizon reachability by Z3: "is there a plan of at most K commands reaching the
// goal?" answered with a shortest plan, a proof that none exists up to K (Z3 said unsat
// at every horizon 0..K), or unknown (time limit / Z3 gave up). The second, independent
// engine next to explicit search; it scales where the configuration space explodes
// (large particles, maximal moves). Encodings: encoding.hpp and docs/smt.md.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tilt/core/direction.hpp"
#include "tilt/core/goal.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::smt {

/// What a bounded search established.
enum class SmtStatus {
  Found,              ///< a plan of minimal length (every shorter horizon was unsat)
  NoneWithinHorizon,  ///< unsat at every horizon 0..max_horizon: a proof
  Unknown             ///< a time or memory limit hit, or Z3 answered unknown
};

/// "found" / "none_within_horizon" / "unknown".
std::string_view to_string(SmtStatus s);

/// Options of solve_bounded.
struct SmtOptions {
  Model model;                             ///< motion model (sticky resolved as by Engine)
  Goal goal;                               ///< what the plan must achieve
  std::optional<std::int32_t> designated;  ///< deliver: tracked particle (default: world's)
  std::uint32_t max_horizon = 30;          ///< largest horizon tried
  double max_seconds = 0;                  ///< wall-clock limit for the whole run, 0 = none
  /// Memory limit in MiB for the encoding's own stores plus Z3's allocator, 0 = none: no
  /// new horizon is encoded when the last step's growth would pass it, and Z3 runs under
  /// its global memory_max_size set to what is left (it then stops with unknown).
  std::size_t max_memory_mb = 0;
  bool prune_repeats = true;               ///< maximal moves: no command twice in a row
  bool want_smt2 = false;                  ///< keep the last query as SMT-LIB 2 text
};

/// One horizon's query.
struct HorizonRecord {
  std::uint32_t horizon = 0;  ///< number of commands
  std::string answer;         ///< "sat", "unsat" or "unknown"
  double seconds = 0;         ///< encoding + solving time of this horizon
  int variables = 0;          ///< variables in the formula so far
  std::size_t clauses = 0;    ///< clauses in the formula so far
};

/// Result of solve_bounded.
struct SmtAnswer {
  SmtStatus status = SmtStatus::Unknown;
  Plan plan;                      ///< Found: a shortest plan
  std::uint32_t horizon = 0;      ///< Found: plan length; None: max_horizon; Unknown: horizon being solved
  std::int64_t proven_none_up_to = -1;  ///< largest k with unsat at every horizon 0..k (-1: none)
  std::vector<HorizonRecord> horizons;  ///< one record per horizon tried
  std::uint64_t conflicts = 0;    ///< Z3 statistics (summed over the queries' final state)
  std::uint64_t decisions = 0;
  std::uint64_t propagations = 0;
  std::vector<std::pair<std::string, double>> statistics;  ///< every Z3 statistic, snake_case keys
  int variables = 0;              ///< final formula size
  std::size_t clauses = 0;
  double seconds = 0;             ///< wall-clock total
  double peak_memory_mb = 0;      ///< largest accounted memory (own stores + Z3's allocator), MiB
  std::string reason_unknown;     ///< Unknown: why ("time limit", "memory limit", or Z3's reason)
  std::string smt2;               ///< want_smt2: the last query (SMT-LIB 2, QF_UF Booleans)
  bool engine_replay_ok = false;  ///< Found: the fast engine's replay meets the goal
};

/// Solves horizons 0, 1, ... max_horizon incrementally (one Z3 solver, the goal of horizon
/// k enforced through an assumption literal, so clauses learnt at k are reused at k+1).
/// Throws std::invalid_argument for an inconsistent goal (no designated particle for
/// deliver, a goal cell that is not free, a configuration over the wrong grid).
SmtAnswer solve_bounded(const World& world, const SmtOptions& options);

/// Size of the encoding after each step, for docs/benchmarks.
struct EncodingGrowth {
  std::vector<int> variables;       ///< after horizon 0, 1, ..., k (goal of each included)
  std::vector<std::size_t> clauses;
};
/// Builds the k-step encoding without solving and reports its size per horizon.
EncodingGrowth encoding_growth(const World& world, const SmtOptions& options, std::uint32_t k);

}  // namespace tilt::smt
