// Free-space components with Boost.Graph: an undirected adjacency list over dense free-cell
// indices, one edge per pair of adjacent free cells, then boost::connected_components.
#include "tilt/analysis/components.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

namespace tilt::analysis {

Components free_components(const World& world) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  const auto n = static_cast<std::size_t>(world.free_count());
  Graph g(n);
  const auto& free = world.free_cells();
  // Each adjacency once: towards larger grid index (down, right, back).
  for (std::size_t k = 0; k < n; ++k)
    for (auto d : {Direction::Down, Direction::Right, Direction::Back}) {
      if (world.dimensions() < 3 && d == Direction::Back) continue;
      const auto nb = world.neighbour(free[k], d);
      if (nb != no_cell) boost::add_edge(k, static_cast<std::size_t>(world.dense(nb)), g);
    }
  Components c;
  c.dense_component.assign(n, 0);
  std::vector<int> raw(n, 0);
  const int count = n ? boost::connected_components(g, raw.data()) : 0;
  // Renumber by smallest member (BGL numbers by DFS start, which is vertex order too, but
  // the documented order should not depend on that).
  std::vector<std::int32_t> remap(static_cast<std::size_t>(count), -1);
  std::int32_t next = 0;
  c.sizes.assign(static_cast<std::size_t>(count), 0);
  for (std::size_t k = 0; k < n; ++k) {
    auto& r = remap[static_cast<std::size_t>(raw[k])];
    if (r < 0) r = next++;
    c.dense_component[k] = r;
    ++c.sizes[static_cast<std::size_t>(r)];
  }
  return c;
}

}  // namespace tilt::analysis
