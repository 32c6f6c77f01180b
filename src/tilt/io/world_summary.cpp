#include "tilt/io/world_summary.hpp"

#include <algorithm>
#include <limits>
#include <span>

#include "tilt/core/components.hpp"

namespace tilt::io {
namespace {

// Breadth-first search over the free cells with stamped distances (a search costs only
// the size of its component). Neighbours come from the World's own tables, so the summary
// adds 12 bytes per free cell and no adjacency copy (8000 x 8000 worlds: docs/benchmarks.md).
// A search stops part-way once the visit cap (0 = none) is reached or the deadline (the
// budget in scope: `info --max-seconds`, Ctrl-C) expires; from then on stopped() holds.
class FreeGraph {
 public:
  FreeGraph(const World& w, std::int64_t max_visits = 0) : w_(w), dirs_(w.directions()), max_visits_(max_visits) {
    const auto n = static_cast<std::size_t>(w.free_count());
    dist_.assign(n, 0);
    stamp_.assign(n, 0);
    queue_.resize(n);
  }
  std::size_t size() const { return dist_.size(); }

  // BFS from s; returns the eccentricity (when stopped part-way: the largest distance
  // reached, a lower bound of it); order() lists the cells reached by distance.
  std::int64_t bfs(std::int32_t s) {
    ++cur_;
    std::size_t head = 0, tail = 0;
    queue_[tail++] = s;
    stamp_[static_cast<std::size_t>(s)] = cur_;
    dist_[static_cast<std::size_t>(s)] = 0;
    const auto& free = w_.free_cells();
    while (head < tail) {
      if ((head & 0xFFFF) == 0xFFFF && over(tail)) break;
      const std::int32_t v = queue_[head++];
      const std::int32_t dv = dist_[static_cast<std::size_t>(v)] + 1;
      const std::int32_t cell = free[static_cast<std::size_t>(v)];
      for (const auto d : dirs_) {
        const auto nb = w_.neighbour(cell, d);
        if (nb == no_cell) continue;
        const auto u = static_cast<std::size_t>(w_.dense(nb));
        if (stamp_[u] != cur_) {
          stamp_[u] = cur_;
          dist_[u] = dv;
          queue_[tail++] = static_cast<std::int32_t>(u);
        }
      }
    }
    reached_ = tail;
    visits_ += static_cast<std::int64_t>(tail);
    return dist_[static_cast<std::size_t>(queue_[tail - 1])];
  }
  // After bfs(): cells of the component in BFS order, and their distances.
  std::int32_t order(std::size_t k) const { return queue_[k]; }
  std::size_t reached() const { return reached_; }
  std::int32_t dist(std::int32_t v) const { return dist_[static_cast<std::size_t>(v)]; }
  // Distances of the last BFS by dense index (valid on its component).
  const std::vector<std::int32_t>& distances() const { return dist_; }
  std::int64_t visits() const { return visits_; }
  // Whether a search was stopped part-way (then no more are run).
  bool stopped() const { return stopped_; }

 private:
  bool over(std::size_t tail) {
    if (max_visits_ > 0 && visits_ + static_cast<std::int64_t>(tail) >= max_visits_) stopped_ = true;
    if (clock_.expired()) stopped_ = true;
    return stopped_;
  }

