#pragma once
// Greedy pair merging for small particles (Eppstein 1990, "Reset sequences for monotonic
// automata"): while more than one cell is occupied, pick an occupied pair and apply a
// shortest merge word of it (read off the pair graph) to the whole configuration.
// Eppstein's rule picks the pair with the smallest merge distance. The "rate" rule looks at
// the `candidates` occupied pairs with the smallest merge distances and applies the prefix
// of their merge words that removes the most occupied cells per command. Measured on the
// 8,493-cell leaf (docs/benchmarks.md): Eppstein 1,819 moves, rate 1,580 (8 candidates) to
// 1,820 (48) — a small and erratic gain; the backward beam (beam.hpp) is far better there.
// Both rules always make progress (a full merge word removes at least one cell), so every
// plan they return collects; the result is then post-optimised (plan_shortening.hpp).
#include <cstddef>
#include <string_view>

#include "tilt/analysis/pair_graph.hpp"
#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/plan/plan_result.hpp"

namespace tilt::plan {

/// Which pair (and how much of its word) the greedy applies.
enum class GreedyRule {
  Eppstein,  ///< the whole merge word of an occupied pair with the smallest merge distance
  Rate       ///< the prefix with the most cells removed per command among `candidates` pairs
};

/// Options of greedy_collect().
struct GreedyOptions {
  GreedyRule rule = GreedyRule::Rate;
  std::size_t candidates = 8;  ///< Rate: how many closest pairs are tried per step
  bool shorten = true;          ///< post-optimise the plan (plan_shortening.hpp)
};

/// "eppstein" / "rate".
std::string_view to_string(GreedyRule r);

/// Greedy collection of small particles from `start` with pair-graph merge words.
/// `pairs` must be built for engine.model().move. Status: Found; Infeasible when some
/// occupied pair can never be merged (no collecting plan exists); LimitReached when a
/// limit stops it (max_seconds, max_horizon = plan length, max_nodes = merge steps) or,
/// under maximal moves, when a merge word would make another pair unmergeable.
/// lower_bound is the largest pair merge distance in `start`.
PlanResult greedy_collect(const Engine& engine, const Bitset& start, const analysis::PairGraph& pairs,
                          const Limits& limits, const GreedyOptions& options = {});

}  // namespace tilt::plan
