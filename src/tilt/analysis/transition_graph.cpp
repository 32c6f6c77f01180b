// Single-particle transition graph with Boost.Graph: a directed adjacency list over dense
// free-cell indices (self-loops dropped, parallel edges harmless), boost::strong_components
// for the SCCs, then one pass over the edges to find the components that no edge leaves.
// Reachability is boost::breadth_first_search from a multi-source start.
#include "tilt/analysis/transition_graph.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/strong_components.hpp>

namespace tilt::analysis {
namespace {

using Digraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;

Digraph build_digraph(const World& world, MoveKind move) {
  const auto& free = world.free_cells();
  Digraph g(free.size());
  for (std::size_t k = 0; k < free.size(); ++k)
    for (auto d : world.directions()) {
      const auto t = lone_move(world, move, free[k], d);
      if (t != free[k]) boost::add_edge(k, static_cast<std::size_t>(world.dense(t)), g);
    }
  return g;
}

}  // namespace

TransitionClasses transition_classes(const World& world, MoveKind move) {
  const Digraph g = build_digraph(world, move);
  const auto n = boost::num_vertices(g);
  TransitionClasses t;
  std::vector<int> comp(n, 0);
  t.scc_count = n ? boost::strong_components(g, comp.data()) : 0;
  t.dense_scc.assign(comp.begin(), comp.end());
  t.closed.assign(static_cast<std::size_t>(t.scc_count), true);
  for (auto [e, end] = boost::edges(g); e != end; ++e)
    if (comp[boost::source(*e, g)] != comp[boost::target(*e, g)])
      t.closed[static_cast<std::size_t>(comp[boost::source(*e, g)])] = false;
  // Closed classes ordered by smallest member (vertices are visited in grid order).
  t.closed_index.assign(static_cast<std::size_t>(t.scc_count), -1);
  const auto& free = world.free_cells();
  for (std::size_t k = 0; k < n; ++k) {
    const auto s = static_cast<std::size_t>(comp[k]);
    if (!t.closed[s]) continue;
    if (t.closed_index[s] < 0) {
      t.closed_index[s] = static_cast<std::int32_t>(t.closed_classes.size());
      t.closed_classes.emplace_back();
    }
    t.closed_classes[static_cast<std::size_t>(t.closed_index[s])].push_back(free[k]);
  }
  return t;
}

std::vector<std::int32_t> reachable_cells(const World& world, MoveKind move, const std::vector<std::int32_t>& sources) {
  const Digraph g = build_digraph(world, move);
  const auto n = boost::num_vertices(g);
  std::vector<boost::default_color_type> colour(n, boost::white_color);
  auto cmap = boost::make_iterator_property_map(colour.begin(), boost::get(boost::vertex_index, g));
  std::vector<std::size_t> starts;
  for (auto s : sources) starts.push_back(static_cast<std::size_t>(world.dense(s)));
  boost::queue<std::size_t> q;
  boost::breadth_first_visit(g, starts.begin(), starts.end(), q, boost::default_bfs_visitor(), cmap);
  std::vector<std::int32_t> out;
  for (std::size_t k = 0; k < n; ++k)
    if (colour[k] != boost::white_color) out.push_back(world.free_cells()[k]);
  return out;
}

}  // namespace tilt::analysis
