// Alg. 1 of the paper, kept literal (see bfs.hpp); storage is the compact ConfigStore.
#include "tilt/plan/bfs.hpp"

#include <string>
#include <vector>

#include "tilt/plan/exact_store.hpp"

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
  detail::ConfigStore store(start.word_count() ? start.word_count() : 1);
  Bitset cur(start.size());
  std::vector<std::uint64_t> zero(store.words(), 0);
  store.insert(start.word_count() ? start.words() : zero.data(), detail::ConfigStore::no_node, Direction::Up);
  const std::uint64_t memory_limit = limits.max_memory_mb * 1024 * 1024;

  std::uint32_t p = 0;             // the paper's pointer (0-based here)
  std::uint32_t depth = 0;         // BFS depth of node p
  std::uint32_t layer_end = 1;     // first id of depth + 1
  auto finish = [&](Status s, StopReason why, std::string note) {
    r.status = s;
    r.stop_reason = why;
    r.nodes_generated = store.size();  // the paper's list length e
    r.seconds = clock.elapsed();
    r.peak_memory_mb = (store.memory_bytes() + (1 << 20) - 1) >> 20;
    r.note = std::move(note) + "; list length e = " + std::to_string(store.size());
    return r;
  };
  while (true) {
    if (p == store.size())
      return finish(Status::Infeasible, StopReason::None, "reachable configurations exhausted, none collected");
    if (p == layer_end) {
      ++depth;
      layer_end = store.size();
    }
    r.lower_bound = depth;
    if (limits.max_horizon && depth > limits.max_horizon)
      return finish(Status::LimitReached, StopReason::Horizon, "horizon limit reached");
    std::copy(store.config(p), store.config(p) + store.words(), cur.words());
    r.nodes_expanded = std::uint64_t{p} + 1;  // configurations taken from the queue
    if (engine.collected(cur)) {
      r.plan = store.path(p);
      r.has_plan = true;
      r.optimal = true;
      r.lower_bound = r.plan.size();
      return finish(Status::Found, StopReason::None, "shortest plan (breadth-first)");
    }
    if (limits.max_nodes && r.nodes_expanded >= limits.max_nodes)
      return finish(Status::LimitReached, StopReason::Nodes, "node limit reached");
    if ((p & 1023) == 0 && clock.expired())
      return finish(Status::LimitReached, StopReason::Time, "time limit reached");
    for (auto d : order) {
      Bitset next = cur;
      engine.apply(next, d);
      if (memory_limit && store.memory_bytes() + store.next_growth_bytes() > memory_limit)
        return finish(Status::LimitReached, StopReason::Memory, "memory limit reached");
      if (store.size() >= detail::ConfigStore::max_nodes())
        return finish(Status::LimitReached, StopReason::StoreFull, "node store full");
      store.insert(next.words(), p, d);
    }
    ++p;
  }
}

}  // namespace tilt::plan
