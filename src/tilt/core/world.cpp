#include "tilt/core/world.hpp"

#include "tilt/core/limits.hpp"

#include <algorithm>
#include <stdexcept>

namespace tilt {

std::uint64_t world_bytes(std::uint64_t grid_cells, int dimensions, std::uint64_t list_entries) {
  return grid_cells * (1 + 4 + 8 * static_cast<std::uint64_t>(dimensions)) + grid_cells / 2 + 4 * list_entries;
}

std::uint64_t World::memory_bytes() const {
  const auto lists = static_cast<std::uint64_t>(free_count()) + particles().size() + targets().size();
  return world_bytes(static_cast<std::uint64_t>(grid_size()), dimensions(), lists);
}


World::World(int width, int height, int layers, std::vector<CellKind> kinds,
             std::vector<std::int32_t> particles)
    : width_(width), height_(height), layers_(layers), dimensions_(layers > 1 ? 3 : 2), kinds_(std::move(kinds)) {
  if (width < 1 || height < 1 || layers < 1)
    throw std::invalid_argument("world dimensions must be positive");
  if (std::int64_t{width} * height * layers > max_grid_cells)
    throw std::invalid_argument("world has too many cells");
  if (kinds_.size() != static_cast<std::size_t>(width) * height * layers)
    throw std::invalid_argument("cell count does not match dimensions");
  build();
  set_particles(std::move(particles));
}

World::World(int width, int height, int layers, std::vector<CellKind> kinds)
    : World(width, height, layers, std::move(kinds), {}) {
  particles_ = default_particles();
}

std::vector<std::int32_t> World::default_particles() const {
  std::vector<std::int32_t> cells;
  for (auto i : free_)
    if (!is_exit(i)) cells.push_back(i);
  return cells;
}

void World::build() {
  const auto n = kinds_.size();
  dense_.assign(n, no_cell);
  free_mask_ = Bitset(n);
  target_mask_ = Bitset(n);
  exit_mask_ = Bitset(n);
  sensitive_mask_ = Bitset(n);
  // Building is linear in the grid but seconds on the largest worlds: it polls the
  // question's deadline like the readers do, every 2^20 grid cells (a no-op outside any
  // Budget::Scope; worlds under 2^20 cells never poll).
  constexpr std::size_t poll_every = std::size_t{1} << 20;
  for (std::size_t i = 0; i < n; ++i) {
    if ((i & (poll_every - 1)) == poll_every - 1) check_budget_in_scope("building the world");
    if (kinds_[i] == CellKind::Obstacle) continue;
    dense_[i] = static_cast<std::int32_t>(free_.size());
    free_.push_back(static_cast<std::int32_t>(i));
    free_mask_.set(i);
    if (kinds_[i] == CellKind::Target) {
      targets_.push_back(static_cast<std::int32_t>(i));
      target_mask_.set(i);
    } else if (kinds_[i] == CellKind::Exit) {
      exits_.push_back(static_cast<std::int32_t>(i));
      exit_mask_.set(i);
    } else if (kinds_[i] == CellKind::Sensitive) {
      sensitive_.push_back(static_cast<std::int32_t>(i));
      sensitive_mask_.set(i);
    }
  }
  for (auto d : all_directions) {
    auto& nb = neighbour_[static_cast<std::size_t>(d)];
    nb.assign(n, no_cell);
    const auto [dx, dy, dz] = delta(d);
    for (auto i : free_) {
      const Cell c = cell(i);
      const std::int32_t j = index(c.x + dx, c.y + dy, c.z + dz);
      if (j != no_cell && is_free(j)) nb[static_cast<std::size_t>(i)] = j;
    }
  }
}

void World::set_dimensions(int d) {
  if (d != 2 && d != 3) throw std::invalid_argument("dimensions must be 2 or 3");
  if (d == 2 && layers_ > 1) throw std::invalid_argument("a multi-layer world is 3D");
  dimensions_ = d;
}

std::span<const Direction> World::directions() const {
  return std::span<const Direction>(all_directions.data(), dimensions_ == 3 ? 6 : 4);
}

std::int32_t World::index(int x, int y, int z) const {
  if (x < 0 || y < 0 || z < 0 || x >= width_ || y >= height_ || z >= layers_) return no_cell;
  return static_cast<std::int32_t>(x + std::int64_t{width_} * (y + std::int64_t{height_} * z));
}

Cell World::cell(std::int32_t i) const {
  const int plane = width_ * height_;
  return Cell{i % width_, (i % plane) / width_, i / plane};
}

Bitset World::initial() const {
  Bitset b(kinds_.size());
  for (auto p : particles_) b.set(static_cast<std::size_t>(p));
  return b;
}

void World::set_particles(std::vector<std::int32_t> particles) {
  std::sort(particles.begin(), particles.end());
  particles.erase(std::unique(particles.begin(), particles.end()), particles.end());
  for (auto p : particles)
    if (p < 0 || p >= grid_size() || !is_free(p)) throw std::invalid_argument("particle on an obstacle");
  particles_ = std::move(particles);
  if (designated_ && !std::binary_search(particles_.begin(), particles_.end(), *designated_)) designated_.reset();
}

void World::set_designated(std::optional<std::int32_t> i) {
  if (i && !std::binary_search(particles_.begin(), particles_.end(), *i))
    throw std::invalid_argument("designated cell holds no particle");
  designated_ = i;
}

}  // namespace tilt
