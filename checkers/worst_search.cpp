#include "checkers/worst_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "checkers/plan_validator.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/generate/rng.hpp"
#include "tilt/plan/exact_search.hpp"

namespace tilt::checkers {

std::string_view to_string(WorstObjective o) {
  switch (o) {
    case WorstObjective::CollectAbSwarm: return "collect_ab";
    case WorstObjective::CollectAbPair: return "collect_ab_pair";
    case WorstObjective::BestHeuristic: return "best_heuristic";
    case WorstObjective::Exact: return "exact";
  }
  return "collect_ab";
}

std::optional<WorstObjective> parse_worst_objective(std::string_view s) {
  for (auto o : {WorstObjective::CollectAbSwarm, WorstObjective::CollectAbPair, WorstObjective::BestHeuristic,
                 WorstObjective::Exact})
    if (s == to_string(o)) return o;
  return std::nullopt;
}

std::optional<std::uint64_t> worst_objective_value(const World& world, const WorstOptions& o, bool* optimal) {
  const Model model{MoveKind::Discrete, ParticleSize::Small, false};
  const Engine engine(world, model);
  const Bitset start = engine.start();
  const Goal goal{GoalKind::Collect, std::nullopt, std::nullopt};
  if (optimal) *optimal = true;
  auto run_ab = [&](plan::PairStrategy s) -> std::optional<plan::CollectAbResult> {
    auto r = plan::collect_ab(engine, start, s, o.seed, o.limits);
    if (r.status != plan::Status::Found) return std::nullopt;
    if (!validate(world, model, r.plan, goal).ok) return std::nullopt;
    return r;
  };
  switch (o.objective) {
    case WorstObjective::CollectAbSwarm: {
      const auto r = run_ab(o.strategy);
      if (!r) return std::nullopt;
      return r->plan.size();
    }
    case WorstObjective::CollectAbPair: {
      const auto r = run_ab(o.strategy);
      if (!r) return std::nullopt;
      return r->max_pair_commands;
    }
    case WorstObjective::BestHeuristic: {
      std::optional<std::uint64_t> best;
      for (auto s : plan::all_pair_strategies) {
        const auto r = run_ab(s);
        if (r && (!best || r->plan.size() < *best)) best = r->plan.size();
      }
      return best;
    }
    case WorstObjective::Exact: {
      const auto r = plan::exact_search(engine, start, o.limits);
      if (r.status != plan::Status::Found || !r.has_plan) return std::nullopt;
      if (!validate(world, model, r.plan, goal).ok) return std::nullopt;
      if (optimal) *optimal = r.optimal;
      if (!r.optimal) return std::nullopt;
      return r.plan.size();
    }
  }
  return std::nullopt;
}

namespace {

// The W x H grid with `free` cells; every free cell holds a particle.
World make_world(int w, int h, const std::vector<char>& free) {
  std::vector<CellKind> kinds(free.size());
  for (std::size_t i = 0; i < free.size(); ++i) kinds[i] = free[i] ? CellKind::Free : CellKind::Obstacle;
  return World(w, h, 1, std::move(kinds));
}

// Number of free cells reachable from the first free cell, and the free count.
bool connected(int w, int h, const std::vector<char>& free) {
  const auto first = std::find(free.begin(), free.end(), 1);
  if (first == free.end()) return false;
  std::vector<char> seen(free.size(), 0);
  std::vector<int> stack{static_cast<int>(first - free.begin())};
  seen[static_cast<std::size_t>(stack[0])] = 1;
  std::size_t reached = 0;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    ++reached;
    const int x = i % w, y = i / w;
    const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
    for (int k = 0; k < 4; ++k) {
      if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
      const auto j = static_cast<std::size_t>(nx[k] + w * ny[k]);
      if (free[j] && !seen[j]) seen[j] = 1, stack.push_back(static_cast<int>(j));
    }
  }
  return reached == static_cast<std::size_t>(std::count(free.begin(), free.end(), 1));
}

}  // namespace

