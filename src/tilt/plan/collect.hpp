#pragma once
// The front door of the collection question (`tiltlab collect`, Python's
// `tiltlab.collect`): one call takes a world, its model, a request and a budget and
// returns a validated result. It holds the policy that used to live in the program: the
// `auto` choice, the checks of a request against the model (with the messages users see),
// the fall-backs, the division of one budget between stages, the lower bound proven at
// hand for every algorithm, and the independent validator's replay of every plan.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "tilt/core/limits.hpp"
#include "tilt/core/slip.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"
#include "tilt/plan/plan_result.hpp"
#include "tilt/plan/sticky_target.hpp"

namespace tilt::plan {

/// The planners a request may ask for.
enum class Algorithm { Auto, Bfs, Exact, CollectAb, Greedy, Beam, Sticky, Scale };
/// "auto", "bfs", "exact", "collect_ab", "greedy", "beam", "sticky", "scale".
std::string_view to_string(Algorithm a);
/// The algorithm of a name above, if it is one.
std::optional<Algorithm> parse_algorithm(std::string_view name);
/// The names above, comma separated (for messages and help).
std::string algorithm_names();

/// What to compute.
struct CollectRequest {
  Algorithm algorithm = Algorithm::Auto;
  /// collect_ab: closest, furthest, connect_to_first (default), random, first_to_last;
  /// greedy: backward (default), eppstein, rate. Empty: the default.
  std::string strategy;
  std::uint64_t seed = 1;            ///< collect_ab's random pair choice
  std::size_t width = 0;             ///< greedy/beam width (0: the planner's default)
  std::optional<std::int32_t> cell;  ///< small particles: collect on this grid cell
  unsigned threads = 0;              ///< exact search threads (0: one per core)
  bool progress = true;              ///< draw a live line on a terminal (stderr)
  /// Worlds with exits: initial particles a plan may lose (`any_loss`: all but one).
  std::size_t allow_loss = 0;
  /// Worlds with sensitive cells: allow particles to rest on them.
  bool ignore_sensitive = false;
  /// After a plan is found and verified, estimate its collection probability under this
  /// slip probability (core/slip.hpp) with `slip_trials` trials seeded by `seed`.
  std::optional<double> evaluate_slip;
  std::uint64_t slip_trials = 1000;
};

/// What `collect` returns: the planner's result with the request's context.
struct CollectResult : PlanResult {
  Algorithm requested = Algorithm::Auto;
  Model model;
  bool sticky = false;                 ///< whether sticky targets were in force
  std::int32_t free_cells = 0;
  std::uint64_t particle_count = 0;    ///< particles at the start
  std::optional<std::int32_t> cell;    ///< the requested collection cell
  std::optional<bool> verified;        ///< the validator's answer; absent when no plan
  std::optional<std::uint64_t> lost;   ///< worlds with exits: initial particles the plan loses
  std::optional<std::uint64_t> max_horizon;  ///< the horizon asked for, if any
  /// collect_ab: the calls and the largest one.
  std::optional<std::uint64_t> pairs;
  std::optional<std::uint64_t> max_pair_commands;
  std::optional<std::uint64_t> seed;
  /// evaluate_slip: the plan's slip estimate (absent when there is no plan).
  std::optional<SlipStats> slip;
  /// sticky (Theorem 4): the bound it checked.
  std::optional<StickyBound> sticky_bound;
};

/// Seconds `auto` gives the exact stage when the budget has no time limit.
inline constexpr double auto_exact_seconds = 60;
/// Worlds up to this many free cells go to the exact solver under `auto`.
inline constexpr std::int32_t auto_exact_cells = 120;

/// Answers the collection question. In a world with exits, or sensitive cells the request
/// does not ignore, auto, exact and bfs answer by the constrained breadth-first search of
/// analysis/constrained_search.hpp (optimal under the constraints); greedy, beam and
/// collect_ab (small particles) by their constrained forms (constrained_heuristics.hpp,
/// collect_ab with a guard), which take only commands the goal allows and say "limit
/// reached" where they get stuck; greedy and beam with large particles by the constrained
/// search within the limits; sticky and scale are refused with one line. Throws InputError for a request that does not fit the
/// world or model (one line, naming the option), std::runtime_error if a plan fails the
/// independent validator (a bug). Status Found (with a validated plan), Infeasible
/// (proven), LimitReached (stop_reason says which; the best plan found, if any).
/// `budget.limits().max_horizon` bounds the plan length for every algorithm: a plan
/// longer than it is not returned.
CollectResult collect(const World& world, const Model& model, const CollectRequest& request, const Budget& budget);

/// The result in the JSON vocabulary of docs/json.md (without the `world` field, which
/// names the input and belongs to the caller).
nlohmann::json to_json(const CollectResult& r, const World& world);

}  // namespace tilt::plan
