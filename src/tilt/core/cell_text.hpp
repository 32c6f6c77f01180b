#pragma once
// A grid cell's coordinates as messages and text output show them (one spelling for every
// part: analysis witnesses, collect's notes, smt's refusals, the program's text lines).
#include <cstdint>
#include <string>

#include "tilt/core/world.hpp"

namespace tilt {

/// "x,y" in a 2D world, "x,y,z" in a 3D one.
std::string coordinates(const World& world, std::int32_t grid_cell);
/// The same in parentheses: "(x,y)" or "(x,y,z)".
std::string cell_text(const World& world, std::int32_t grid_cell);

}  // namespace tilt