WorstResult worst_search(const WorstOptions& o) {
  if (o.width < 1 || o.height < 1) throw std::invalid_argument("worst-case search needs a positive box");
  const int w = o.width, h = o.height;
  const auto cells = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  generate::Rng rng(o.seed);
  // random start: obstacles at the given density, then the largest component
  std::vector<char> free(cells, 1);
  for (auto& c : free) c = rng.chance(o.start_density) ? 0 : 1;
  if (std::count(free.begin(), free.end(), 1) == 0) free[0] = 1;
  {
    // keep the component of the first free cell that is largest: flood each
    std::vector<int> comp(cells, -1);
    std::vector<std::size_t> sizes;
    for (std::size_t s = 0; s < cells; ++s) {
      if (!free[s] || comp[s] >= 0) continue;
      const int c = static_cast<int>(sizes.size());
      sizes.push_back(0);
      std::vector<std::size_t> stack{s};
      comp[s] = c;
      while (!stack.empty()) {
        const auto i = stack.back();
        stack.pop_back();
        ++sizes.back();
        const int x = static_cast<int>(i) % w, y = static_cast<int>(i) / w;
        const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
          const auto j = static_cast<std::size_t>(nx[k] + w * ny[k]);
          if (free[j] && comp[j] < 0) comp[j] = c, stack.push_back(j);
        }
      }
    }
    const int best = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
    for (std::size_t i = 0; i < cells; ++i) free[i] = comp[i] == best;
  }
  const double n = static_cast<double>(cells);
  const double norm = std::pow(n, o.exponent);
  auto value = [&](const std::vector<char>& f, int& evaluations) -> std::optional<std::uint64_t> {
    ++evaluations;
    return worst_objective_value(make_world(w, h, f), o);
  };
  WorstResult result(make_world(w, h, free));
  auto current_value = value(free, result.evaluations);
  std::uint64_t current = current_value.value_or(0);
  std::vector<char> best_free = free;
  std::uint64_t best = current;
  result.trace.push_back(best);
  for (int it = 0; it < o.iterations; ++it) {
    const auto i = static_cast<std::size_t>(rng.below(cells));
    std::vector<char> next = free;
    next[i] = !next[i];
    if (std::count(next.begin(), next.end(), 1) < 2 || !connected(w, h, next)) continue;
    const auto v = value(next, result.evaluations);
    if (!v) continue;
    // simulated annealing on the relative change; temperature falls linearly to 0
    const double temperature = 0.05 * (1.0 - static_cast<double>(it) / o.iterations);
    const double delta = (static_cast<double>(*v) - static_cast<double>(current)) / std::max<double>(1, current);
    if (delta >= 0 || (temperature > 0 && rng.uniform() < std::exp(delta / temperature))) {
      free.swap(next);
      current = *v;
      if (current > best) {
        best = current;
        best_free = free;
        ++result.improvements;
        result.trace.push_back(best);
      }
    }
  }
  result.world = make_world(w, h, best_free);
  bool optimal = true;
  const auto final_value = worst_objective_value(result.world, o, &optimal);
  result.valid = final_value.has_value() && *final_value == best;
  result.optimal = o.objective != WorstObjective::Exact || optimal;
  result.commands = best;
  result.score = static_cast<double>(best) / norm;
  result.free_cells = result.world.free_count();
  result.world.add_metadata("worst_objective", std::string(to_string(o.objective)));
  if (o.objective == WorstObjective::CollectAbSwarm || o.objective == WorstObjective::CollectAbPair)
    result.world.add_metadata("worst_strategy", std::string(plan::to_string(o.strategy)));
  result.world.add_metadata("worst_commands", std::to_string(best));
  result.world.add_metadata("worst_seed", std::to_string(o.seed));
  result.world.add_metadata("worst_iterations", std::to_string(o.iterations));
  return result;
}

}  // namespace tilt::checkers
