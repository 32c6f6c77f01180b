#include "reductions/swarm.hpp"

#include <algorithm>
#include <stdexcept>

namespace tilt::reductions {

Swarm::Swarm(const World& world) : world_(&world) {
  if (std::max({world.width(), world.height(), world.layers()}) >= (1 << 20))
    throw std::invalid_argument("Swarm: a side of 2^20 cells or more");
  const Engine engine(world, Model{MoveKind::Maximal, ParticleSize::Large, false});
  const std::int32_t w = world.width(), plane = world.width() * world.height();
  step_ = {-w, w, -1, 1, -plane, plane};
  count_.assign(static_cast<std::size_t>(world.grid_size()), 0);
  for (auto d : world.directions()) {
    auto& key = key_[static_cast<std::size_t>(d)];
    key.assign(static_cast<std::size_t>(world.grid_size()), 0);
    const std::int32_t step = step_[static_cast<std::size_t>(d)];
    for (auto c : world.free_cells()) {
      const std::int32_t front = engine.slide(c, d);
      const auto dist = static_cast<std::uint64_t>((front - c) / step);
      key[static_cast<std::size_t>(c)] = (static_cast<std::uint64_t>(front) << 36) | (dist << 16);
    }
  }
}

void Swarm::apply(std::vector<std::int32_t>& cells, Direction d) const {
  const auto n = cells.size();
  if (n > 0xffff) throw std::invalid_argument("Swarm: more than 65535 particles");
  const std::int32_t step = step_[static_cast<std::size_t>(d)];
  const auto& key = key_[static_cast<std::size_t>(d)];
  // Key: (front cell, distance from the front, particle index) packed in 64 bits. A particle
  // alone in its segment goes straight to the front; the others are sorted so that each
  // segment's particles come in front-to-back order and fill the cells behind the front.
  scratch_.clear();
  for (std::size_t i = 0; i < n; ++i) ++count_[static_cast<std::size_t>(key[static_cast<std::size_t>(cells[i])] >> 36)];
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = key[static_cast<std::size_t>(cells[i])];
    const auto f = static_cast<std::size_t>(k >> 36);
    if (count_[f] == 1)
      cells[i] = static_cast<std::int32_t>(f);
    else
      scratch_.push_back(k | i);
  }
  // Reset the counters (a moved single sits on its front, whose own front is itself).
  for (std::size_t i = 0; i < n; ++i) count_[static_cast<std::size_t>(key[static_cast<std::size_t>(cells[i])] >> 36)] = 0;
  if (scratch_.empty()) return;
  std::sort(scratch_.begin(), scratch_.end());
  std::int32_t front = -1, rank = 0;
  for (const auto k : scratch_) {
    const auto f = static_cast<std::int32_t>(k >> 36);
    const auto i = static_cast<std::size_t>(k & 0xffff);
    if (f != front) {
      front = f;
      rank = 0;
    }
    cells[i] = f - rank * step;
    ++rank;
  }
}

void Swarm::apply(std::vector<std::int32_t>& cells, const Plan& plan) const {
  for (auto d : plan) apply(cells, d);
}

}  // namespace tilt::reductions
