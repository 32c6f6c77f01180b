#pragma once
// Theorem 4 of the paper: large particles, a sticky target region, discrete moves. Deliver
// one particle at a time — always the one nearest to the target region — along a shortest
// free-space path. The nearest particle is never blocked (every cell ahead of it on its
// path is nearer to the target than any particle, so it is empty), so each delivery takes
// exactly its distance <= D commands and m particles need <= m * D. The run checks this
// bound itself: D here is the largest free-space distance from the target region over the
// cells that can reach it (at most the diameter of the free space).
#include <cstdint>

#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/plan/plan_result.hpp"

namespace tilt::plan {

/// Theorem 4's bound as checked by collect_sticky.
struct StickyBound {
  std::uint64_t particles = 0;  ///< m: particles not delivered before the first move
  std::uint64_t distance = 0;   ///< D: largest distance from the target region
  std::uint64_t commands = 0;   ///< commands used (<= particles * distance)
};

/// Theorem 4: large particles, sticky target, discrete moves: deliver one particle at a
/// time by a shortest path to the target; <= m*D commands.
/// Status: Found (plan delivers every particle); Infeasible when some particle cannot
/// reach any target cell (or there is none); LimitReached on limits or when the model is
/// not large + sticky + discrete (note says so). Throws std::logic_error if the bound
/// m*D is ever exceeded (that would be a bug, not an outcome).
PlanResult collect_sticky(const Engine& engine, const Bitset& start, const Limits& limits);

/// Same, also reporting the checked bound.
PlanResult collect_sticky(const Engine& engine, const Bitset& start, const Limits& limits, StickyBound& bound);

}  // namespace tilt::plan
