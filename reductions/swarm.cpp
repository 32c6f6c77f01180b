#include "reductions/swarm.hpp"

#include <algorithm>

namespace tilt::reductions {

Swarm::Swarm(const World& world)
    : world_(&world), engine_(world, Model{MoveKind::Maximal, ParticleSize::Large, false}) {
  const std::int32_t w = world.width(), plane = world.width() * world.height();
  step_ = {-w, w, -1, 1, -plane, plane};
}

void Swarm::apply(std::vector<std::int32_t>& cells, Direction d) const {
  const auto n = cells.size();
  const std::int32_t step = step_[static_cast<std::size_t>(d)];
  // Key: (front cell, distance from the front, particle index) packed in 64 bits; sorting
  // groups each segment's particles in front-to-back order.
  scratch_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t c = cells[i];
    const std::int32_t front = engine_.slide(c, d);
    const auto dist = static_cast<std::uint64_t>((front - c) / step);
    scratch_[i] = (static_cast<std::uint64_t>(front) << 36) | (dist << 16) | i;
  }
  std::sort(scratch_.begin(), scratch_.end());
  std::int32_t front = -1, rank = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto key = scratch_[k];
    const auto f = static_cast<std::int32_t>(key >> 36);
    const auto i = static_cast<std::size_t>(key & 0xffff);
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
