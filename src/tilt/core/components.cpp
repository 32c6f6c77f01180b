// Free-space components by one flood fill over the World's neighbour tables (an explicit
// stack, dense free-cell indices). It replaced boost::connected_components over an
// adjacency_list: building that graph cost 0.6 s on the 203,603-cell leaf, the fill costs
// one pass over the cells (the analysis decides such worlds by theory in milliseconds).
#include "tilt/core/components.hpp"

namespace tilt {

Components free_components(const World& world) {
  const auto n = static_cast<std::size_t>(world.free_count());
  const auto& free = world.free_cells();
  Components c;
  c.dense_component.assign(n, -1);
  std::vector<std::int32_t> stack;
  // Components numbered in order of their smallest cell: the scan visits cells in order.
  for (std::size_t k = 0; k < n; ++k) {
    if (c.dense_component[k] >= 0) continue;
    const auto id = static_cast<std::int32_t>(c.sizes.size());
    c.sizes.push_back(0);
    c.dense_component[k] = id;
    stack.assign(1, static_cast<std::int32_t>(k));
    while (!stack.empty()) {
      const auto v = static_cast<std::size_t>(stack.back());
      stack.pop_back();
      ++c.sizes.back();
      for (auto d : world.directions()) {
        const auto nb = world.neighbour(free[v], d);
        if (nb == no_cell) continue;
        const auto u = world.dense(nb);
        if (c.dense_component[static_cast<std::size_t>(u)] >= 0) continue;
        c.dense_component[static_cast<std::size_t>(u)] = id;
        stack.push_back(u);
      }
    }
  }
  return c;
}

bool in_one_component(const World& world, const Components& components, const Bitset& config) {
  std::int32_t seen = -1;
  bool one = true;
  config.for_each([&](std::size_t i) {
    const auto id = components.of(world, static_cast<std::int32_t>(i));
    if (seen < 0) seen = id;
    else if (id != seen) one = false;
  });
  return one;
}

}  // namespace tilt
