#include "tilt/generate/polyomino.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "tilt/generate/rng.hpp"

namespace tilt::generate {
namespace {

std::uint64_t key(int x, int y) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) |
         static_cast<std::uint32_t>(y);
}

}  // namespace

std::vector<Cell> random_polyomino_cells(int cells, std::uint64_t seed) {
  if (cells < 1) throw std::invalid_argument("a polyomino needs at least one cell");
  Rng rng(seed);
  // state: 1 = in the shape, 2 = on the frontier (position in `frontier` kept in `pos`).
  std::unordered_map<std::uint64_t, std::int64_t> pos;  // frontier index, or -1 for shape
  pos.reserve(static_cast<std::size_t>(cells) * 4);
  std::vector<Cell> shape;
  shape.reserve(static_cast<std::size_t>(cells));
  std::vector<Cell> frontier;
  auto add = [&](Cell c) {
    shape.push_back(c);
    pos[key(c.x, c.y)] = -1;
    static constexpr int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const Cell n{c.x + dx[k], c.y + dy[k], 0};
      auto [it, inserted] = pos.try_emplace(key(n.x, n.y), static_cast<std::int64_t>(frontier.size()));
      if (inserted) frontier.push_back(n);
    }
  };
  add(Cell{0, 0, 0});
  while (static_cast<int>(shape.size()) < cells) {
    const auto k = static_cast<std::size_t>(rng.below(frontier.size()));
    const Cell c = frontier[k];
    // swap-remove from the frontier, keeping the index map right
    frontier[k] = frontier.back();
    pos[key(frontier[k].x, frontier[k].y)] = static_cast<std::int64_t>(k);
    frontier.pop_back();
    add(c);
  }
  int mx = std::numeric_limits<int>::max(), my = mx;
  for (const auto& c : shape) mx = std::min(mx, c.x), my = std::min(my, c.y);
  for (auto& c : shape) c.x -= mx, c.y -= my;
  return shape;
}

World world_from_cells(const std::vector<Cell>& cells) {
  if (cells.empty()) throw std::invalid_argument("a world needs at least one free cell");
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = std::numeric_limits<int>::min(), y1 = x1;
  for (const auto& c : cells) {
    x0 = std::min(x0, c.x), y0 = std::min(y0, c.y);
    x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
  }
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  std::vector<CellKind> kinds(static_cast<std::size_t>(w) * h, CellKind::Obstacle);
  for (const auto& c : cells)
    kinds[static_cast<std::size_t>(c.x - x0) + static_cast<std::size_t>(w) * (c.y - y0)] = CellKind::Free;
  return World(w, h, 1, std::move(kinds));
}

World random_polyomino(int cells, std::uint64_t seed) {
  World w = world_from_cells(random_polyomino_cells(cells, seed));
  return w;
}

}  // namespace tilt::generate
