#pragma once
// A planner for small particles with discrete moves on worlds of 10^5..10^6 cells that
// builds no pair table and no per-pair storage: its tables are a few arrays over the grid.
//
// Forward, from the start configuration:
// - **Merge step.** When some command merges particles (k - |C·d| > 0), apply the one that
//   merges the most. Counting costs O(words) per command while the swarm is dense (bitset
//   engine), O(occupied cells) once it is sparse (the swarm is then a list of cells). On
//   the leaf 99 such commands take 8,493 particles down to 352 cells.
// - **Endgame.** At the first stall, the backward beam (beam.hpp, width endgame_width) from
//   the current configuration; it needs only to cover the remaining cells.
// - **Pair step** (endgame_width 0, or when the beam stops at a limit). A sequence of up to
//   `lookahead` commands that merges (small swarms), else CollectAB(a, b) on a close pair
//   of occupied cells (a multi-source breadth-first search from all of them, stopped where
//   two searches meet): move a onto b's current position by a shortest path, again and
//   again (paper Alg. 2; Theorem 1 says a and b merge), one command at a time on the whole
//   swarm, until any two particles merge. Each round costs one search bounded by the
//   pair's distance, in the free space around the pair.
// Every step removes at least one occupied cell, so the planner ends; the plan is then
// post-optimised (plan_shortening.hpp, light settings) within the time left, and its
// proven lower bound comes from scale_bounds.hpp. Measured (docs/benchmarks.md, "Growth at
// scale"): the leaf in 1,125 moves; on 10^5-cell worlds the beam endgame costs width x grid
// words per command and the CollectAB endgame's plans are long, so the issue-22 targets
// there are not met yet.
#include <cstddef>

#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/plan/plan_result.hpp"

namespace tilt::plan {

/// Options of scale_collect().
struct ScaleOptions {
  bool shorten = true;         ///< post-optimise the plan (plan_shortening.hpp)
  double shorten_share = 0.5;  ///< under a time limit: share of the time left that the post-optimisation may use
  bool lower_bound = true;     ///< compute the lower bound of scale_bounds.hpp
  /// Width of the backward beam (beam.hpp) run once from the configuration where the merge
  /// steps first stall (0: CollectAB steps only). Its cost is width x grid words per
  /// command of the rest of the plan — not linear, but on the leaf it halves the plan.
  std::size_t endgame_width = 12;
  double endgame_share = 0.7;  ///< under a time limit: share of the time left the beam may use
  std::size_t lookahead = 3;  ///< sparse swarm: sequences of up to this many commands tried before a pair step
};

/// Collects small particles under discrete moves (see above). Status: Found (never claimed
/// optimal); Infeasible when the particles lie in several free-space components (checked
/// first, in linear time); LimitReached when a limit stops it (max_seconds, polled every
/// command; max_horizon = plan length; max_nodes = merge and pair steps; max_memory_mb is
/// checked against the planner's linear tables before they are allocated), or for large
/// particles / maximal moves, which it does not handle. lower_bound: scale_lower_bound().
PlanResult scale_collect(const Engine& engine, const Bitset& start, const Limits& limits,
                         const ScaleOptions& options = {});

}  // namespace tilt::plan
