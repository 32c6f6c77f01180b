// Greedy and beam under exits and sensitive cells (constrained_heuristics.hpp).
#include "tilt/plan/constrained_heuristics.hpp"

#include <algorithm>
#include <deque>
#include <tuple>
#include <unordered_set>

namespace tilt::plan {

namespace {

using analysis::ConstrainedPairs;
using analysis::GoalGuard;
using State = GoalGuard::State;

std::vector<std::int32_t> occupied(const Bitset& config) {
  std::vector<std::int32_t> v;
  config.for_each([&](std::size_t i) { v.push_back(static_cast<std::int32_t>(i)); });
  return v;
}

// Whether every occupied pair can still merge under the pair constraint.
bool all_mergeable(const ConstrainedPairs& pairs, const std::vector<std::int32_t>& cells) {
  for (std::size_t a = 0; a < cells.size(); ++a)
    for (std::size_t b = a + 1; b < cells.size(); ++b)
      if (pairs.distance(cells[a], cells[b]) < 0) return false;
  return true;
}

// The table, or why there is none.
std::optional<ConstrainedPairs> pair_table(const GoalGuard& guard, const Limits& limits, PlanResult& r,
                                           const Deadline& clock) {
  auto pairs = ConstrainedPairs::build(guard, limits);
  if (!pairs) {
    const auto free = guard.engine().world().free_count();
    const StopReason why = clock.expired() ? StopReason::Time
                           : free > ConstrainedPairs::max_cells ? StopReason::DiedOut
                                                                : StopReason::Memory;
    r.conclude(Status::LimitReached, why,
               "the constrained pair table was not built (" + std::to_string(free) + " free cells; at most " +
                   std::to_string(ConstrainedPairs::max_cells) + ", within the memory and time limits)",
               clock.elapsed());
    return std::nullopt;
  }
  r.peak_memory_mb = std::max<std::uint64_t>(r.peak_memory_mb, pairs->memory_bytes() >> 20);
  return pairs;
}

// Settles what the start proves, before any search: particles lost before the first move
// beyond the allowance, or (no loss allowed) a pair that cannot merge. Returns the start
// when neither; sets r's lower bound from the pair table when no loss is allowed.
std::optional<State> checked_start(const GoalGuard& guard, const ConstrainedPairs& pairs, PlanResult& r,
                                   const Deadline& clock) {
  auto s = guard.start();
  if (!s) {
    r.conclude(Status::Infeasible, StopReason::None, "more particles start on exits than the goal allows to lose",
               clock.elapsed());
    return std::nullopt;
  }
  if (guard.allowance() == 0) {
    const auto cells = occupied(s->config);
    std::int32_t best = 0;
    for (std::size_t a = 0; a < cells.size(); ++a)
      for (std::size_t b = a + 1; b < cells.size(); ++b) {
        const auto d = pairs.distance(cells[a], cells[b]);
        if (d < 0) {
          r.conclude(Status::Infeasible, StopReason::None,
                     "two particles cannot merge by commands that keep both and rest neither on a sensitive cell",
                     clock.elapsed());
          return std::nullopt;
        }
        best = std::max(best, d);
      }
    r.raise_lower_bound(static_cast<std::uint64_t>(best), "constrained_pair_distance");
  }
  return s;
}

// A shortest walk of a lone particle from c to `to` by allowed commands (empty when none
// or when c == to; `found` says which).
Plan lone_walk(const GoalGuard& guard, std::int32_t c, std::int32_t to, bool& found) {
  const World& w = guard.engine().world();
  std::vector<std::int32_t> parent(static_cast<std::size_t>(w.grid_size()), no_cell);
  std::vector<std::uint8_t> via(parent.size(), 0);
  std::deque<std::int32_t> queue{c};
  parent[static_cast<std::size_t>(c)] = c;
  while (!queue.empty() && parent[static_cast<std::size_t>(to)] == no_cell) {
    const auto x = queue.front();
    queue.pop_front();
    for (auto d : w.directions()) {
      const auto y = guard.lone_step(x, d);
      if (y == no_cell || parent[static_cast<std::size_t>(y)] != no_cell) continue;
      parent[static_cast<std::size_t>(y)] = x;
      via[static_cast<std::size_t>(y)] = static_cast<std::uint8_t>(d);
      queue.push_back(y);
    }
  }
  found = parent[static_cast<std::size_t>(to)] != no_cell;
  Plan walk;
  if (!found) return walk;
  for (auto y = to; y != c; y = parent[static_cast<std::size_t>(y)]) walk.push_back(static_cast<Direction>(via[static_cast<std::size_t>(y)]));
  std::reverse(walk.begin(), walk.end());
  return walk;
}

// Applies `word` to s when the goal allows every command of it.
bool follow(const GoalGuard& guard, State& s, const Plan& word) {
  State t = s;
  for (auto d : word)
    if (!guard.step(t, d)) return false;
  s = std::move(t);
  return true;
}

PlanResult greedy_with(const GoalGuard& guard, const ConstrainedPairs& pairs, State s, PlanResult r,
                       const Limits& limits, const Deadline& clock) {
  const auto finish = [&](Status st, StopReason why, std::string_view note) {
    return finished(r, st, why, note, clock.elapsed());
  };
  const bool strict = guard.allowance() == 0;
  constexpr std::size_t max_candidates = 64;
  while (!guard.collected(s)) {
    if (clock.expired())
      return finish(Status::LimitReached, clock.stopped() ? StopReason::Stopped : StopReason::Time, "time limit reached");
    if (limits.max_nodes && r.nodes_expanded >= limits.max_nodes)
      return finish(Status::LimitReached, StopReason::Nodes, "node limit reached");
    ++r.nodes_expanded;
    const auto cells = occupied(s.config);
    if (cells.size() == 1) {  // collected, but not on the requested cell
      bool found = false;
      const Plan walk = lone_walk(guard, cells[0], *guard.goal().cell, found);
      if (!found || !follow(guard, s, walk))
        return finish(Status::LimitReached, StopReason::DiedOut,
                      "the collected particle cannot walk to the requested cell under the constraints");
      r.plan.insert(r.plan.end(), walk.begin(), walk.end());
      continue;
    }
    std::vector<std::tuple<std::int32_t, std::int32_t, std::int32_t>> candidates;  // distance, a, b
    for (std::size_t a = 0; a < cells.size(); ++a)
      for (std::size_t b = a + 1; b < cells.size(); ++b) {
        const auto d = pairs.distance(cells[a], cells[b]);
        if (d > 0) candidates.emplace_back(d, cells[a], cells[b]);
      }
    const auto keep = std::min(candidates.size(), max_candidates);
    std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(keep), candidates.end());
    candidates.resize(keep);
    bool taken = false;
    // First pass: words that keep every remaining pair mergeable; without a loss allowance
    // no other word can lead to a plan, with one a later loss may settle the pair.
    for (int pass = 0; pass < (strict ? 1 : 2) && !taken; ++pass)
      for (const auto& [d, a, b] : candidates) {
        const Plan word = pairs.merge_word(a, b);
        State t = s;
        if (!follow(guard, t, word)) continue;
        if (pass == 0 && !all_mergeable(pairs, occupied(t.config))) continue;
        s = std::move(t);
        r.plan.insert(r.plan.end(), word.begin(), word.end());
        taken = true;
        break;
      }
    if (!taken)
      return finish(Status::LimitReached, StopReason::DiedOut,
                    "no occupied pair's merge word is allowed for the whole swarm (a heuristic failure, not a proof)");
    if (limits.max_horizon && r.plan.size() > limits.max_horizon)
      return finish(Status::LimitReached, StopReason::Horizon, "plan length limit (max_horizon) reached");
  }
  r.has_plan = true;
  return finish(Status::Found, StopReason::None, "");
}

}  // namespace

