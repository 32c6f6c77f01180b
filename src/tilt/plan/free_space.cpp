#include "tilt/plan/free_space.hpp"

namespace tilt::plan {

std::vector<std::int32_t> free_space_distances(const World& world, const std::vector<std::int32_t>& sources) {
  std::vector<std::int32_t> dist(static_cast<std::size_t>(world.grid_size()), unreachable);
  std::vector<std::int32_t> queue;
  queue.reserve(static_cast<std::size_t>(world.free_count()));
  for (auto s : sources) {
    if (!world.is_free(s) || dist[static_cast<std::size_t>(s)] == 0) continue;
    dist[static_cast<std::size_t>(s)] = 0;
    queue.push_back(s);
  }
  const auto dirs = world.directions();
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto c = queue[head];
    const auto next = dist[static_cast<std::size_t>(c)] + 1;
    for (auto d : dirs) {
      const auto j = world.neighbour(c, d);
      if (j == no_cell || dist[static_cast<std::size_t>(j)] != unreachable) continue;
      dist[static_cast<std::size_t>(j)] = next;
      queue.push_back(j);
    }
  }
  return dist;
}

}  // namespace tilt::plan
