// Alg. 1 of the paper, kept literal (see bfs.hpp), as a ConfigBfs.
#include "tilt/plan/bfs.hpp"

#include <string>
#include <vector>

#include "tilt/core/config_bfs.hpp"

namespace tilt::plan {

PlanResult paper_bfs(const Engine& engine, const Bitset& start, const Limits& limits) {
  Deadline clock(limits.max_seconds);
  PlanResult r;
  r.algorithm = "bfs";
  r.strategy = "paper";
  // The paper's command order: u, d, r, l (3D worlds append f, b).
  std::vector<Direction> order = {Direction::Up, Direction::Down, Direction::Right, Direction::Left};
  if (engine.world().dimensions() == 3) {
    order.push_back(Direction::Front);
    order.push_back(Direction::Back);
  }
  ConfigBfs bfs(engine, start);
  const std::uint64_t memory_limit = limits.max_memory_mb * 1024 * 1024;
  auto finish = [&](Status s, StopReason why, std::string note) {
    r.status = s;
    r.stop_reason = why;
    r.nodes_generated = bfs.size();  // the paper's list length e
    r.seconds = clock.elapsed();
    r.peak_memory_mb = (bfs.store().memory_bytes() + (1 << 20) - 1) >> 20;
    r.note = std::move(note) + "; list length e = " + std::to_string(bfs.size());
    return r;
  };
  while (true) {
    // The paper's pointer p walks the list; the collected configuration is recognised
    // when p reaches it.
    if (bfs.exhausted()) return finish(Status::Infeasible, StopReason::None, "reachable configurations exhausted, none collected");
    const std::uint32_t depth = bfs.take();
    r.lower_bound = depth;
    if (limits.max_horizon && depth > limits.max_horizon) return finish(Status::LimitReached, StopReason::Horizon, "horizon limit reached");
    r.nodes_expanded = bfs.taken();  // configurations taken from the queue
    if (engine.collected(bfs.current())) {
      r.plan = bfs.path(bfs.current_id());
      r.has_plan = true;
      r.optimal = true;
      r.lower_bound = r.plan.size();
      return finish(Status::Found, StopReason::None, "shortest plan (breadth-first)");
    }
    if (limits.max_nodes && r.nodes_expanded >= limits.max_nodes) return finish(Status::LimitReached, StopReason::Nodes, "node limit reached");
    if ((bfs.current_id() & 1023) == 0 && clock.expired()) return finish(Status::LimitReached, StopReason::Time, "time limit reached");
    for (auto d : order) {
      bfs.move(d);
      if (memory_limit && bfs.store().memory_bytes() + bfs.store().next_growth_bytes() > memory_limit)
        return finish(Status::LimitReached, StopReason::Memory, "memory limit reached");
      if (bfs.size() >= ConfigStore::max_nodes()) return finish(Status::LimitReached, StopReason::StoreFull, "node store full");
      bfs.keep();
    }
  }
}

}  // namespace tilt::plan