  const World& w_;
  std::span<const Direction> dirs_;
  std::vector<std::int32_t> dist_, queue_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t cur_ = 0;
  std::size_t reached_ = 0;
  std::int64_t visits_ = 0;
  const std::int64_t max_visits_;
  const Deadline clock_{0};
  bool stopped_ = false;
};

struct Bounds {
  std::int64_t lower = 0, upper = 0;
  std::int64_t runs = 0;
  bool out_of_budget = false;  // stopped by the visit budget (upper stays a bound)
};

// iFUB on the component of `start`; stops early once upper <= skip_below (the component
// cannot beat the best diameter found elsewhere) or when the graph stops its searches (the
// visit cap or the deadline): a search stopped part-way still gives a lower bound, and an
// upper bound only from complete ones (none yet: the caller's component size).
Bounds ifub(FreeGraph& g, std::int32_t start, std::int64_t skip_below) {
  Bounds b;
  auto run = [&](std::int32_t s) {
    ++b.runs;
    return g.bfs(s);
  };
  constexpr std::int64_t open = std::numeric_limits<std::int64_t>::max();
  // 4-sweep: a -> farthest r1 -> farthest a2; the middle of the r1-a2 path is the start u.
  // Any eccentricity e gives diameter in [e, 2e].
  const std::int64_t e_start = run(start);
  b.lower = e_start;
  b.upper = g.stopped() ? open : 2 * e_start;
  if (g.stopped()) {
    b.out_of_budget = true;
    return b;
  }
  const std::int32_t r1 = g.order(g.reached() - 1);
  const std::int64_t e_r1 = run(r1);
  b.lower = std::max(b.lower, e_r1);
  if (g.stopped()) {
    b.out_of_budget = true;
    return b;
  }
  b.upper = std::min(b.upper, 2 * e_r1);
  const std::int32_t a2 = g.order(g.reached() - 1);
  const std::vector<std::int32_t> dist_r1 = g.distances();  // the next BFS overwrites them
  b.lower = std::max(b.lower, run(a2));
  if (g.stopped()) {
    b.out_of_budget = true;
    return b;
  }
  std::int32_t u = a2;
  {
    const std::int64_t half = e_r1 / 2;
    for (std::size_t k = 0; k < g.reached(); ++k) {
      const auto c = g.order(k);
      if (g.dist(c) == e_r1 - half && dist_r1[static_cast<std::size_t>(c)] == half) {
        u = c;
        break;
      }
    }
  }
  const std::int64_t ecc_u = run(u);
  b.lower = std::max(b.lower, ecc_u);
  if (g.stopped()) {
    b.out_of_budget = true;
    return b;
  }
  // Cells by decreasing distance from u (the BFS order reversed).
  std::vector<std::int32_t> by_level(g.reached()), level(g.reached());
  for (std::size_t k = 0; k < g.reached(); ++k) {
    by_level[k] = g.order(g.reached() - 1 - k);
    level[k] = g.dist(by_level[k]);
  }
  std::int64_t i = ecc_u;
  b.upper = 2 * ecc_u;
  std::size_t k = 0;
  while (b.upper > b.lower) {
    if (b.upper <= skip_below) return b;
    // Process the fringe F_i: every cell at distance i from u.
    while (k < by_level.size() && level[k] == i) {
      if (g.stopped()) {
        b.out_of_budget = true;
        return b;
      }
      b.lower = std::max(b.lower, run(by_level[k]));
      ++k;
      if (b.lower >= b.upper) break;
    }
    if (b.lower >= b.upper) break;
    // Every cell left is within i-1 of u, so any pair among them is within 2(i-1);
    // pairs involving a processed cell are covered by its eccentricity.
    if (b.lower > 2 * (i - 1)) {
      b.upper = b.lower;
      break;
    }
    b.upper = 2 * (i - 1);
    --i;
  }
  b.upper = b.lower;  // the loop ends only when the bounds meet: exact
  return b;
}

// 8-connected obstacle regions that do not reach the grid border (outside counts as
// obstacle): the holes of the free space's polygons (docs/theory.md, "Geometry"). One
// depth-first flood fill over the obstacle cells with a bit per cell.
std::int64_t count_holes(const World& w) {
  const std::int64_t W = w.width(), H = w.height();
  std::vector<std::uint64_t> seen(static_cast<std::size_t>((W * H + 63) / 64), 0);
  const auto test_set = [&](std::int64_t i) {
    auto& word = seen[static_cast<std::size_t>(i >> 6)];
    const std::uint64_t bit = std::uint64_t{1} << (i & 63);
    const bool was = word & bit;
    word |= bit;
    return was;
  };
  std::vector<std::int32_t> stack;
  std::int64_t holes = 0;
  for (std::int64_t start = 0; start < W * H; ++start) {
    if (w.is_free(static_cast<std::int32_t>(start)) || test_set(start)) continue;
    bool border = false;
    stack.assign(1, static_cast<std::int32_t>(start));
    while (!stack.empty()) {
      const std::int64_t c = stack.back();
      stack.pop_back();
      const std::int64_t x = c % W, y = c / W;
      if (x == 0 || y == 0 || x == W - 1 || y == H - 1) border = true;
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::int64_t nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
          const std::int64_t j = nx + W * ny;
          if (!w.is_free(static_cast<std::int32_t>(j)) && !test_set(j)) stack.push_back(static_cast<std::int32_t>(j));
        }
    }
    holes += !border;
  }
  return holes;
}

}  // namespace

