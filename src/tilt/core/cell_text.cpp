#include "tilt/core/cell_text.hpp"

namespace tilt {

std::string coordinates(const World& world, std::int32_t grid_cell) {
  const Cell c = world.cell(grid_cell);
  std::string s = std::to_string(c.x) + "," + std::to_string(c.y);
  if (world.dimensions() == 3) s += "," + std::to_string(c.z);
  return s;
}

std::string cell_text(const World& world, std::int32_t grid_cell) { return "(" + coordinates(world, grid_cell) + ")"; }

}  // namespace tilt
