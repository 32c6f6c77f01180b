#pragma once
// Structural facts about a world's free space that `tiltlab info` reports: face-connected
// components and the diameter (largest shortest-path distance between two free cells of
// one component). The diameter is computed exactly with iFUB (Crescenzi, Grossi, Habib,
// Lanzi, Marino: "On computing the diameter of real-world undirected graphs", TCS 2013):
// a 4-sweep picks a central start u; eccentricities of cells far from u, level by level,
// raise the lower bound until it exceeds twice the next level — a proof of exactness that
// usually needs a handful of BFS runs instead of one per cell. With a work limit the
// answer may stay a proven interval [lower, upper]. Memory: 12 bytes per free cell (16
// while the components are counted) plus a bit per grid cell for the holes, beyond the
// World itself.
#include <cstdint>

#include "tilt/core/limits.hpp"
#include "tilt/core/world.hpp"

namespace tilt::io {

/// Components and diameter of a world's free space.
struct WorldSummary {
  std::int64_t components = 0;         ///< face-connected components of free space
  std::int64_t largest_component = 0;  ///< cells in the largest component
  std::int64_t diameter = 0;           ///< exact diameter, or the best proven lower bound
  std::int64_t diameter_upper = 0;     ///< proven upper bound (== diameter when exact)
  bool diameter_exact = false;         ///< whether diameter is proven exact
  std::int64_t bfs_runs = 0;           ///< breadth-first searches the diameter needed
  /// Holes of the free space (8-connected obstacle regions not reaching the border, the
  /// count geometry::free_space_geometry finds with CGAL, in linear time); -1 for 3D.
  std::int64_t holes = -1;
  /// Why the diameter stayed a proven interval: none (exact), nodes (the visit limit),
  /// time (the deadline of the budget in scope) or stopped (its stop flag).
  StopReason stop_reason = StopReason::None;
};

/// Computes the summary. `max_bfs_visits` bounds the diameter's work in visited cells
/// (0 = no limit), and the deadline of the Budget in scope on this thread its time (the
/// searches poll it every 65,536 cells); when either is hit, the diameter is reported as
/// bounds. Components and holes are one linear pass each.
WorldSummary summarize(const World& world, std::int64_t max_bfs_visits = 0);

/// The summary's own tables for `world` at their largest, beside the World itself (the
/// BFS arrays, the 4-sweep's saved distances, the cells by level, the holes' bits): what
/// a memory limit weighs before `summarize` runs.
std::uint64_t summary_bytes(const World& world);

/// Plain BFS diameter (all-pairs, O(n^2)): the oracle for tests on small worlds.
std::int64_t diameter_all_pairs(const World& world);

}  // namespace tilt::io