std::uint64_t summary_bytes(const World& world) {
  // dist_, stamp_, queue_ (12 bytes), dist_r1 (4), by_level and level (8) per free cell.
  return 24 * static_cast<std::uint64_t>(world.free_count()) + static_cast<std::uint64_t>(world.grid_size()) / 8;
}

WorldSummary summarize(const World& world, std::int64_t max_bfs_visits) {
  WorldSummary s;
  FreeGraph g(world, max_bfs_visits);
  const auto n = g.size();
  std::vector<std::int32_t> comp_start;
  std::vector<std::int64_t> comp_size;
  {
    // Components first, largest first for pruning; each one's iFUB starts from its
    // smallest cell.
    const Components comp = free_components(world);
    std::vector<std::pair<std::int64_t, std::int32_t>> comps;
    for (std::size_t v = 0; v < n; ++v)
      if (comps.size() == static_cast<std::size_t>(comp.dense_component[v]))
        comps.emplace_back(comp.sizes[comps.size()], static_cast<std::int32_t>(v));
    std::stable_sort(comps.begin(), comps.end(), [](auto& a, auto& b) { return a.first > b.first; });
    s.components = static_cast<std::int64_t>(comps.size());
    s.largest_component = comps.empty() ? 0 : comps.front().first;
    for (auto& c : comps) {
      comp_start.push_back(c.second);
      comp_size.push_back(c.first);
    }
  }
  std::int64_t upper = 0;  // proven bound for components whose diameter stayed open
  for (std::size_t c = 0; c < comp_start.size(); ++c) {
    if (comp_size[c] - 1 <= s.diameter) break;  // sorted by size: no later component can beat it
    if (g.stopped()) {
      upper = std::max(upper, comp_size[c] - 1);  // a component of k cells has diameter <= k-1
      continue;
    }
    const Bounds b = ifub(g, comp_start[c], s.diameter);
    s.bfs_runs += b.runs;
    s.diameter = std::max(s.diameter, b.lower);
    if (b.out_of_budget) upper = std::max(upper, std::min(b.upper, comp_size[c] - 1));
    // otherwise exact, or pruned because its upper bound is <= the diameter found so far
  }
  s.diameter_upper = std::max(upper, s.diameter);
  s.diameter_exact = s.diameter_upper == s.diameter;
  if (g.stopped() && !s.diameter_exact) {
    const Deadline clock(0);
    s.stop_reason = clock.expired() ? (clock.stopped() ? StopReason::Stopped : StopReason::Time) : StopReason::Nodes;
  }
  if (world.dimensions() == 2) s.holes = count_holes(world);
  return s;
}

std::int64_t diameter_all_pairs(const World& world) {
  FreeGraph g(world);
  std::int64_t best = 0;
  for (std::size_t v = 0; v < g.size(); ++v) best = std::max(best, g.bfs(static_cast<std::int32_t>(v)));
  return best;
}

}  // namespace tilt::io
