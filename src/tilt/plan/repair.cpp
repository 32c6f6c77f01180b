// Virtual walls by exhaustive search over wall sets of increasing size (repair.hpp).
#include "tilt/plan/repair.hpp"

#include <algorithm>

#include "tilt/analysis/decide.hpp"
#include "tilt/plan/collect.hpp"

namespace tilt::plan {

World with_walls(const World& world, const std::vector<std::int32_t>& walls) {
  std::vector<CellKind> kinds(static_cast<std::size_t>(world.grid_size()));
  for (std::int32_t i = 0; i < world.grid_size(); ++i) kinds[static_cast<std::size_t>(i)] = world.kind(i);
  for (auto c : walls) kinds[static_cast<std::size_t>(c)] = CellKind::Obstacle;
  World out(world.width(), world.height(), world.layers(), std::move(kinds), world.particles());
  out.set_dimensions(world.dimensions());
  for (const auto& [k, v] : world.metadata()) out.add_metadata(k, v);
  out.set_designated(world.designated());
  return out;
}

RepairResult repair(const World& world, const Model& model, const RepairRequest& request, const Budget& budget) {
  const Budget::Scope scope(budget);
  RepairResult r;
  std::vector<std::int32_t> cand;
  for (auto c : world.free_cells())
    if (!world.is_exit(c) && !world.is_target(c) && !std::binary_search(world.particles().begin(), world.particles().end(), c))
      cand.push_back(c);
  r.candidates = cand.size();
  bool undecided = false;  // some smaller set was not decided: a later find is not proven minimal
  for (std::size_t k = 0; k <= std::min(request.max_walls, cand.size()); ++k) {
    // Every k-subset of the candidates, as increasing index vectors.
    std::vector<std::size_t> pick(k);
    for (std::size_t i = 0; i < k; ++i) pick[i] = i;
    while (true) {
      if (r.sets_checked >= request.max_sets || budget.expired()) {
        r.status = RepairResult::Status::Unknown;
        r.explanation = "a limit stopped the search after " + std::to_string(r.sets_checked) + " wall sets (sets of " +
                        std::to_string(k) + " walls were being tried)";
        return r;
      }
      std::vector<std::int32_t> walls;
      for (auto i : pick) walls.push_back(cand[i]);
      World w = with_walls(world, walls);
      ++r.sets_checked;
      const auto d = analysis::decide(w, model, Budget(budget.limits()), request.goal);
      if (d.analysis.verdict == analysis::Verdict::Unknown) undecided = true;
      if (d.analysis.verdict == analysis::Verdict::Collectable) {
        CollectRequest q;
        q.progress = false;
        q.allow_loss = request.goal.allow_loss;
        q.ignore_sensitive = request.goal.ignore_sensitive;
        const auto c = collect(w, model, q, Budget(budget.limits()));
        if (c.has_plan) {
          r.status = RepairResult::Status::Found;
          r.walls = walls;
          r.plan = c.plan;
          r.repaired = std::move(w);
          r.minimal = !undecided;
          r.explanation = std::to_string(k) + " wall" + (k == 1 ? "" : "s") + " make the world collectable" +
                          (r.minimal ? " (minimal: every smaller wall set was decided not collectable)"
                                     : " (not proven minimal: a smaller wall set was left undecided by a limit)");
          return r;
        }
        undecided = true;  // collectable, but the planner hit a limit
      }
      // Next k-subset in lexicographic order.
      std::size_t i = k;
      while (i > 0 && pick[i - 1] == cand.size() - k + i - 1) --i;
      if (i == 0) break;
      ++pick[i - 1];
      for (std::size_t j = i; j < k; ++j) pick[j] = pick[j - 1] + 1;
    }
  }
  r.status = undecided ? RepairResult::Status::Unknown : RepairResult::Status::Impossible;
  r.explanation = undecided ? "no wall set of at most " + std::to_string(request.max_walls) +
                                  " cells was found collectable, but some were left undecided by a limit"
                            : "no set of at most " + std::to_string(request.max_walls) + " walls among the " +
                                  std::to_string(cand.size()) + " candidate cells makes the world collectable";
  return r;
}

}  // namespace tilt::plan
