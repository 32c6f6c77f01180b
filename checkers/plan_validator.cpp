#include "checkers/plan_validator.hpp"

#include <algorithm>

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
  ReferenceSimulator sim(world, model);
  sim.apply(plan);
  v.final = sim.occupied_cells();
  v.delivered = sim.delivered();
  switch (goal.kind) {
    case GoalKind::Collect:
      v.ok = sim.collected();
      if (v.ok && goal.cell && !model.large())
        v.ok = v.final.size() == 1 && world.index(v.final.front()) == *goal.cell;
      if (!v.ok) v.reason = "not collected: " + std::to_string(v.final.size()) + " occupied cells remain";
      break;
    case GoalKind::Deliver: {
      if (!world.designated()) {
        v.reason = "the world names no designated particle";
        break;
      }
      const auto& init = world.particles();
      const auto k = static_cast<std::size_t>(std::lower_bound(init.begin(), init.end(), *world.designated()) - init.begin());
      const auto& p = sim.particles()[k];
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
  return v;
}

}  // namespace tilt::checkers
