#include "tilt/generate/grid_builder.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace tilt::generate {

GridBuilder::GridBuilder(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1) throw std::invalid_argument("grid sizes must be positive");
  if (std::int64_t{width} * height > max_grid_cells) throw std::invalid_argument("grid too large");
  kinds_.assign(static_cast<std::size_t>(width) * height, CellKind::Obstacle);
}

CellKind GridBuilder::at(int x, int y) const {
  if (!inside(x, y)) return CellKind::Obstacle;
  return kinds_[static_cast<std::size_t>(x) + static_cast<std::size_t>(width_) * y];
}

void GridBuilder::set(int x, int y, CellKind k) {
  if (inside(x, y)) kinds_[static_cast<std::size_t>(x) + static_cast<std::size_t>(width_) * y] = k;
}

std::int64_t GridBuilder::free_count() const {
  return std::count_if(kinds_.begin(), kinds_.end(), [](CellKind k) { return k != CellKind::Obstacle; });
}

namespace {

// Component labels (-1 obstacle) and component sizes, by iterative flood fill.
std::vector<std::int32_t> label(const std::vector<CellKind>& kinds, int w, int h, std::vector<std::int64_t>& sizes) {
  std::vector<std::int32_t> id(kinds.size(), -1);
  std::vector<std::int32_t> stack;
  for (std::size_t s = 0; s < kinds.size(); ++s) {
    if (kinds[s] == CellKind::Obstacle || id[s] != -1) continue;
    const auto c = static_cast<std::int32_t>(sizes.size());
    sizes.push_back(0);
    id[s] = c;
    stack.push_back(static_cast<std::int32_t>(s));
    while (!stack.empty()) {
      const auto i = stack.back();
      stack.pop_back();
      ++sizes.back();
      const int x = i % w, y = i / w;
      const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
        const auto j = static_cast<std::size_t>(nx[k]) + static_cast<std::size_t>(w) * ny[k];
        if (kinds[j] == CellKind::Obstacle || id[j] != -1) continue;
        id[j] = c;
        stack.push_back(static_cast<std::int32_t>(j));
      }
    }
  }
  return id;
}

}  // namespace

std::int64_t GridBuilder::keep_largest_component() {
  std::vector<std::int64_t> sizes;
  const auto id = label(kinds_, width_, height_, sizes);
  if (sizes.empty()) return 0;
  const auto best = static_cast<std::int32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (std::size_t i = 0; i < kinds_.size(); ++i)
    if (id[i] != best) kinds_[i] = CellKind::Obstacle;
  return sizes[static_cast<std::size_t>(best)];
}

int GridBuilder::component_count() const {
  std::vector<std::int64_t> sizes;
  label(kinds_, width_, height_, sizes);
  return static_cast<int>(sizes.size());
}

World GridBuilder::to_world() const {
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = -1, y1 = -1;
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      if (is_free(x, y)) x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  if (x1 < 0) throw std::invalid_argument("the generated world has no free cell");
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  std::vector<CellKind> kinds(static_cast<std::size_t>(w) * h);
  std::vector<std::int32_t> particles;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto i = static_cast<std::size_t>(x) + static_cast<std::size_t>(w) * y;
      kinds[i] = at(x + x0, y + y0);
      if (kinds[i] == CellKind::Free) particles.push_back(static_cast<std::int32_t>(i));
    }
  return World(w, h, 1, std::move(kinds), std::move(particles));
}

}  // namespace tilt::generate
