// Virtual walls (repair.hpp).
#include "tilt/plan/repair.hpp"

#include <algorithm>
#include <deque>
#include <limits>
#include <numeric>
#include <random>

#include "tilt/analysis/decide.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/outcome_json.hpp"

namespace tilt::plan {
namespace {

using analysis::Verdict;

// Free cells that may become walls, nearest to the analysis witness first (breadth-first
// through free space from the witness cells and regions; ties and unreached cells in grid
// order). The order only decides which minimal set is met first.
std::vector<std::int32_t> candidates_by_witness(const World& w, const analysis::Analysis& a) {
  std::vector<std::int32_t> dist(static_cast<std::size_t>(w.grid_size()), std::numeric_limits<std::int32_t>::max());
  std::deque<std::int32_t> queue;
  const auto seed = [&](std::int32_t c) {
    if (c >= 0 && c < w.grid_size() && w.is_free(c) && dist[static_cast<std::size_t>(c)] != 0) {
      dist[static_cast<std::size_t>(c)] = 0;
      queue.push_back(c);
    }
  };
  for (auto c : a.witness_cells) seed(c);
  for (const auto& region : a.witness_regions)
    for (auto c : region) seed(c);
  if (queue.empty())
    for (auto c : w.particles()) seed(c);
  while (!queue.empty()) {
    const auto c = queue.front();
    queue.pop_front();
    for (auto d : w.directions()) {
      const auto n = w.neighbour(c, d);
      if (n != no_cell && dist[static_cast<std::size_t>(n)] == std::numeric_limits<std::int32_t>::max()) {
        dist[static_cast<std::size_t>(n)] = dist[static_cast<std::size_t>(c)] + 1;
        queue.push_back(n);
      }
    }
  }
  const Bitset occupied = w.initial();
  std::vector<std::int32_t> out;
  for (auto c : w.free_cells())
    if ((w.kind(c) == CellKind::Free || w.is_sensitive(c)) && !occupied.test(static_cast<std::size_t>(c))) out.push_back(c);
  std::stable_sort(out.begin(), out.end(), [&](std::int32_t x, std::int32_t y) {
    return dist[static_cast<std::size_t>(x)] < dist[static_cast<std::size_t>(y)];
  });
  return out;
}

// C(n, k), saturating at the largest uint64.
std::uint64_t choose(std::uint64_t n, std::uint64_t k) {
  if (k > n) return 0;
  std::uint64_t r = 1;
  for (std::uint64_t i = 1; i <= k; ++i) {
    const std::uint64_t top = n - k + i;
    if (r > std::numeric_limits<std::uint64_t>::max() / top) return std::numeric_limits<std::uint64_t>::max();
    r = r * top / i;  // exact: r * top is C(n-k+i, i) * i
  }
  return r;
}

// The next k-subset of 0..n-1 in lexicographic order; false after the last.
bool next_subset(std::vector<std::size_t>& s, std::size_t n) {
  const std::size_t k = s.size();
  for (std::size_t i = k; i-- > 0;)
    if (s[i] < n - k + i) {
      ++s[i];
      for (std::size_t j = i + 1; j < k; ++j) s[j] = s[j - 1] + 1;
      return true;
    }
  return false;
}

std::string walls_word(std::uint64_t n) { return std::to_string(n) + (n == 1 ? " wall" : " walls"); }

// The answer in a sentence.
std::string explanation(const RepairResult& r) {
  constexpr auto all = std::numeric_limits<std::uint32_t>::max();
  switch (r.answer) {
    case Verdict::Collectable:
      if (r.walls.empty()) return "The world is collectable as it is: no wall is needed.";
      return walls_word(r.walls.size()) + " make the world collectable; " +
             (r.minimal ? "no set of fewer does (every one was analysed)."
                        : "they were found among random sets, so fewer may suffice.");
    case Verdict::NotCollectable:
      if (r.none_below == all && r.method.rfind("theory", 0) == 0)
        return "The particles lie in different free-space components (or one has no target to reach); walls only "
               "remove free cells, so no number of them helps.";
      if (r.candidates == 0)
        return "No free cell is free of particles, targets and exits, so there is no place for a wall.";
      if (r.none_below == all)
        return "No set of the " + std::to_string(r.candidates) + " candidate cells makes the world collectable (every one was analysed).";
      return "No set of at most " + walls_word(r.max_walls) + " among the " + std::to_string(r.candidates) +
             " candidate cells makes the world collectable (every one was analysed); more walls were not tried.";
    case Verdict::Unknown:
      break;
  }
  return "Stopped before an answer: every set of fewer than " + walls_word(r.none_below) +
         " was analysed and none works; larger sets were not all decided.";
}

}  // namespace

World with_walls(const World& world, const std::vector<std::int32_t>& walls) {
  std::vector<CellKind> kinds(static_cast<std::size_t>(world.grid_size()));
  for (std::int32_t i = 0; i < world.grid_size(); ++i) kinds[static_cast<std::size_t>(i)] = world.kind(i);
  for (auto c : walls) kinds[static_cast<std::size_t>(c)] = CellKind::Obstacle;
  World out(world.width(), world.height(), world.layers(), std::move(kinds), world.particles());
  out.set_dimensions(world.dimensions());
  out.set_designated(world.designated());
  for (const auto& [k, v] : world.metadata()) out.add_metadata(k, v);
  return out;
}

RepairResult repair(const World& world, const Model& model, const RepairRequest& request, const Budget& budget) {
  if (request.max_walls > 64) throw InputError("--max-walls", 0, 0, "expected at most 64 walls");
  const Budget::Scope scope(budget);
  RepairResult r;
  r.model = model;
  r.sticky = model.sticky && model.large() && !world.targets().empty();
  r.max_walls = request.max_walls;
  Goal goal;
  goal.allow_loss = request.allow_loss;
  goal.ignore_sensitive = request.ignore_sensitive;
  const auto decide = [&](const World& w) { return analysis::decide(w, model, budget, goal); };

  const auto first = decide(world);
  r.original_reason = first.analysis.reason;
  const auto finish = [&](std::vector<std::int32_t> walls) {
    r.answer = Verdict::Collectable;
    r.walls = std::move(walls);
    r.repaired = with_walls(world, r.walls);
    if (!r.walls.empty()) {
      std::string cells;
      for (auto c : r.walls) {
        const Cell at = world.cell(c);
        cells += " " + std::to_string(at.x) + "," + std::to_string(at.y) + (world.dimensions() == 3 ? "," + std::to_string(at.z) : "");
      }
      r.repaired->add_metadata("repair", std::to_string(r.walls.size()) + " walls added by tiltlab repair at" + cells);
    }
    CollectRequest quiet;
    quiet.progress = false;
    quiet.allow_loss = request.allow_loss;
    quiet.ignore_sensitive = request.ignore_sensitive;
    r.plan = collect(*r.repaired, model, quiet, budget);
    if (r.plan->has_plan) r.add_upper_bound(r.plan->plan.size(), "collect");
    r.nodes_expanded += r.plan->nodes_expanded;
    // The Outcome's bounds are the plan's (on the repaired world), as in `collect`.
    r.raise_lower_bound(r.plan->lower_bound, r.plan->lower_bound_method);
  };
  r.sets_decided = 1;
  if (first.analysis.verdict == Verdict::Collectable) {
    r.method = "none needed";
    r.minimal = true;
    finish({});
    r.seconds = budget.elapsed();
    return r;
  }
  if (first.analysis.verdict == Verdict::NotCollectable &&
      (first.analysis.reason == analysis::Reason::Disconnected || first.analysis.reason == analysis::Reason::NoTarget)) {
    // Walls only remove free cells: components can split but never join, and no target
    // appears, so no number of walls makes such a world collectable.
    r.answer = Verdict::NotCollectable;
    r.method = "theory (walls never join free-space components)";
    r.none_below = std::numeric_limits<std::uint32_t>::max();
    r.seconds = budget.elapsed();
    return r;
  }
  r.none_below = first.analysis.verdict == Verdict::NotCollectable ? 1 : 0;
  StopReason undecided_reason = first.stop_reason;  // why the last undecided set was undecided
  if (first.analysis.verdict == Verdict::Unknown) ++r.sets_unknown;

  const auto cand = candidates_by_witness(world, first.analysis);
  r.candidates = cand.size();
  std::mt19937_64 rng(request.seed);
  std::uint64_t exhaustive_sets = 1;  // the empty set, decided above
  bool exhaustive_so_far = true;
  bool stopped = false;
  const std::uint32_t top = static_cast<std::uint32_t>(std::min<std::size_t>(request.max_walls, cand.size()));
  for (std::uint32_t k = 1; k <= top && !stopped; ++k) {
    const std::uint64_t sets = choose(cand.size(), k);
    const bool exhaustive = exhaustive_sets <= request.max_exhaustive_sets && sets <= request.max_exhaustive_sets - exhaustive_sets;
    const auto try_set = [&](const std::vector<std::int32_t>& walls) {
      const auto d = decide(with_walls(world, walls));
      ++r.sets_decided;
      if (d.analysis.verdict == Verdict::Unknown) {
        ++r.sets_unknown;
        undecided_reason = d.stop_reason;
      }
      return d.analysis.verdict;
    };
    bool undecided = false;
    if (exhaustive) {
      exhaustive_sets += sets;
      std::vector<std::size_t> s(k);
      std::iota(s.begin(), s.end(), std::size_t{0});
      do {
        if (budget.expired()) {
          stopped = true;
          break;
        }
        std::vector<std::int32_t> walls;
        for (auto i : s) walls.push_back(cand[i]);
        const auto v = try_set(walls);
        if (v == Verdict::Collectable) {
          r.method = "exhaustive over " + std::to_string(cand.size()) + " candidate cells";
          r.minimal = r.none_below == k;
          std::sort(walls.begin(), walls.end());
          finish(std::move(walls));
          r.seconds = budget.elapsed();
          return r;
        }
        if (v == Verdict::Unknown) undecided = true;
      } while (next_subset(s, cand.size()));
      if (!stopped && !undecided && exhaustive_so_far && r.none_below == k) r.none_below = k + 1;
      else exhaustive_so_far = false;
    } else {
      // Too many sets to try them all: random sets of this size for a share of the time
      // left (all of it at the last size), or request.max_exhaustive_sets of them.
      exhaustive_so_far = false;
      const double share = 1.0 / static_cast<double>(top - k + 1);
      const double until = budget.has_deadline() ? budget.elapsed() + share * budget.seconds_left()
                                                 : std::numeric_limits<double>::infinity();
      for (std::uint64_t tries = 0; tries < request.max_exhaustive_sets; ++tries) {
        if (budget.expired() || budget.elapsed() > until) break;
        std::vector<std::size_t> idx(cand.size());
        std::iota(idx.begin(), idx.end(), std::size_t{0});
        std::vector<std::int32_t> walls;
        for (std::uint32_t j = 0; j < k; ++j) {
          std::uniform_int_distribution<std::size_t> pick(j, idx.size() - 1);
          std::swap(idx[j], idx[pick(rng)]);
          walls.push_back(cand[idx[j]]);
        }
        if (try_set(walls) == Verdict::Collectable) {
          // Minimal all the same when every smaller set was ruled out exhaustively.
          r.minimal = r.none_below == k;
          r.method = "random sets of " + std::to_string(k) + " among " + std::to_string(cand.size()) + " candidate cells" +
                     (r.minimal ? "" : " (not proven minimal)");
          std::sort(walls.begin(), walls.end());
          finish(std::move(walls));
          r.seconds = budget.elapsed();
          return r;
        }
      }
      if (budget.expired()) stopped = true;
    }
  }
  r.seconds = budget.elapsed();
  if (r.none_below > top) {
    // Every set of at most `top` candidates was decided not collectable; with fewer
    // candidates than max_walls that is every set there is.
    r.answer = Verdict::NotCollectable;
    r.method = "exhaustive over " + std::to_string(cand.size()) + " candidate cells";
    if (top < request.max_walls) r.none_below = std::numeric_limits<std::uint32_t>::max();
  } else {
    r.answer = Verdict::Unknown;
    r.method = exhaustive_so_far ? "exhaustive (stopped)" : "random sets";
    r.stop_reason = stopped ? budget.reason_for(StopReason::Time)
                    : r.sets_unknown ? undecided_reason
                                     : StopReason::DiedOut;  // the random sets found none
  }
  return r;
}

nlohmann::json to_json(const RepairResult& r, const World& world) {
  nlohmann::json j;
  model_json(j, r.model, r.sticky);
  j["free_cells"] = world.free_count();
  j["particle_count"] = world.particles().size();
  j["answer"] = analysis::answer_word(r.answer);
  j["verdict"] = std::string(analysis::to_string(r.answer));
  nlohmann::json walls = nlohmann::json::array();
  for (auto c : r.walls) walls.push_back(cell_json(world, c));
  j["walls"] = std::move(walls);
  j["wall_count"] = r.answer == Verdict::Collectable ? nlohmann::json(r.walls.size()) : nlohmann::json(nullptr);
  j["minimal"] = r.minimal;
  j["max_walls"] = r.max_walls;
  j["none_below"] = r.none_below == std::numeric_limits<std::uint32_t>::max() ? nlohmann::json(nullptr)
                                                                              : nlohmann::json(r.none_below);
  j["method"] = r.method;
  j["explanation"] = explanation(r);
  j["original_reason"] = std::string(analysis::to_string(r.original_reason));
  j["candidates"] = r.candidates;
  j["sets_decided"] = r.sets_decided;
  j["sets_unknown"] = r.sets_unknown;
  if (r.plan && r.repaired) {
    const auto p = to_json(*r.plan, *r.repaired);
    j["plan"] = p["plan"];
    j["length"] = p["length"];
    j["verified"] = p["verified"];
    j["optimal"] = p["optimal"];
    j["algorithm"] = p["algorithm"];
  } else {
    j["plan"] = nullptr;
    j["length"] = nullptr;
    j["verified"] = nullptr;
    j["optimal"] = nullptr;
    j["algorithm"] = nullptr;
  }
  outcome_json(j, r);
  return j;
}

}  // namespace tilt::plan
