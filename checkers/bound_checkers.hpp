#pragma once
// Bound checkers for the paper's theorems (Mahadev et al., CASE 2016), issue 7. Each
// checker runs a planner on generated worlds, replays every plan with the independent
// validator (checkers::validate — a bound is never confirmed by a plan that does not
// work), compares the command count with the theorem's bound evaluated with an explicit
// constant, and fits the growth exponent on a log-log scale:
//   theorem1_pair     CollectAB, commands per pair <= n^3, n = width x height (Thm 1)
//   theorem1_refined  the same, against the bound the proof actually gives:
//                     max(W,H) * d0 (d0 + 1) / 2, d0 = the pair's starting distance
//   theorem2_work     CollectAB's elementary steps per pair <= (|dirs|+1) n^3 (Thm 2)
//   theorem3_swarm    Alg. 2 on the whole swarm, commands <= m n^3 (Thm 3)
//   theorem4_sticky   large particles, sticky target: commands <= m D, D = diameter (Thm 4)
//   corollary5_nxn    the same in n x n worlds: commands <= m D <= 2 n^3 for the empty
//                     square; growth against n compared with 3 (Cor. 5)
//   corollary6_square a filled square around the target: commands <= m D, growth
//                     against m compared with 3/2 (Cor. 6)
// docs/bounds.md explains each bound's constant and what the measurements show.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "checkers/bound_stats.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/world.hpp"
#include "tilt/plan/collect_ab.hpp"
#include "tilt/plan/plan_result.hpp"

