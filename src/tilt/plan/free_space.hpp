#pragma once
// Free-space distances for the heuristic planners: breadth-first search over the grid's
// free cells (neighbours share an edge/face), single- or multi-source. CollectAB's
// "distance" and Theorem 4's "shortest path to the target" are both these unit-step
// distances. (The free space's components are tilt::free_components, core/components.hpp.)
#include <cstdint>
#include <vector>

#include "tilt/core/world.hpp"

namespace tilt::plan {

/// Distance value for a cell no source can reach (and for obstacles).
inline constexpr std::int32_t unreachable = -1;

/// Unit-step distances from the nearest of `sources` to every grid cell (indexed by grid
/// index; `unreachable` for obstacles and cells in other components).
std::vector<std::int32_t> free_space_distances(const World& world, const std::vector<std::int32_t>& sources);

}  // namespace tilt::plan
