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

FreeComponents free_components(const World& world) {
  FreeComponents out;
  out.id.assign(static_cast<std::size_t>(world.grid_size()), -1);
  std::vector<std::int32_t> stack;
  const auto dirs = world.directions();
  for (auto s : world.free_cells()) {
    if (out.id[static_cast<std::size_t>(s)] >= 0) continue;
    const auto id = out.count++;
    out.id[static_cast<std::size_t>(s)] = id;
    stack.push_back(s);
    while (!stack.empty()) {
      const auto c = stack.back();
      stack.pop_back();
      for (auto d : dirs) {
        const auto j = world.neighbour(c, d);
        if (j == no_cell || out.id[static_cast<std::size_t>(j)] >= 0) continue;
        out.id[static_cast<std::size_t>(j)] = id;
        stack.push_back(j);
      }
    }
  }
  return out;
}

bool in_one_component(const FreeComponents& components, const Bitset& config) {
  std::int32_t seen = -1;
  bool one = true;
  config.for_each([&](std::size_t i) {
    const auto id = components.id[i];
    if (seen < 0) seen = id;
    else if (id != seen) one = false;
  });
  return one;
}

}  // namespace tilt::plan