namespace tilt::checkers {

/// Largest free-space distance between two cells of one component (BFS from every free
/// cell: O(F^2)); 0 for a single cell.
std::uint64_t free_space_diameter(const World& world);

/// One CollectAB run (small particles, discrete moves) measured against Theorems 1-3.
struct CollectAbMeasure {
  plan::Status status = plan::Status::LimitReached;
  StopReason stop_reason = StopReason::None;  ///< why the planner stopped early (None: it did not)
  bool valid = false;               ///< the validator accepted the plan
  std::string reason;               ///< validator's or planner's reason when not valid/found
  std::int64_t n = 0;               ///< width x height
  std::int64_t longest_side = 0;    ///< max(width, height)
  std::int64_t free_cells = 0;      ///< F
  std::int64_t particles = 0;       ///< m (occupied cells at the start)
  std::uint64_t commands = 0;       ///< whole plan
  std::uint64_t pairs = 0;          ///< CollectAB calls
  std::uint64_t max_pair_commands = 0;  ///< Theorem 1's quantity
  std::uint64_t max_pair_steps = 0;     ///< Theorem 2's quantity: rounds·|dirs|·F + commands
  double max_refined_ratio = 0;     ///< max over pairs of commands / (max(W,H)·d0(d0+1)/2)
  std::uint64_t worst_refined_pair = 0;  ///< index of that pair
  std::uint64_t worst_refined_commands = 0;  ///< that pair's commands
  double worst_refined_bound = 0;            ///< that pair's max(W,H)·d0(d0+1)/2
  double seconds = 0;
};

/// Runs plan::collect_ab with `strategy` and measures it; discrete small particles.
CollectAbMeasure measure_collect_ab(const World& world, plan::PairStrategy strategy, std::uint64_t seed,
                                    const Limits& limits);

/// One sticky-target run (large particles, discrete moves) measured against Theorem 4.
struct StickyMeasure {
  plan::Status status = plan::Status::LimitReached;
  StopReason stop_reason = StopReason::None;  ///< why the planner stopped early (None: it did not)
  bool valid = false;            ///< the validator accepted the plan (every particle delivered)
  std::string reason;
  std::int64_t n = 0;            ///< width x height
  std::int64_t side = 0;         ///< max(width, height)
  std::int64_t particles = 0;    ///< m (not delivered before the first move)
  std::uint64_t diameter = 0;    ///< D: diameter of the free space
  std::uint64_t eccentricity = 0;  ///< largest distance of a free cell from the target region
  std::uint64_t commands = 0;
  double seconds = 0;
};

/// Runs plan::collect_sticky and measures it. The world needs target cells.
StickyMeasure measure_sticky(const World& world, const Limits& limits);

/// One checked run of one checker.
struct BoundRun {
  std::string family;
  int size = 0;
  std::uint64_t seed = 0;
  std::string strategy;     ///< CollectAB pair choice ("" for sticky checkers)
  std::int64_t width = 0, height = 0, free_cells = 0, particles = 0;
  double x = 0;             ///< the size measure the bound is stated in (n, m·D, side, m)
  double observed = 0;      ///< commands (or steps)
  double bound = 0;         ///< the bound's value for this run
  double ratio = 0;         ///< observed / bound
  bool valid = false;       ///< plan accepted by the validator
  bool holds = false;       ///< valid and observed <= bound
  std::string status;       ///< planner status
  std::string note;         ///< why it does not hold, when it does not
  std::string world_tilt;   ///< the world as .tilt text, only when it does not hold
};

/// Least-squares growth of one family within a checker.
struct FamilyGrowth {
  std::string family;
  std::size_t runs = 0;
  double max_ratio = 0;
  LogLogFit fit;            ///< log observed against log x
  double x_min = 0, x_max = 0;
  double max_scaled = 0;    ///< largest observed / x^bound_exponent (no constant assumed)
  /// The whole 95% interval of the fitted exponent lies above the bound's exponent: the
  /// growth contradicts the O(x^k) claim on this family (no single run need exceed an
  /// explicit bound for that).
  bool exceeds_bound_exponent = false;
};

/// A checker's verdict over a sweep.
struct CheckerReport {
  std::string name;             ///< e.g. "theorem1_pair"
  std::string theorem;          ///< e.g. "Theorem 1"
  std::string bound;            ///< the bound in words, e.g. "commands per pair <= n^3"
  std::string x_label, y_label; ///< axes of the growth plot
  double bound_exponent = 0;    ///< exponent of the bound in x (3, 1, 1.5)
  bool holds = true;            ///< every run valid and within the bound
  std::vector<BoundRun> runs;
  double max_ratio = 0;         ///< largest observed / bound
  LogLogFit fit;                ///< over all runs
  std::vector<FamilyGrowth> families;
  std::size_t skipped = 0;      ///< runs stopped by limits (not counted, listed in the note)
  std::string note;
};

/// What a sweep covers.
struct SweepOptions {
  std::vector<std::string> families;  ///< empty: each checker's default families
  std::optional<int> min_size, max_size;  ///< family size range (default per checker)
  int seeds = 3;                      ///< seeds 1..seeds per size
  bool quick = false;                 ///< small sizes, about a minute in total
  std::vector<std::string> checkers;  ///< empty: all
  Limits limits;                      ///< per run
  /// Progress callback (checker, family, size) — may be empty.
  std::function<void(const std::string&, const std::string&, int)> progress;
};

/// Names of all checkers, in the order above.
const std::vector<std::string>& checker_names();

/// Runs the checkers over the sweep. Throws std::invalid_argument for unknown checker or
/// family names. The same as join_bound_units over run_bound_unit of every bound_units.
std::vector<CheckerReport> check_bounds(const SweepOptions& options);

/// One unit of a sweep: a family (or corollary 5's variant) at one size, every seed, for
/// all the checkers it feeds (one CollectAB or sticky measurement serves several), so that
/// units can run apart (`check bounds --jobs`, MPI ranks) and be joined in order.
struct BoundUnit {
  std::string kind;    ///< collect_ab, theorem4_sticky, corollary5_nxn or corollary6_square
  std::string family;  ///< the family, or square / square_0.2 / spiral for corollary5_nxn
  int size = 0;
};
/// A unit's runs and skipped runs per checker name.
struct BoundUnitRuns {
  std::map<std::string, std::vector<BoundRun>> runs;
  std::map<std::string, std::size_t> skipped;
};
/// The units of the sweep in check_bounds' order (std::invalid_argument for unknown names).
std::vector<BoundUnit> bound_units(const SweepOptions& options);
/// Runs one unit (calls options.progress once); std::invalid_argument for a size its family refuses.
BoundUnitRuns run_bound_unit(const SweepOptions& options, const BoundUnit& unit);
/// The reports of the checkers the sweep asks for, from its units' runs in unit order.
std::vector<CheckerReport> join_bound_units(const SweepOptions& options, const std::vector<BoundUnitRuns>& units);

/// Computes holds/max_ratio/fits of a report from its runs (used by check_bounds and by
/// the worst-case search).
void summarise(CheckerReport& report);

}  // namespace tilt::checkers
