#pragma once
// Connected components of the free space (cells adjacent by an edge in 2D, a face in 3D),
// computed by one flood fill: the one definition for analysis (paper Fig. 3a: particles in
// different components never meet, whatever the model), the planners, the readers'
// largest-component filter and `info`.
#include <cstdint>
#include <vector>

#include "tilt/core/bitset.hpp"
#include "tilt/core/world.hpp"

namespace tilt {

/// Components of the free space.
struct Components {
  /// Component id of each free cell, indexed by dense free-cell index (World::dense).
  std::vector<std::int32_t> dense_component;
  /// Number of free cells in each component.
  std::vector<std::int32_t> sizes;
  /// Number of components.
  std::int32_t count() const { return static_cast<std::int32_t>(sizes.size()); }
  /// Component of a free grid cell.
  std::int32_t of(const World& w, std::int32_t grid_cell) const {
    return dense_component[static_cast<std::size_t>(w.dense(grid_cell))];
  }
};

/// Components of the world's free space; ids are numbered in order of their smallest cell.
Components free_components(const World& world);

/// Whether all set cells of `config` (a configuration over grid cells) lie in one
/// component (true for an empty config).
bool in_one_component(const World& world, const Components& components, const Bitset& config);

}  // namespace tilt
