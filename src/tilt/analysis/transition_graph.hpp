#pragma once
// The single-particle transition graph of a move kind: vertices are the free cells, one edge
// c -> d(c) per command (where a lone particle at c ends). Its strongly connected
// components (boost::strong_components) and their condensation tell where a particle can
// go; a *closed class* is a strongly connected component that no edge leaves — a "bottle"
// or "fish weir" (paper Fig. 3b): a particle inside never gets out. Under discrete moves
// every edge can be undone (d then opposite(d)), so each free-space component is one closed
// class; under maximal moves closed classes consist of stop cells only.
//
// This graph describes a *lone* particle. It is exact for small particles (they never
// interact except by merging), but not for large ones: a blocked large particle stops
// early, so it can leave a class that a lone particle cannot. The verdicts use closed
// classes for small particles only.
#include <cstdint>
#include <vector>

#include "tilt/core/engine.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::analysis {

/// Strongly connected components and closed classes of the single-particle graph.
struct TransitionClasses {
  /// Strongly connected component of each free cell, by dense index.
  std::vector<std::int32_t> dense_scc;
  /// Number of strongly connected components.
  std::int32_t scc_count = 0;
  /// Per component: whether no edge leaves it (a closed class).
  std::vector<bool> closed;
  /// The closed classes as sorted grid cells, ordered by their smallest cell.
  std::vector<std::vector<std::int32_t>> closed_classes;
  /// Closed class index (into closed_classes) of each component, -1 if not closed.
  std::vector<std::int32_t> closed_index;

  /// Closed class holding the free grid cell, or -1 when the cell is transient.
  std::int32_t closed_class_of(const World& w, std::int32_t grid_cell) const {
    return closed_index[static_cast<std::size_t>(dense_scc[static_cast<std::size_t>(w.dense(grid_cell))])];
  }
};

/// tilt::lone_move (core), also reachable as analysis::lone_move.
using tilt::lone_move;

/// SCCs and closed classes of the single-particle transition graph under `move`.
TransitionClasses transition_classes(const World& world, MoveKind move);

/// Grid cells (sorted) that a lone particle can occupy after zero or more commands when it
/// starts at any of `sources` (breadth-first search over the transition graph).
std::vector<std::int32_t> reachable_cells(const World& world, MoveKind move, const std::vector<std::int32_t>& sources);

}  // namespace tilt::analysis
