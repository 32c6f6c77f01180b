#include "reductions/swarm.hpp"

#include <algorithm>
#include <stdexcept>

namespace tilt::reductions {

Swarm::Swarm(const World& world) : world_(&world) {
  if (std::max({world.width(), world.height(), world.layers()}) >= (1 << 20))
    throw std::invalid_argument("Swarm: a side of 2^20 cells or more");
  const std::int32_t w = world.width(), plane = world.width() * world.height();
  step_ = {-w, w, -1, 1, -plane, plane};
  count_.assign(static_cast<std::size_t>(world.free_count()), 0);
  const auto& free = world.free_cells();
  for (auto d : world.directions()) {
    auto& key = key_[static_cast<std::size_t>(d)];
    key.assign(free.size(), 0);
    // front(c) = c when the neighbour ahead is blocked, else front(neighbour); visiting the
    // free cells against the direction of the command sees every neighbour first.
    const bool ahead_is_higher = step_[static_cast<std::size_t>(d)] > 0;
    for (std::size_t k = 0; k < free.size(); ++k) {
      const std::size_t j = ahead_is_higher ? free.size() - 1 - k : k;
      const std::int32_t c = free[j], n = world.neighbour(c, d);
      if (n == no_cell) {
        key[j] = static_cast<std::uint64_t>(j) << 36;
      } else {
        const auto nk = key[static_cast<std::size_t>(world.dense(n))];
        key[j] = (nk & ~((std::uint64_t{1} << 36) - 1)) + (((nk >> 16) & 0xfffff) + 1 << 16);
      }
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
  const auto& free = world_->free_cells();
  auto key_of = [&](std::int32_t c) { return key[static_cast<std::size_t>(world_->dense(c))]; };
  scratch_.clear();
  for (std::size_t i = 0; i < n; ++i) ++count_[static_cast<std::size_t>(key_of(cells[i]) >> 36)];
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = key_of(cells[i]);
    const auto f = static_cast<std::size_t>(k >> 36);
    if (count_[f] == 1)
      cells[i] = free[f];
    else
      scratch_.push_back(k | i);
  }
  // Reset the counters (a moved single sits on its front, whose own front is itself).
  for (std::size_t i = 0; i < n; ++i) count_[static_cast<std::size_t>(key_of(cells[i]) >> 36)] = 0;
  if (scratch_.empty()) return;
  std::sort(scratch_.begin(), scratch_.end());
  std::size_t front = ~std::size_t{0};
  std::int32_t rank = 0;
  for (const auto k : scratch_) {
    const auto f = static_cast<std::size_t>(k >> 36);
    const auto i = static_cast<std::size_t>(k & 0xffff);
    if (f != front) {
      front = f;
      rank = 0;
    }
    cells[i] = free[f] - rank * step;
    ++rank;
  }
}

void Swarm::apply(std::vector<std::int32_t>& cells, const Plan& plan) const {
  for (auto d : plan) apply(cells, d);
}

}  // namespace tilt::reductions
