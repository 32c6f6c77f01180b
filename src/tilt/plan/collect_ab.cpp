#include "tilt/plan/collect_ab.hpp"

#include <algorithm>
#include <limits>
#include <random>
#include <unordered_set>

#include "tilt/core/components.hpp"
#include "tilt/plan/free_space.hpp"

namespace tilt::plan {

std::string_view to_string(PairStrategy s) {
  switch (s) {
    case PairStrategy::Closest: return "closest";
    case PairStrategy::Furthest: return "furthest";
    case PairStrategy::ConnectToFirst: return "connect_to_first";
    case PairStrategy::Random: return "random";
    case PairStrategy::FirstToLast: return "first_to_last";
  }
  return "closest";
}

std::optional<PairStrategy> parse_pair_strategy(std::string_view s) {
  std::string name(s);
  std::replace(name.begin(), name.end(), '-', '_');
  for (auto p : all_pair_strategies)
    if (name == to_string(p)) return p;
  return std::nullopt;
}

namespace {

constexpr std::uint32_t far = std::numeric_limits<std::uint32_t>::max();

// All-pairs free-space distances over dense indices (16 bits; only built when small).
class DistanceTable {
 public:
  static constexpr std::int32_t max_cells = 12000;  // 12000^2 * 2 bytes = 275 MiB at most

  explicit DistanceTable(const World& world) : n_(static_cast<std::size_t>(world.free_count())) {
    table_.assign(n_ * n_, std::numeric_limits<std::uint16_t>::max());
    for (std::size_t s = 0; s < n_; ++s) {
      const auto dist = free_space_distances(world, {world.free_cells()[s]});
      auto* row = table_.data() + s * n_;
      for (std::size_t t = 0; t < n_; ++t) {
        const auto d = dist[static_cast<std::size_t>(world.free_cells()[t])];
        if (d >= 0) row[t] = static_cast<std::uint16_t>(d);
      }
    }
  }
  std::uint32_t operator()(std::size_t a, std::size_t b) const {
    const auto d = table_[a * n_ + b];
    return d == std::numeric_limits<std::uint16_t>::max() ? far : d;
  }
  std::uint64_t megabytes() const { return (table_.size() * 2) >> 20; }

 private:
  std::size_t n_;
  std::vector<std::uint16_t> table_;
};

struct Pair {
  std::int32_t a = no_cell, b = no_cell;
  std::uint32_t distance = far;
};

// Closest pair by one multi-source BFS: the minimum of d(u) + 1 + d(v) over edges whose
// ends have different nearest sources is exactly the closest-pair distance.
Pair closest_pair(const World& world, const Bitset& config, std::vector<std::int32_t>& dist,
                  std::vector<std::int32_t>& label, std::vector<std::int32_t>& queue) {
  std::fill(dist.begin(), dist.end(), unreachable);
  queue.clear();
  config.for_each([&](std::size_t i) {
    dist[i] = 0;
    label[i] = static_cast<std::int32_t>(i);
    queue.push_back(static_cast<std::int32_t>(i));
  });
  const auto dirs = world.directions();
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto c = queue[head];
    for (auto d : dirs) {
      const auto j = world.neighbour(c, d);
      if (j == no_cell || dist[static_cast<std::size_t>(j)] != unreachable) continue;
      dist[static_cast<std::size_t>(j)] = dist[static_cast<std::size_t>(c)] + 1;
      label[static_cast<std::size_t>(j)] = label[static_cast<std::size_t>(c)];
      queue.push_back(j);
    }
  }
  Pair best;
  for (auto u : queue) {
    for (auto d : dirs) {
      const auto v = world.neighbour(u, d);
      if (v == no_cell) continue;
      const auto lu = label[static_cast<std::size_t>(u)], lv = label[static_cast<std::size_t>(v)];
      if (lu == lv) continue;
      const auto value = static_cast<std::uint32_t>(dist[static_cast<std::size_t>(u)] + dist[static_cast<std::size_t>(v)] + 1);
      const Pair p{std::min(lu, lv), std::max(lu, lv), value};
      if (p.distance < best.distance || (p.distance == best.distance && std::pair(p.a, p.b) < std::pair(best.a, best.b)))
        best = p;
    }
  }
  return best;  // distance == far: no two occupied cells in one component
}

Pair furthest_pair(const World& world, const Bitset& config, const DistanceTable* table) {
  std::vector<std::int32_t> cells;
  config.for_each([&](std::size_t i) { cells.push_back(static_cast<std::int32_t>(i)); });
  Pair best;
  best.distance = 0;
  bool found = false;
  for (std::size_t x = 0; x < cells.size(); ++x) {
    std::vector<std::int32_t> dist;
    if (!table) dist = free_space_distances(world, {cells[x]});
    for (std::size_t y = x + 1; y < cells.size(); ++y) {
      std::uint32_t d;
      if (table) {
        d = (*table)(static_cast<std::size_t>(world.dense(cells[x])), static_cast<std::size_t>(world.dense(cells[y])));
      } else {
        const auto v = dist[static_cast<std::size_t>(cells[y])];
        d = v < 0 ? far : static_cast<std::uint32_t>(v);
      }
      if (d == far) continue;
      if (!found || d > best.distance) {
        best = {cells[x], cells[y], d};
        found = true;
      }
    }
  }
  if (!found) best.distance = far;
  return best;
}

}  // namespace

