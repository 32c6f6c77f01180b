#pragma once
// Seeded random polyominoes (Eden growth): start from one cell and repeatedly add a
// uniformly chosen free neighbour of the shape (4-connected), until the shape has exactly
// the requested number of cells. Eden clusters are compact and roughly round, so the
// bounding box is about sqrt(cells) on a side — the natural random "blob" world for
// benchmarks. The world is the shape's bounding box; every free cell holds a particle.
#include <cstdint>
#include <vector>

#include "tilt/core/world.hpp"

namespace tilt::generate {

/// A seeded random polyomino with exactly `cells` free cells (grown cell by cell from a
/// seed cell, 4-connected), bounding box as small as natural; every free cell holds a
/// particle. Deterministic for a seed. Throws std::invalid_argument when cells < 1.
World random_polyomino(int cells, std::uint64_t seed);

/// The grown shape as cell coordinates (x, y), normalised so min x = min y = 0, in the
/// order the cells were added (the first is the seed cell).
std::vector<Cell> random_polyomino_cells(int cells, std::uint64_t seed);

/// A world whose free cells are exactly `cells` (2D, z ignored), bounding box fitted to
/// them; every free cell holds a particle. Used by all families that build a cell list.
World world_from_cells(const std::vector<Cell>& cells);

}  // namespace tilt::generate
