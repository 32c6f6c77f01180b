// generate::vascular against a brute-force oracle: the space-colonisation growth written
// plainly (every attractor compares every node each round, attractors x nodes per round),
// which the generator replaced by remembered nearest nodes and a fine grid of the nodes
// added in the last round. Same worlds cell for cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "tilt/generate/families.hpp"
#include "tilt/generate/grid_builder.hpp"
#include "tilt/generate/rng.hpp"

namespace tilt::generate {
namespace {

World vascular_oracle(int size, std::uint64_t seed) {
  Rng rng(seed ^ 0x7661736cULL);
  const double s = size;
  // attractors inside a leaf-shaped region: an ellipse filling the box
  struct P { double x, y; };
  std::vector<P> attractors;
  const std::size_t wanted = std::max<std::size_t>(16, static_cast<std::size_t>(s * s / 5));
  while (attractors.size() < wanted) {
    const P p{rng.uniform() * (s - 1), rng.uniform() * (s - 1)};
    const double ex = (p.x - (s - 1) / 2) / ((s - 1) / 2), ey = (p.y - (s - 1) / 2) / ((s - 1) / 2);
    if (ex * ex + ey * ey <= 1.0) attractors.push_back(p);
  }
  const double step = 2.0, kill = 2.5, influence = std::max(6.0, s / 4);
  std::vector<P> nodes{{(s - 1) / 2, s - 1}};
  std::vector<int> parent{-1};
  auto add_node = [&](P p, int par) {
    nodes.push_back(p);
    parent.push_back(par);
  };
  std::unordered_set<std::uint64_t> node_cells;
  auto cell_key = [](const P& p) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::lround(p.x))) << 32) |
           static_cast<std::uint32_t>(std::lround(p.y));
  };
  node_cells.insert(cell_key(nodes[0]));
  for (int round = 0; round < 8 * size && !attractors.empty(); ++round) {
    std::vector<P> pull(nodes.size(), P{0, 0});
    std::vector<int> count(nodes.size(), 0);
    bool any = false;
    for (const auto& a : attractors) {
      int best = -1;
      double bd = influence * influence;
      for (std::size_t k = 0; k < nodes.size(); ++k) {  // every node: the oracle
        const double d = (nodes[k].x - a.x) * (nodes[k].x - a.x) + (nodes[k].y - a.y) * (nodes[k].y - a.y);
        if (d < bd) bd = d, best = static_cast<int>(k);
      }
      if (best < 0) continue;
      const double len = std::sqrt(bd);
      if (len > 0) {
        pull[static_cast<std::size_t>(best)].x += (a.x - nodes[static_cast<std::size_t>(best)].x) / len;
        pull[static_cast<std::size_t>(best)].y += (a.y - nodes[static_cast<std::size_t>(best)].y) / len;
      }
      ++count[static_cast<std::size_t>(best)];
      any = true;
    }
    const std::size_t before = nodes.size();
    if (!any) {
      // nothing in reach yet: grow the newest node straight up (the trunk)
      const P& last = nodes.back();
      if (last.y - step < 0) break;
      add_node(P{last.x, last.y - step}, static_cast<int>(nodes.size()) - 1);
      node_cells.insert(cell_key(nodes.back()));
    } else {
      for (std::size_t k = 0; k < before; ++k) {
        if (count[k] == 0) continue;
        const double len = std::hypot(pull[k].x, pull[k].y);
        if (len < 1e-9) continue;
        P q{nodes[k].x + step * pull[k].x / len, nodes[k].y + step * pull[k].y / len};
        q.x = std::clamp(q.x, 0.0, s - 1), q.y = std::clamp(q.y, 0.0, s - 1);
        if (!node_cells.insert(cell_key(q)).second) continue;
        add_node(q, static_cast<int>(k));
      }
    }
    // remove attractors that a node has reached
    std::vector<P> left;
    for (const auto& a : attractors) {
      bool reached = false;
      for (std::size_t k = before; k < nodes.size() && !reached; ++k)
        reached = std::hypot(nodes[k].x - a.x, nodes[k].y - a.y) < kill;
      if (!reached) left.push_back(a);
    }
    if (nodes.size() == before) break;  // no growth possible any more
    attractors.swap(left);
  }
  GridBuilder b(size, size);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    int x = static_cast<int>(std::lround(nodes[k].x)), y = static_cast<int>(std::lround(nodes[k].y));
    b.set(x, y, CellKind::Free);
    if (parent[k] < 0) continue;
    const P& p = nodes[static_cast<std::size_t>(parent[k])];
    const int px = static_cast<int>(std::lround(p.x)), py = static_cast<int>(std::lround(p.y));
    // 4-connected staircase from the parent to the node
    int cx = px, cy = py;
    const int ax = std::abs(x - px), ay = std::abs(y - py);
    for (int i = 0, j = 0; i < ax || j < ay;) {
      if (j == ay || (i < ax && (2 * i + 1) * ay < (2 * j + 1) * ax)) {
        cx += x > px ? 1 : -1;
        ++i;
      } else {
        cy += y > py ? 1 : -1;
        ++j;
      }
      b.set(cx, cy, CellKind::Free);
    }
  }
  b.keep_largest_component();
  return b.to_world();
}


TEST(VascularOracle, SameWorldsAsThePlainGrowth) {
  for (int size : {5, 9, 16, 33, 64, 100, 150}) {
    for (std::uint64_t seed : {1u, 2u, 5u}) {
      SCOPED_TRACE("size " + std::to_string(size) + " seed " + std::to_string(seed));
      const World fast = vascular(size, seed), plain = vascular_oracle(size, seed);
      EXPECT_EQ(fast.width(), plain.width());
      EXPECT_EQ(fast.height(), plain.height());
      EXPECT_EQ(fast.free_cells(), plain.free_cells());
      EXPECT_GT(fast.free_count(), 0);
    }
  }
}

}  // namespace
}  // namespace tilt::generate
