#pragma once
// Shared helpers of the pair-merging heuristics (greedy, beam): walking a pair-graph
// distance down to a merge word, finding the occupied pair with the smallest merge
// distance, and the pair-distance statistics of a configuration. Small particles only;
// the PairGraph must be built for the engine's move kind.
#include <cstdint>
#include <vector>

#include "tilt/analysis/pair_graph.hpp"
#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"

namespace tilt::plan {

/// A shortest merge word of the particles at grid cells a and b (empty when a == b or
/// when they cannot be merged — check pg.distance first): each command lowers the pair
/// distance by one; among several, the first in the world's letter order.
Plan merge_word(const Engine& engine, const analysis::PairGraph& pg, std::int32_t a, std::int32_t b);

/// An occupied pair with the smallest merge distance.
struct ClosestMerge {
  std::int32_t a = no_cell, b = no_cell;  ///< dense free-cell indices (a < b); no_cell when none
  std::int32_t distance = -1;             ///< their merge distance; -1 when no pair merges
};
/// Scans the occupied pairs (given as dense indices), skipping unmergeable ones; stops
/// early at distance 1.
ClosestMerge closest_merge(const analysis::PairGraph& pg, const std::vector<std::int32_t>& dense_cells);

/// The occupied cells of a configuration as dense free-cell indices, increasing.
std::vector<std::int32_t> dense_cells(const World& world, const Bitset& config);

/// Largest merge distance over occupied pairs (a lower bound on the remaining plan
/// length); -1 when some pair cannot merge.
std::int32_t max_merge_distance(const analysis::PairGraph& pg, const std::vector<std::int32_t>& dense_cells);

}  // namespace tilt::plan
