#include "tilt/plan/sticky_target.hpp"

#include <stdexcept>
#include <string>

#include "tilt/plan/free_space.hpp"

namespace tilt::plan {

PlanResult collect_sticky(const Engine& engine, const Bitset& start, const Limits& limits) {
  StickyBound bound;
  return collect_sticky(engine, start, limits, bound);
}

PlanResult collect_sticky(const Engine& engine, const Bitset& start, const Limits& limits, StickyBound& bound) {
  const Deadline deadline(limits.max_seconds);
  const World& world = engine.world();
  PlanResult result;
  result.algorithm = "sticky";
  result.strategy = "nearest_first";
  const auto finish = [&](Status s, StopReason why, std::string note) -> PlanResult {
    result.status = s;
    result.stop_reason = why;
    result.note = std::move(note);
    result.seconds = deadline.elapsed();
    if (s != Status::Found) {
      result.plan.clear();
      result.has_plan = false;
    }
    return std::move(result);
  };
  if (!engine.model().large() || engine.model().maximal() || world.targets().empty())
    return finish(Status::LimitReached, StopReason::DiedOut, "Theorem 4 needs large particles, discrete moves and a target region");
  if (!engine.sticky()) return finish(Status::LimitReached, StopReason::DiedOut, "Theorem 4 needs a sticky target");

  const auto dist = free_space_distances(world, world.targets());
  std::int32_t max_dist = 0;
  for (auto c : world.free_cells()) max_dist = std::max(max_dist, dist[static_cast<std::size_t>(c)]);
  Bitset config = start;
  config.and_not(world.target_mask());  // start() already delivers those; be safe for any start
  bound.particles = config.count();
  bound.distance = static_cast<std::uint64_t>(max_dist);
  bool stranded = false;
  config.for_each([&](std::size_t i) { stranded |= dist[i] == unreachable; });
  if (stranded) return finish(Status::Infeasible, StopReason::None, "a particle cannot reach any target cell");
  // Lower bound: the farthest particle needs its distance (it moves at most one cell per command).
  std::int32_t farthest = 0;
  config.for_each([&](std::size_t i) { farthest = std::max(farthest, dist[i]); });
  result.lower_bound = static_cast<std::uint64_t>(farthest);

  const auto dirs = world.directions();
  while (config.any()) {
    if (deadline.expired()) return finish(Status::LimitReached, StopReason::Time, "time limit reached");
    if (limits.max_nodes && result.nodes_expanded >= limits.max_nodes)
      return finish(Status::LimitReached, StopReason::Nodes, "node limit reached");
    ++result.nodes_expanded;
    // The particle nearest to the target (lowest grid index among ties).
    std::int32_t p = no_cell;
    config.for_each([&](std::size_t i) {
      if (p == no_cell || dist[i] < dist[static_cast<std::size_t>(p)]) p = static_cast<std::int32_t>(i);
    });
    const auto steps = dist[static_cast<std::size_t>(p)];
    bool delivered = false;
    for (std::int32_t s = 0; s < steps && !delivered; ++s) {
      Direction go = dirs[0];
      bool found = false;
      for (auto d : dirs) {
        const auto j = world.neighbour(p, d);
        if (j != no_cell && dist[static_cast<std::size_t>(j)] == dist[static_cast<std::size_t>(p)] - 1) {
          go = d;
          found = true;
          break;
        }
      }
      if (!found) throw std::logic_error("collect_sticky: no shortest-path step from a reachable cell");
      const Bitset before = config;
      engine.apply(config, go);
      const auto next = engine.track(before, p, go);
      result.plan.push_back(go);
      if (next == no_cell) {
        delivered = true;  // entered a target cell (the last step, or earlier on a path crossing targets)
      } else if (dist[static_cast<std::size_t>(next)] != dist[static_cast<std::size_t>(p)] - 1) {
        throw std::logic_error("collect_sticky: the nearest particle was blocked (Theorem 4 invariant broken)");
      } else {
        p = next;
      }
    }
    if (!delivered) throw std::logic_error("collect_sticky: particle not delivered after its shortest path");
    if (limits.max_horizon && result.plan.size() > limits.max_horizon)
      return finish(Status::LimitReached, StopReason::Horizon, "plan length limit (max_horizon) reached");
  }
  bound.commands = result.plan.size();
  if (bound.commands > bound.particles * bound.distance)
    throw std::logic_error("collect_sticky: Theorem 4 bound m*D exceeded: " + std::to_string(bound.commands) +
                           " > " + std::to_string(bound.particles) + "*" + std::to_string(bound.distance));
  result.has_plan = true;
  result.note = "Theorem 4 bound checked: " + std::to_string(bound.commands) + " <= m*D = " +
                std::to_string(bound.particles) + "*" + std::to_string(bound.distance);
  return finish(Status::Found, StopReason::None, result.note);
}

}  // namespace tilt::plan
