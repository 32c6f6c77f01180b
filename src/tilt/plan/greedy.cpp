#include "tilt/plan/greedy.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tilt/plan/merge_words.hpp"
#include "tilt/plan/plan_shortening.hpp"

namespace tilt::plan {

std::string_view to_string(GreedyRule r) { return r == GreedyRule::Eppstein ? "eppstein" : "rate"; }

namespace {

struct Candidate {
  std::int32_t distance, a, b;  // a, b dense
  bool operator<(const Candidate& o) const {
    return std::tie(distance, a, b) < std::tie(o.distance, o.a, o.b);
  }
};

// The `limit` occupied pairs with the smallest merge distances (max-heap of the best).
std::vector<Candidate> closest_pairs(const analysis::PairGraph& pg, const std::vector<std::int32_t>& cells,
                                     std::size_t limit) {
  std::vector<Candidate> heap;
  heap.reserve(limit + 1);
  for (std::size_t x = 0; x < cells.size(); ++x) {
    for (std::size_t y = x + 1; y < cells.size(); ++y) {
      const auto d = pg.distance_dense(cells[x], cells[y]);
      if (d < 0) continue;
      if (heap.size() == limit && d >= heap.front().distance) continue;
      heap.push_back({d, cells[x], cells[y]});
      std::push_heap(heap.begin(), heap.end());
      if (heap.size() > limit) {
        std::pop_heap(heap.begin(), heap.end());
        heap.pop_back();
      }
    }
    if (heap.size() == limit && heap.front().distance == 1) break;  // cannot get closer
  }
  std::sort_heap(heap.begin(), heap.end());
  return heap;
}

}  // namespace

PlanResult greedy_collect(const Engine& engine, const Bitset& start, const analysis::PairGraph& pg,
                          const Limits& limits, const GreedyOptions& options) {
  const Deadline deadline(limits.max_seconds);
  const World& world = engine.world();
  PlanResult result;
  result.algorithm = "greedy";
  result.strategy = std::string(to_string(options.rule));
  result.peak_memory_mb = pg.memory_bytes() >> 20;
  // Every stop says why itself (collect's front door no longer infers it).
  const auto finish = [&](Status s, StopReason why, std::string_view note) {
    return finished(result, s, why, note, deadline.elapsed());
  };
  if (engine.model().large())
    return finish(Status::LimitReached, StopReason::DiedOut, "pair merging is defined for small particles only");
  if (pg.move() != engine.model().move) throw std::invalid_argument("greedy_collect: pair graph built for another move kind");

  Bitset config = start;
  auto cells = dense_cells(world, config);
  const auto lb = max_merge_distance(pg, cells);
  if (lb < 0) return finish(Status::Infeasible, StopReason::None, "two occupied cells can never be merged");
  result.lower_bound = static_cast<std::uint64_t>(lb);
  const bool check_mergeable = !pg.all_mergeable();
  const auto grid = [&](std::int32_t dense) { return world.free_cells()[static_cast<std::size_t>(dense)]; };

  while (cells.size() > 1) {
    if (deadline.expired())
      return finish(Status::LimitReached, deadline.stopped() ? StopReason::Stopped : StopReason::Time, "time limit reached");
    if (limits.max_nodes && result.nodes_expanded >= limits.max_nodes)
      return finish(Status::LimitReached, StopReason::Nodes, "node limit reached");
    ++result.nodes_expanded;
    const std::size_t want = options.rule == GreedyRule::Eppstein ? 1 : std::max<std::size_t>(1, options.candidates);
    // Under maximal moves a word may strand another pair: then more candidates are tried.
    const auto candidates = closest_pairs(pg, cells, check_mergeable ? std::max<std::size_t>(want, 16) : want);
    Plan best;
    double best_rate = -1;
    Bitset best_config;
    for (const auto& c : candidates) {
      const auto word = merge_word(engine, pg, grid(c.a), grid(c.b));
      Bitset t = config;
      const auto before = static_cast<double>(cells.size());
      std::size_t best_len = 0;
      double rate = -1;
      for (std::size_t i = 0; i < word.size(); ++i) {
        engine.apply(t, word[i]);
        if (options.rule == GreedyRule::Eppstein) continue;
        const double r = (before - static_cast<double>(t.count())) / static_cast<double>(i + 1);
        if (r > rate) {
          rate = r;
          best_len = i + 1;
        }
      }
      if (options.rule == GreedyRule::Eppstein) {
        rate = 1;
        best_len = word.size();
      }
      if (rate <= best_rate) continue;
      Plan prefix(word.begin(), word.begin() + static_cast<std::ptrdiff_t>(best_len));
      Bitset next = config;
      engine.apply(next, prefix);
      if (check_mergeable && max_merge_distance(pg, dense_cells(world, next)) < 0) continue;
      best_rate = rate;
      best = std::move(prefix);
      best_config = std::move(next);
      if (options.rule == GreedyRule::Eppstein) break;
    }
    if (best.empty())
      return finish(Status::LimitReached, StopReason::DiedOut,
                    "every candidate merge word strands an unmergeable pair (maximal moves)");
    config = std::move(best_config);
    result.plan.insert(result.plan.end(), best.begin(), best.end());
    if (limits.max_horizon && result.plan.size() > limits.max_horizon)
      return finish(Status::LimitReached, StopReason::Horizon, "plan length limit (max_horizon) reached");
    cells = dense_cells(world, config);
  }
  result.has_plan = true;
  if (options.shorten) {
    Limits rest = limits;
    if (limits.max_seconds > 0) rest.max_seconds = std::max(0.0, limits.max_seconds - deadline.elapsed());
    ShortenOptions so;
    so.pairs = &pg;
    result.plan = shorten_plan(engine, start, result.plan, rest, so);
  }
  return finish(Status::Found, StopReason::None, "");
}

}  // namespace tilt::plan
