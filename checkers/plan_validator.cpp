#include "checkers/plan_validator.hpp"

#include <algorithm>
#include <memory>
#include <optional>

#include "checkers/reference_simulator.hpp"

namespace tilt::checkers {

Validation validate(const World& world, const Model& model, const Plan& plan, const Goal& goal) {
  Validation v;
  for (auto d : plan) {
    if (world.dimensions() != 3 && (d == Direction::Front || d == Direction::Back)) {
      v.reason = "plan uses a 3D command in a 2D world";
      return v;
    }
  }
  bool sensitive = false, exits = false;  // checked here from the cell kinds, not the World's masks
  for (std::int32_t i = 0; i < world.grid_size(); ++i) {
    sensitive = sensitive || world.kind(i) == CellKind::Sensitive;
    exits = exits || world.kind(i) == CellKind::Exit;
  }
  // Small particles on one cell move alike from then on. Where no particle's count or
  // identity matters (no exit, so nothing is lost; not a delivery question), the replay
  // restarts every `compact_every` commands from the occupied cells: the same cells, and far
  // fewer particles once the swarm merges (the 203,603-particle leaf took 30 s without).
  constexpr std::size_t compact_every = 32;
  const bool compact = !model.large() && !exits && goal.kind != GoalKind::Deliver;
  std::optional<World> probe;  // the world with the compacted particles
  auto sim = std::make_unique<ReferenceSimulator>(world, model);
  for (std::size_t k = 0; k < plan.size(); ++k) {
    if (compact && k > 0 && k % compact_every == 0) {
      std::vector<std::int32_t> cells;
      for (const auto& c : sim->occupied_cells()) cells.push_back(world.index(c));
      if (!probe) probe = world;
      probe->set_particles(std::move(cells));
      sim = std::make_unique<ReferenceSimulator>(*probe, model);
    }
    sim->apply(plan[k]);
    if (!sensitive || v.sensitive_step) continue;
    for (const auto& c : sim->occupied_cells())
      if (world.kind(world.index(c)) == CellKind::Sensitive) v.sensitive_step = k + 1;
  }
  v.final = sim->occupied_cells();
  v.delivered = sim->delivered();
  v.lost = sim->lost();
  switch (goal.kind) {
    case GoalKind::Collect:
      v.ok = sim->collected();
      if (v.ok && goal.cell && !model.large())
        v.ok = v.final.size() == 1 && world.index(v.final.front()) == *goal.cell;
      if (!v.ok) {
        v.reason = v.final.empty() ? "not collected: every particle was lost"
                                   : "not collected: " + std::to_string(v.final.size()) + " occupied cells remain";
      } else if (v.lost > 0 && v.lost == world.particles().size()) {
        v.ok = false;
        v.reason = "not collected: every particle was lost";
      } else if (goal.allow_loss != any_loss && v.lost > goal.allow_loss) {
        v.ok = false;
        v.reason = std::to_string(v.lost) + " particle" + (v.lost == 1 ? "" : "s") + " lost through exits (allowed: " +
                   std::to_string(goal.allow_loss) + ")";
      }
      break;
    case GoalKind::Deliver: {
      if (!world.designated()) {
        v.reason = "the world names no designated particle";
        break;
      }
      const auto& init = world.particles();
      const auto k = static_cast<std::size_t>(std::lower_bound(init.begin(), init.end(), *world.designated()) - init.begin());
      const auto& p = sim->particles()[k];
      v.ok = p.delivered || world.is_target(world.index(p.cell));
      if (!v.ok) v.reason = "the designated particle is not on a target cell";
      break;
    }
    case GoalKind::Occupy:
      v.ok = goal.cell && std::any_of(v.final.begin(), v.final.end(), [&](const Cell& c) { return world.index(c) == *goal.cell; });
      if (!v.ok) v.reason = "no particle on the goal cell";
      break;
    case GoalKind::Reach: {
      std::vector<Cell> want;
      if (goal.configuration) goal.configuration->for_each([&](std::size_t i) { want.push_back(world.cell(static_cast<std::int32_t>(i))); });
      std::sort(want.begin(), want.end());
      v.ok = goal.configuration && want == v.final;
      if (!v.ok) v.reason = "final configuration differs from the goal configuration";
      break;
    }
  }
  if (v.ok && v.sensitive_step && !goal.ignore_sensitive) {
    v.ok = false;
    v.reason = "a particle rests on a sensitive cell after command " + std::to_string(*v.sensitive_step);
  }
  return v;
}

}  // namespace tilt::checkers
