// The large-particle search of the exact solver (see large_search.hpp).
#include "tilt/plan/exact/large_search.hpp"

#include <string>

#include "tilt/plan/exact/upper_bounds.hpp"
#include "tilt/plan/exact_store.hpp"

namespace tilt::plan::exact {

PlanResult search_large(const Engine& engine, const Bitset& start, const Limits& limits,
                        const ExactOptions& options, Deadline& clock) {
  PlanResult r;
  r.algorithm = "exact";
  r.strategy = "bfs-large";
  const std::uint64_t memory_limit = limits.max_memory_mb * 1024 * 1024;
  std::uint64_t best_len = no_bound;
  std::string note;
  if (options.incumbent) {
    if (collects(engine, start, *options.incumbent, std::nullopt)) {
      r.plan = *options.incumbent;
      r.has_plan = true;
      best_len = r.plan.size();
    } else {
      note = "incumbent ignored: it does not collect; ";
    }
  }
  auto finish = [&](Status st, const std::string& remark, std::uint64_t mem) {
    r.peak_memory_mb = mib(mem);
    return finished(r, st, note + remark, clock.elapsed());
  };
  if (engine.collected(start)) {
    r.plan.clear();
    r.has_plan = true;
    r.optimal = true;
    return finish(Status::Found, "start is already collected", 0);
  }
  const auto dirs = engine.world().directions();
  detail::ConfigStore store(start.word_count() ? start.word_count() : 1);
  store.insert(start.words(), detail::ConfigStore::no_node, Direction::Up);
  std::uint32_t p = 0, depth = 0, layer_end = 1;
  Bitset cur(start.size());
  while (true) {
    if (p == store.size()) {
      if (best_len != no_bound) {
        r.optimal = true;
        r.lower_bound = best_len;
        return finish(Status::Found, "optimal (incumbent; reachable set exhausted)", store.memory_bytes());
      }
      return finish(Status::Infeasible, "reachable configurations exhausted, none collected", store.memory_bytes());
    }
    if (p == layer_end) {
      ++depth;
      layer_end = store.size();
    }
    // Every configuration of depth < depth + 1 has been generated and is not collected.
    r.lower_bound = std::max<std::uint64_t>(r.lower_bound, depth + std::uint64_t{1});
    if (depth + std::uint64_t{1} >= best_len) {
      r.optimal = true;
      r.lower_bound = best_len;
      return finish(Status::Found, "optimal (the incumbent meets the breadth-first bound)", store.memory_bytes());
    }
    if (limits.max_horizon && depth + std::uint64_t{1} > limits.max_horizon)
      return finish(Status::LimitReached, "no plan within the horizon", store.memory_bytes());
    std::copy(store.config(p), store.config(p) + store.words(), cur.words());
    ++r.nodes_expanded;
    if (limits.max_nodes && r.nodes_expanded > limits.max_nodes)
      return finish(Status::LimitReached, "node limit reached", store.memory_bytes());
    if ((r.nodes_expanded & 255) == 0 && clock.expired())
      return finish(Status::LimitReached, "time limit reached", store.memory_bytes());
    if (options.progress && (r.nodes_expanded & 255) == 0) options.progress->update(r.nodes_expanded, depth);
    for (auto d : dirs) {
      Bitset next = cur;
      engine.apply(next, d);
      if (next == cur) continue;
      if (memory_limit && store.memory_bytes() + store.next_growth_bytes() > memory_limit)
        return finish(Status::LimitReached, "memory limit reached", store.memory_bytes());
      auto [id, inserted] = store.insert(next.words(), p, d);
      if (!inserted) continue;
      if (engine.collected(next)) {
        // Breadth-first: the first collected configuration generated is a shortest plan.
        r.plan = store.path(id);
        r.has_plan = true;
        r.optimal = true;
        r.lower_bound = r.plan.size();
        return finish(Status::Found, "optimal (breadth-first)", store.memory_bytes());
      }
    }
    ++p;
  }
}

}  // namespace tilt::plan::exact
