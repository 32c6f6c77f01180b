#pragma once
// Lower bounds on the length of any plan that collects small particles, computed without
// quadratic tables, so that they exist on worlds of 10^5..10^6 cells (docs/algorithms.md,
// "Lower bounds at scale"):
//
// - **Gathering radius.** A plan of length L that collects the swarm ends with every particle
//   on one cell m, and a lone small particle needs at least dist(s, m) commands to go from s
//   to m, where dist is the shortest command count in the single-particle transition graph
//   (small particles move exactly as if alone). So L >= min_m max_{s in S} dist(s, m) for
//   any set S of initial particles. S is a handful of far-apart particles (farthest-point
//   sampling), one breadth-first search each.
// - **Pair merge distance.** The two particles of a pair must meet: L >= the merge distance
//   of any initial pair. A breadth-first search in the product of two copies of the world,
//   started at the pair of the two farthest sampled particles and stopped by a node budget,
//   proves merge distance >= (last fully explored depth + 1), or finds it exactly.
#include <cstdint>
#include <vector>

#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"

namespace tilt::plan {

/// Options of scale_lower_bound().
struct ScaleBoundOptions {
  std::size_t samples = 8;                ///< far-apart particles for the gathering radius
  /// Pair states the merge-distance search may store (2^18: ~0.5 s; 2^21 took 3-4 s on the
  /// leaf and the 10^5-cell maps and raised no bound but the leaf's, by one).
  std::uint64_t pair_nodes = 1u << 18;
};

/// A proven lower bound and where it comes from.
struct ScaleBound {
  std::uint64_t value = 0;                ///< max(radius, pair_depth); 0 for <= 1 particle
  std::uint64_t radius = 0;               ///< gathering radius of the sampled particles
  std::vector<std::int32_t> sample;       ///< the sampled particles (grid cells)
  std::uint64_t pair_depth = 0;           ///< merge distance of `pair` is at least this
  bool pair_exact = false;                ///< whether pair_depth is that merge distance exactly
  std::int32_t pair_a = no_cell, pair_b = no_cell;  ///< the pair searched (grid cells)
  std::uint64_t pair_states = 0;          ///< pair states the search stored
};

/// Gathering-radius and pair-merge-distance bounds for collecting `start` (small
/// particles, either move kind). Linear memory in the grid plus options.pair_nodes states;
/// honours limits.max_seconds (a stopped search keeps the depth it completed). Particles
/// in different components: value is 0 (no plan exists; this is not the place to say so).
ScaleBound scale_lower_bound(const Engine& engine, const Bitset& start, const Limits& limits,
                             const ScaleBoundOptions& options = {});

}  // namespace tilt::plan
