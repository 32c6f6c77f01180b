// The large-particle search of the exact solver (see large_search.hpp).
#include "tilt/plan/exact/large_search.hpp"

#include <string>

#include "tilt/core/config_bfs.hpp"
#include "tilt/plan/exact/upper_bounds.hpp"

namespace tilt::plan::exact {

PlanResult search_large(const Engine& engine, const Bitset& start, const Limits& limits, const ExactOptions& options,
                        Deadline& clock) {
  PlanResult r;
  r.algorithm = "exact";
  r.strategy = "bfs-large";
  const std::uint64_t memory_limit = limits.max_memory_mb * 1024 * 1024;
  const Incumbent inc = caller_incumbent(engine, start, options, std::nullopt);
  if (inc.has_plan) {
    r.plan = inc.plan;
    r.has_plan = true;
  }
  auto finish = [&](Status st, const std::string& remark, std::uint64_t mem) {
    r.peak_memory_mb = mib(mem);
    return finished(r, st, inc.note + remark, clock.elapsed());
  };
  if (engine.collected(start)) {
    r.plan.clear();
    r.has_plan = true;
    r.optimal = true;
    return finish(Status::Found, "start is already collected", 0);
  }
  auto found = [&](std::uint64_t length, const std::string& remark, std::uint64_t mem) {
    r.optimal = true;
    r.lower_bound = length;
    return finish(Status::Found, remark, mem);
  };
  const auto dirs = engine.world().directions();
  ConfigBfs bfs(engine, start);
  while (true) {
    const std::uint64_t mem = bfs.store().memory_bytes();
    if (bfs.exhausted()) {
      if (inc.has_plan) return found(inc.length, "optimal (incumbent; reachable set exhausted)", mem);
      return finish(Status::Infeasible, "reachable configurations exhausted, none collected", mem);
    }
    const std::uint32_t depth = bfs.take();
    // Every configuration of depth < depth + 1 has been generated and is not collected.
    r.lower_bound = std::max<std::uint64_t>(r.lower_bound, depth + std::uint64_t{1});
    if (depth + std::uint64_t{1} >= inc.length) return found(inc.length, "optimal (the incumbent meets the breadth-first bound)", mem);
    if (limits.max_horizon && depth + std::uint64_t{1} > limits.max_horizon)
      return finish(Status::LimitReached, "no plan within the horizon", mem);
    ++r.nodes_expanded;
    if (limits.max_nodes && r.nodes_expanded > limits.max_nodes) return finish(Status::LimitReached, "node limit reached", mem);
    if ((r.nodes_expanded & 255) == 0 && clock.expired()) return finish(Status::LimitReached, "time limit reached", mem);
    if (options.progress && (r.nodes_expanded & 255) == 0) options.progress->update(r.nodes_expanded, depth);
    for (auto d : dirs) {
      const Bitset& next = bfs.move(d);
      if (next == bfs.current()) continue;
      if (memory_limit && bfs.store().memory_bytes() + bfs.store().next_growth_bytes() > memory_limit)
        return finish(Status::LimitReached, "memory limit reached", bfs.store().memory_bytes());
      const auto [id, inserted] = bfs.keep();
      if (!inserted || !engine.collected(next)) continue;
      // Breadth-first: the first collected configuration generated is a shortest plan.
      r.plan = bfs.path(id);
      r.has_plan = true;
      return found(r.plan.size(), "optimal (breadth-first)", bfs.store().memory_bytes());
    }
  }
}

}  // namespace tilt::plan::exact
