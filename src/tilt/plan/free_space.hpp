#pragma once
// Free-space distances for the heuristic planners: breadth-first search over the grid's
// free cells (neighbours share an edge/face), single- or multi-source, and the connected
// components of the free space. CollectAB's "distance" and Theorem 4's "shortest path to
// the target" are both these unit-step distances.
#include <cstdint>
#include <vector>

#include "tilt/core/bitset.hpp"
#include "tilt/core/world.hpp"

namespace tilt::plan {

/// Distance value for a cell no source can reach (and for obstacles).
inline constexpr std::int32_t unreachable = -1;

/// Unit-step distances from the nearest of `sources` to every grid cell (indexed by grid
/// index; `unreachable` for obstacles and cells in other components).
std::vector<std::int32_t> free_space_distances(const World& world, const std::vector<std::int32_t>& sources);

/// Component id of every grid cell (0, 1, ... in order of the first free cell; -1 for
/// obstacles) and the number of components.
struct FreeComponents {
  std::vector<std::int32_t> id;  ///< per grid index
  std::int32_t count = 0;        ///< number of components
};
/// Connected components of the free space.
FreeComponents free_components(const World& world);

/// Whether all set cells of `config` lie in one component (true for an empty config).
bool in_one_component(const FreeComponents& components, const Bitset& config);

}  // namespace tilt::plan