CollectAbResult collect_ab(const Engine& engine, const Bitset& start, PairStrategy strategy, std::uint64_t seed,
                           const Limits& limits, const analysis::GoalGuard* guard) {
  const Deadline deadline(limits.max_seconds);
  const World& world = engine.world();
  CollectAbResult result;
  result.algorithm = "collect_ab";
  result.strategy = std::string(to_string(strategy));
  const auto finish = [&](Status s, StopReason why, std::string_view note) {
    return finished(result, s, why, note, deadline.elapsed());
  };

  if (engine.model().large()) return finish(Status::LimitReached, StopReason::DiedOut, "CollectAB is defined for small particles only");

  Bitset config = start;
  std::optional<analysis::GoalGuard::State> state;
  if (guard) {
    state = guard->start();
    if (!state) return finish(Status::Infeasible, StopReason::None, "more particles start on exits than the goal allows to lose");
    config = state->config;
  }
  result.lower_bound = config.count() > 1 ? 1 : 0;
  const auto components = free_components(world);
  if ((!guard || guard->allowance() == 0) && !in_one_component(world, components, config))
    return finish(Status::Infeasible, StopReason::None, "the particles lie in different components of the free space");

  const auto n = static_cast<std::size_t>(world.grid_size());
  std::vector<std::int32_t> dist(n), label(n, -1), queue, parent(n);
  std::vector<std::uint8_t> via(n);
  std::optional<DistanceTable> table;
  if (strategy == PairStrategy::Furthest && world.free_count() <= DistanceTable::max_cells) {
    table.emplace(world);
    result.peak_memory_mb = table->megabytes();
  }
  std::mt19937_64 rng(seed);
  const auto dirs = world.directions();
  const Bitset before_unused(n);  // small particles: track() ignores the configuration

  while (config.count() > 1) {
    if (deadline.expired()) return finish(Status::LimitReached, StopReason::Time, "time limit reached");
    // Choose the pair.
    Pair pair;
    switch (strategy) {
      case PairStrategy::Closest: pair = closest_pair(world, config, dist, label, queue); break;
      case PairStrategy::Furthest: pair = furthest_pair(world, config, table ? &*table : nullptr); break;
      case PairStrategy::ConnectToFirst: {
        const auto a = config.first();
        pair = {static_cast<std::int32_t>(a), static_cast<std::int32_t>(config.next(a + 1)), 0};
        break;
      }
      case PairStrategy::FirstToLast: {
        std::size_t last = 0;
        config.for_each([&](std::size_t i) { last = i; });
        pair = {static_cast<std::int32_t>(config.first()), static_cast<std::int32_t>(last), 0};
        break;
      }
      case PairStrategy::Random: {
        const auto cells = config.indices();
        const auto x = static_cast<std::size_t>(rng() % cells.size());
        auto y = static_cast<std::size_t>(rng() % (cells.size() - 1));
        if (y >= x) ++y;
        pair = {static_cast<std::int32_t>(cells[x]), static_cast<std::int32_t>(cells[y]), 0};
        break;
      }
    }
    if (pair.a == no_cell || pair.distance == far)
      return finish(Status::Infeasible, StopReason::None, "the particles lie in different components of the free space");

    PairRecord record;
    record.a = pair.a;
    record.b = pair.b;
    record.occupied_before = config.count();
    {
      const auto d = free_space_distances(world, {pair.a})[static_cast<std::size_t>(pair.b)];
      record.distance = d < 0 ? far : static_cast<std::uint32_t>(d);
    }
    // CollectAB(a, b).
    std::int32_t a = pair.a, b = pair.b;
    std::unordered_set<std::uint64_t> seen;  // (a, b) at round starts: a repeat is a cycle
    while (a != b && b != no_cell) {
      if (!seen.insert((static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b)).second)
        return finish(Status::LimitReached, StopReason::DiedOut, "CollectAB cycles: this pair can never be joined this way");
      if (limits.max_nodes && result.nodes_expanded >= limits.max_nodes)
        return finish(Status::LimitReached, StopReason::Nodes, "node limit reached");
      if (deadline.expired()) return finish(Status::LimitReached, StopReason::Time, "time limit reached");
      ++result.nodes_expanded;
      // Shortest control sequence moving a onto b's position: BFS over a's own moves.
      std::fill(dist.begin(), dist.end(), unreachable);
      queue.clear();
      dist[static_cast<std::size_t>(a)] = 0;
      queue.push_back(a);
      for (std::size_t head = 0; head < queue.size() && dist[static_cast<std::size_t>(b)] == unreachable; ++head) {
        const auto c = queue[head];
        for (auto d : dirs) {
          const auto j = guard ? guard->lone_step(c, d) : engine.track(before_unused, c, d);
          if (j == no_cell || dist[static_cast<std::size_t>(j)] != unreachable) continue;
          dist[static_cast<std::size_t>(j)] = dist[static_cast<std::size_t>(c)] + 1;
          parent[static_cast<std::size_t>(j)] = c;
          via[static_cast<std::size_t>(j)] = static_cast<std::uint8_t>(d);
          queue.push_back(j);
        }
      }
      if (dist[static_cast<std::size_t>(b)] == unreachable)
        return finish(Status::LimitReached, StopReason::DiedOut,
                      guard ? "a cannot be moved onto b's position by commands that keep it (no exit entered, no avoided "
                              "sensitive cell rested on; a heuristic failure, not a proof)"
                            : "a cannot be moved onto b's position (maximal moves)");
      Plan path;
      for (auto c = b; c != a; c = parent[static_cast<std::size_t>(c)])
        path.push_back(static_cast<Direction>(via[static_cast<std::size_t>(c)]));
      std::reverse(path.begin(), path.end());
      std::uint64_t issued = 0;
      for (auto d : path) {
        ++issued;
        if (guard) {
          if (!guard->step(*state, d))
            return finish(Status::LimitReached, StopReason::DiedOut,
                          "a command of CollectAB's path would break the goal's constraints (a heuristic failure, not a proof)");
          config = state->config;
        } else {
          engine.apply(config, d);
        }
        a = engine.track(before_unused, a, d);
        b = engine.track(before_unused, b, d);
        result.plan.push_back(d);
        if (b == no_cell) break;  // b was lost, as the allowance permits: this call is over
      }
      record.commands += issued;
      ++record.iterations;
      if (limits.max_horizon && result.plan.size() > limits.max_horizon)
        return finish(Status::LimitReached, StopReason::Horizon, "plan length limit (max_horizon) reached");
    }
    record.occupied_after = config.count();
    result.max_pair_commands = std::max(result.max_pair_commands, record.commands);
    result.pairs.push_back(record);
  }
  result.has_plan = true;
  return finish(Status::Found, StopReason::None, "");
}

}  // namespace tilt::plan
