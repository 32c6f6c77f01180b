#pragma once
// Worst-case search (issue 7, beyond the paper): local search over the worlds inside a
// fixed W × H box (flip one cell at a time, keep the free space connected, every free
// cell holding a particle) that maximises a planner's command count — Alg. 2 with one
// pair rule (whole swarm or worst pair), the best of the five rules, or the exact optimum
// (exact_search, small boxes only). Simulated annealing with a seeded schedule; every
// plan of the final world is replayed by the validator. The exact optimum of small
// particles from "every cell full" is the shortest reset word of the grid automaton, so
// its worst values are compared with Černý's (F-1)^2 and the cubic upper bound (F^3-F)/6.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tilt/core/limits.hpp"
#include "tilt/core/world.hpp"
#include "tilt/plan/collect_ab.hpp"

namespace tilt::checkers {

/// What the search maximises.
enum class WorstObjective {
  CollectAbSwarm,  ///< Alg. 2 with `strategy`: commands for the whole swarm
  CollectAbPair,   ///< Alg. 2 with `strategy`: largest per-pair command count (Theorem 1)
  BestHeuristic,   ///< the shortest Alg. 2 plan over the five pair rules
  Exact            ///< the optimum (exact_search); worlds whose search hits a limit score 0
};

/// "collect_ab", "collect_ab_pair", "best_heuristic", "exact".
std::string_view to_string(WorstObjective o);
/// Parses the names above.
std::optional<WorstObjective> parse_worst_objective(std::string_view s);

/// Search settings.
struct WorstOptions {
  int width = 5, height = 5;
  WorstObjective objective = WorstObjective::CollectAbSwarm;
  plan::PairStrategy strategy = plan::PairStrategy::ConnectToFirst;
  double exponent = 3;          ///< k in the reported score commands / n^k (n = W·H)
  int iterations = 2000;        ///< proposed flips
  std::uint64_t seed = 1;
  double start_density = 0.25;  ///< obstacle density of the random start
  Limits limits;                ///< per evaluation (exact search: keep small)
};

/// Result of a search.
struct WorstResult {
  World world;                  ///< the worst world found (W × H grid, not cropped)
  std::uint64_t commands = 0;   ///< its objective value
  double score = 0;             ///< commands / n^k
  bool optimal = true;          ///< Exact: the value is a proven optimum
  bool valid = false;           ///< the final world's plan passed the validator
  std::int64_t free_cells = 0;  ///< F of the worst world
  int evaluations = 0, improvements = 0;
  std::vector<std::uint64_t> trace;  ///< best value after each improvement
  explicit WorstResult(World w) : world(std::move(w)) {}
};

/// Evaluates the objective on one world (small particles, discrete moves, every free cell
/// full). Returns nothing when a limit stopped the planner or the plan failed validation.
std::optional<std::uint64_t> worst_objective_value(const World& world, const WorstOptions& options,
                                                   bool* optimal = nullptr);

/// Runs the local search.
WorstResult worst_search(const WorstOptions& options);

}  // namespace tilt::checkers