PlanResult constrained_greedy(const GoalGuard& guard, const Limits& limits) {
  const Deadline clock(limits.max_seconds);
  PlanResult r;
  r.algorithm = "greedy";
  r.strategy = "eppstein";
  if (guard.engine().model().large()) {
    r.conclude(Status::LimitReached, StopReason::DiedOut, "pair merging is defined for small particles only", clock.elapsed());
    return r;
  }
  const auto pairs = pair_table(guard, limits, r, clock);
  if (!pairs) return r;
  auto s = checked_start(guard, *pairs, r, clock);
  if (!s) return r;
  return greedy_with(guard, *pairs, std::move(*s), std::move(r), limits, clock);
}

PlanResult constrained_beam(const GoalGuard& guard, const Limits& limits, std::size_t width) {
  const Deadline clock(limits.max_seconds);
  if (width == 0) width = constrained_beam_width;
  PlanResult r;
  r.algorithm = "beam";
  r.strategy = "forward";
  const Engine& engine = guard.engine();
  const World& w = engine.world();
  if (engine.model().large()) {
    r.conclude(Status::LimitReached, StopReason::DiedOut, "the beam is defined for small particles only", clock.elapsed());
    return r;
  }
  const auto pairs = pair_table(guard, limits, r, clock);
  if (!pairs) return r;
  auto s0 = checked_start(guard, *pairs, r, clock);
  if (!s0) return r;

  // The greedy plan first: the beam only looks for a shorter one.
  PlanResult g;
  g.algorithm = "greedy";
  g.strategy = "eppstein";
  g = greedy_with(guard, *pairs, *s0, std::move(g), limits, clock);
  if (g.has_plan) r.add_upper_bound(g.plan.size(), "greedy");
  r.nodes_expanded = g.nodes_expanded;

  const bool strict = guard.allowance() == 0;
  const auto big = static_cast<double>(2 * w.free_count() + 2);
  auto score = [&](const State& s) -> std::optional<double> {
    const auto cells = occupied(s.config);
    double sum = 0;
    auto term = [&](std::int32_t a, std::int32_t b) -> bool {
      const auto d = pairs->distance(a, b);
      if (d < 0 && strict) return false;
      sum += d < 0 ? big : d;
      return true;
    };
    if (cells.size() <= 64) {
      for (std::size_t a = 0; a < cells.size(); ++a)
        for (std::size_t b = a + 1; b < cells.size(); ++b)
          if (!term(cells[a], cells[b])) return std::nullopt;
    } else {
      for (std::size_t b = 1; b < cells.size(); ++b)
        if (!term(cells[0], cells[b])) return std::nullopt;
    }
    if (guard.goal().cell)
      for (auto c : cells)
        if (!term(c, *guard.goal().cell)) return std::nullopt;
    return static_cast<double>(cells.size()) * 1e9 + sum;
  };

  struct Node {
    std::uint32_t parent;
    Direction dir;
  };
  struct Entry {
    State state;
    std::uint32_t node;
    double score;
  };
  std::vector<Node> nodes{{UINT32_MAX, Direction::Up}};
  std::vector<Entry> frontier{{*s0, 0, 0}}, children;
  std::unordered_set<std::string> seen{guard.key(*s0)};
  std::uint64_t key_bytes = 0;
  const std::uint64_t memory_limit = limits.max_memory_mb * 1024 * 1024;
  const std::size_t bound = g.has_plan ? g.plan.size() : 4 * static_cast<std::size_t>(w.free_count()) + 64;
  std::optional<std::uint32_t> found;
  if (guard.collected(*s0)) found = 0;
  StopReason stop = StopReason::None;
  for (std::size_t depth = 1; depth < bound && !found && stop == StopReason::None; ++depth) {
    children.clear();
    for (const auto& e : frontier) {
      if (clock.expired()) {
        stop = clock.stopped() ? StopReason::Stopped : StopReason::Time;
        break;
      }
      if (limits.max_nodes && r.nodes_expanded >= limits.max_nodes) {
        stop = StopReason::Nodes;
        break;
      }
      ++r.nodes_expanded;
      for (auto d : w.directions()) {
        State t = e.state;
        if (!guard.step(t, d)) continue;
        auto key = guard.key(t);
        const auto size = key.size();
        if (!seen.insert(std::move(key)).second) continue;
        key_bytes += size + 48;
        const auto sc = score(t);
        if (!sc) continue;
        nodes.push_back({e.node, d});
        const auto id = static_cast<std::uint32_t>(nodes.size() - 1);
        if (guard.collected(t)) {
          found = id;
          break;
        }
        children.push_back({std::move(t), id, *sc});
      }
      if (found) break;
      if (memory_limit && key_bytes > memory_limit) {
        stop = StopReason::Memory;
        break;
      }
    }
    if (found || stop != StopReason::None) break;
    if (children.empty()) {
      stop = StopReason::DiedOut;
      break;
    }
    const auto keep = std::min(children.size(), width);
    std::partial_sort(children.begin(), children.begin() + static_cast<std::ptrdiff_t>(keep), children.end(),
                      [](const Entry& a, const Entry& b) { return a.score < b.score; });
    children.resize(keep);
    frontier.swap(children);
  }
  if (found) {
    for (auto q = *found; nodes[q].parent != UINT32_MAX; q = nodes[q].parent) r.plan.push_back(nodes[q].dir);
    std::reverse(r.plan.begin(), r.plan.end());
    r.has_plan = true;
    r.add_upper_bound(r.plan.size(), "beam");
    return finished(r, Status::Found, StopReason::None, "", clock.elapsed());
  }
  if (g.has_plan) {
    r.plan = g.plan;
    r.has_plan = true;
    r.strategy = "greedy";
    // A limit that stopped the beam leaves the greedy plan, found in full.
    const std::string why = stop == StopReason::None ? "" : "the forward beam stopped (" + std::string(to_string(stop)) + "); the greedy plan stands";
    return finished(r, Status::Found, StopReason::None, why, clock.elapsed());
  }
  if (g.status == Status::LimitReached && g.stop_reason != StopReason::DiedOut && stop == StopReason::None) stop = g.stop_reason;
  return finished(r, Status::LimitReached, stop == StopReason::None ? StopReason::DiedOut : stop,
                  "neither the greedy nor the forward beam found a plan under the constraints (a heuristic failure, not a proof)",
                  clock.elapsed());
}

}  // namespace tilt::plan
