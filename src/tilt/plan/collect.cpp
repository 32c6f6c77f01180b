// The collection question's front door (collect.hpp): request checks, the `auto` policy,
// fall-backs, one budget divided in Budget::stage, the lower bound at hand, validation.
#include "tilt/core/cell_text.hpp"
#include "tilt/plan/collect.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "checkers/plan_validator.hpp"
#include "tilt/analysis/constrained_search.hpp"
#include "tilt/analysis/pair_graph.hpp"
#include "tilt/core/components.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/plan/anytime.hpp"
#include "tilt/plan/beam.hpp"
#include "tilt/plan/bfs.hpp"
#include "tilt/plan/collect_ab.hpp"
#include "tilt/plan/constrained_heuristics.hpp"
#include "tilt/plan/exact_search.hpp"
#include "tilt/plan/greedy.hpp"
#include "tilt/plan/scale_planner.hpp"

namespace tilt::plan {

namespace {

constexpr std::array<std::pair<Algorithm, std::string_view>, 8> algorithm_table{{
    {Algorithm::Auto, "auto"},
    {Algorithm::Bfs, "bfs"},
    {Algorithm::Exact, "exact"},
    {Algorithm::CollectAb, "collect_ab"},
    {Algorithm::Greedy, "greedy"},
    {Algorithm::Beam, "beam"},
    {Algorithm::Sticky, "sticky"},
    {Algorithm::Scale, "scale"},
}};

// Worlds up to this many free cells get the pair-merge lower bound even when the chosen
// planner builds no pair graph itself (the table is n² bytes: 16 MB here).
constexpr std::int32_t pair_bound_cells = 4000;

// Heuristics run without the horizon: the front door drops a plan longer than it afterwards
// (apply_horizon), so "no plan within the horizon" is said the same way for every planner.
Limits without_horizon(Limits l) {
  l.max_horizon = 0;
  return l;
}

// Everything one request needs while it runs.
struct Run {
  const World& world;
  const Model& model;
  const CollectRequest& request;
  const Budget& budget;
  const Engine engine;
  const Bitset start;
  const bool small;
  const bool sticky_ok;  // large particles, sticky targets present, discrete moves
  const Goal goal;       // what the validator checks: the cell, losses, sensitive cells
  const bool constrained;  // exits, or sensitive cells not ignored
  const analysis::GoalGuard guard;  // the goal's command filter for the heuristics

  static Goal goal_of(const CollectRequest& r) {
    Goal g;
    g.cell = r.cell;
    g.allow_loss = r.allow_loss;
    g.ignore_sensitive = r.ignore_sensitive;
    return g;
  }

  Run(const World& w, const Model& m, const CollectRequest& r, const Budget& b)
      : world(w), model(m), request(r), budget(b), engine(w, m), start(engine.start()), small(!m.large()),
        sticky_ok(engine.sticky() && !m.maximal()), goal(goal_of(r)), constrained(analysis::constrained(w, goal)),
        guard(engine, goal) {}

  // Exits and sensitive cells: the constrained breadth-first search, optimal under them.
  PlanResult constrained_search(const Limits& limits) const {
    const Deadline clock(0);
    const auto c = analysis::constrained_collect(engine, goal, limits);
    PlanResult r;
    r.algorithm = request.algorithm == Algorithm::Bfs ? "bfs" : "exact";
    r.strategy = "constrained";
    using S = analysis::ConstrainedResult::Status;
    const Status s = c.status == S::Found ? Status::Found : c.status == S::Infeasible ? Status::Infeasible : Status::LimitReached;
    if (c.status == S::Found) {
      r.plan = c.plan;
      r.has_plan = true;
      r.optimal = true;
    }
    r.nodes_expanded = c.nodes;
    r.peak_memory_mb = (c.memory_bytes + (1u << 20) - 1) >> 20;
    r.conclude(s, c.stop_reason, c.explanation, clock.elapsed());
    r.raise_lower_bound(c.lower_bound, "constrained_bfs");
    return r;
  }

  PlanResult exact(const Limits& limits, std::optional<Plan> incumbent) const {
    ExactOptions eo;
    eo.cell = request.cell;
    eo.incumbent = std::move(incumbent);
    eo.threads = request.threads;
    Progress progress("exact", request.progress ? Progress::Mode::Auto : Progress::Mode::Never);
    eo.progress = &progress;
    return exact_search(engine, start, limits, eo);
  }

  // The fast heuristic for small particles: the narrow backward beam, post-optimised.
  PlanResult greedy_backward(const Limits& limits) const {
    BeamOptions bo;
    bo.width = request.width ? request.width : greedy_width(world);
    bo.fast = true;
    bo.cell = request.cell;
    Progress progress("greedy", request.progress ? Progress::Mode::Auto : Progress::Mode::Never);
    bo.progress = &progress;
    auto r = beam_collect_shortened(engine, start, without_horizon(limits), bo);
    r.algorithm = "greedy";
    r.strategy = "backward";
    return r;
  }

  // The thorough planner: anytime, seeded by the greedy plan, improving until its budget
  // ends (thorough_default_seconds without a time limit; anytime.hpp).
  PlanResult beam(const Limits& limits) const {
    ThoroughOptions to;
    to.width = request.width;
    to.cell = request.cell;
    to.stop = budget.stop_flag();
    Progress progress("beam", request.progress ? Progress::Mode::Auto : Progress::Mode::Never);
    to.progress = &progress;
    auto r = thorough_collect(engine, start, without_horizon(limits), to);
    r.algorithm = "beam";
    return r;
  }

  // Eppstein's or the rate greedy over the pair graph; the graph's merge distances also
  // give the pair lower bound.
  PlanResult pair_greedy(const Limits& limits, GreedyRule rule) const {
    const Deadline clock(0);
    const auto pg = analysis::build_pair_graph(world, model.move, limits);
    if (!pg) {
      PlanResult r;
      r.algorithm = "greedy";
      r.strategy = std::string(to_string(rule));
      r.conclude(Status::LimitReached, budget.reason_for(StopReason::Memory), "a limit stopped the pair graph construction",
                 clock.elapsed());
      return r;
    }
    const double graph_seconds = clock.elapsed();
    Limits rest = limits;
    if (limits.max_seconds > 0) rest.max_seconds = std::max(0.01, limits.max_seconds - graph_seconds);
    GreedyOptions go;
    go.rule = rule;
    auto r = greedy_collect(engine, start, *pg, without_horizon(rest), go);
    r.remark("pair graph built in " + format_seconds(graph_seconds) + " s");
    r.seconds = clock.elapsed();
    raise_pair_bound(r, *pg);
    return r;
  }

  // The largest merge distance over pairs of particles: every collecting plan merges each
  // pair, so it is at least that long (a pair that can never merge proves infeasibility,
  // which the planners find themselves).
  void raise_pair_bound(Outcome& r, const analysis::PairGraph& pg) const {
    if (request.cell) return;  // a given cell asks for more than merging; the bound still holds but keep it simple
    std::vector<std::int32_t> cells;
    start.for_each([&](std::size_t i) { cells.push_back(static_cast<std::int32_t>(i)); });
    std::int32_t best = 0;
    for (std::size_t a = 0; a < cells.size(); ++a)
      for (std::size_t b = a + 1; b < cells.size(); ++b) best = std::max(best, pg.distance(cells[a], cells[b]));
    r.raise_lower_bound(static_cast<std::uint64_t>(best), "pair_merge_distance");
  }

  // Bounds that cost no more than the particles themselves. Discrete moves: a command moves
  // each particle by at most one cell along its axis, so it changes the offset of two
  // particles along that axis by at most one; a plan that merges every pair therefore holds
  // at least (max - min) commands of each axis over the particles' coordinates.
  void raise_cheap_bounds(Outcome& r) const {
    if (!small || model.maximal() || constrained) return;  // losses can stand in for merges
    std::int32_t lo[3] = {std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::max(),
                          std::numeric_limits<std::int32_t>::max()};
    std::int32_t hi[3] = {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::min(),
                          std::numeric_limits<std::int32_t>::min()};
    bool any = false;
    auto take = [&](const Cell& c) {
      const std::int32_t v[3] = {c.x, c.y, c.z};
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
      any = true;
    };
    start.for_each([&](std::size_t i) { take(world.cell(static_cast<std::int32_t>(i))); });
    // Collecting on a given cell: that cell is one more point every particle must reach.
    if (request.cell) take(world.cell(*request.cell));
    if (!any) return;
    const std::uint64_t b = static_cast<std::uint64_t>(hi[0] - lo[0]) + static_cast<std::uint64_t>(hi[1] - lo[1]) +
                            static_cast<std::uint64_t>(hi[2] - lo[2]);
    r.raise_lower_bound(b, "axis_spread");
  }

  // The pair bound for planners that build no pair graph, when the table is small.
  void raise_pair_bound_if_cheap(PlanResult& r) const {
    if (constrained) return;
    if (!small || request.cell || world.free_count() > pair_bound_cells || budget.expired()) return;
    if (r.lower_bound_method == "pair_merge_distance" || r.optimal) return;
    const Deadline clock(0);
    const auto pg = analysis::build_pair_graph(world, model.move, budget.stage(0.5));
    if (pg) raise_pair_bound(r, *pg);
    r.seconds += clock.elapsed();
  }
};

void check_request(const Run& run) {
  const auto& q = run.request;
  const Algorithm a = q.algorithm;
  if (!q.strategy.empty()) {
    if (a == Algorithm::CollectAb) {
      if (!parse_pair_strategy(q.strategy))
        throw InputError("--strategy", 0, 0, "unknown pair choice '" + q.strategy +
                                                 "' (expected closest, furthest, connect_to_first, random or first_to_last)");
    } else if (a == Algorithm::Greedy) {
      if (q.strategy != "backward" && q.strategy != "eppstein" && q.strategy != "rate")
        throw InputError("--strategy", 0, 0, "unknown greedy strategy '" + q.strategy + "' (expected backward, eppstein or rate)");
    } else {
      throw InputError("--strategy", 0, 0, "--strategy applies to --algorithm collect_ab and greedy");
    }
  }
  if (q.cell && !run.small) throw InputError("--cell", 0, 0, "--cell applies to small particles");
  if (q.evaluate_slip && !(*q.evaluate_slip >= 0 && *q.evaluate_slip <= 1))
    throw InputError("--evaluate-slip", 0, 0, "the slip probability must lie in 0..1");
  if (q.evaluate_slip && q.slip_trials == 0) throw InputError("--trials", 0, 0, "at least one trial");
  if (q.allow_loss && run.world.exits().empty()) throw InputError("--allow-loss", 0, 0, "the world has no exit cells");
  if (run.constrained && (a == Algorithm::Sticky || a == Algorithm::Scale))
    throw InputError("--algorithm", 0, 0, std::string(to_string(a)) +
                                              " does not model exits or sensitive cells; use exact, bfs, auto, greedy, beam or "
                                              "collect_ab (or --ignore-sensitive in a world without exits)");
  if (run.constrained && a == Algorithm::Greedy && !q.strategy.empty() && q.strategy != "eppstein")
    throw InputError("--strategy", 0, 0, "under exits or sensitive cells greedy merges pairs (eppstein); --strategy " +
                                             q.strategy + " does not model them");
  if (a == Algorithm::CollectAb && !run.small)
    throw InputError("--algorithm", 0, 0, "collect_ab (Alg. 2) is defined for small particles");
  if (a == Algorithm::Sticky && !run.sticky_ok)
    throw InputError("--algorithm", 0, 0, "sticky (Theorem 4) needs --particles large, --model discrete and target cells in the world");
  if (a == Algorithm::Scale && (!run.small || run.model.maximal()))
    throw InputError("--algorithm", 0, 0, "scale handles small particles with discrete moves");
  if (q.cell && (a == Algorithm::CollectAb || a == Algorithm::Bfs || a == Algorithm::Scale))
    throw InputError("--cell", 0, 0, "--cell applies to --algorithm exact, greedy, beam and auto");
  if (q.cell && a == Algorithm::Greedy && (q.strategy == "eppstein" || q.strategy == "rate"))
    throw InputError("--cell", 0, 0, "--cell is not supported by the pair-graph greedy; use --strategy backward");
}

// Fills in why a run stopped when the search said only that a limit did: the exact solvers
// (their stops are the exact branch's to change); greedy, beam, scale and thorough say why.
void settle_stop_reason(PlanResult& r, const Budget& budget, const Limits& stage) {
  if (r.status != Status::LimitReached || r.stop_reason != StopReason::None) return;
  StopReason why = StopReason::DiedOut;
  if (stage.max_nodes && r.nodes_expanded >= stage.max_nodes) why = StopReason::Nodes;
  else if (stage.max_memory_mb && r.peak_memory_mb * 10 >= stage.max_memory_mb * 9) why = StopReason::Memory;
  else if (stage.max_seconds > 0 && r.seconds >= stage.max_seconds * 0.95) why = StopReason::Time;
  else if (stage.max_horizon && r.has_plan && r.plan.size() > stage.max_horizon) why = StopReason::Horizon;
  r.stop_reason = budget.reason_for(why);
}

// One stage: the planner run under `stage` limits, its upper bound recorded by name.
PlanResult staged(PlanResult r, const Budget& budget, const Limits& stage) {
  settle_stop_reason(r, budget, stage);
  if (r.lower_bound && r.lower_bound_method.empty()) r.lower_bound_method = r.algorithm;
  if (r.has_plan) r.add_upper_bound(r.plan.size(), r.algorithm);
  return r;
}

// Keeps the bounds an earlier stage found in the result of a later one.
void carry_bounds(PlanResult& into, const PlanResult& from) {
  for (const auto& u : from.upper_bounds) into.add_upper_bound(u.length, u.algorithm);
  into.raise_lower_bound(from.lower_bound, from.lower_bound_method.empty() ? from.algorithm : from.lower_bound_method);
  into.peak_memory_mb = std::max(into.peak_memory_mb, from.peak_memory_mb);
  into.seconds += from.seconds;
}

PlanResult run_small_greedy(const Run& run, std::string& note) {
  const auto& q = run.request;
  if (q.strategy == "eppstein" || q.strategy == "rate") {
    const Limits l = run.budget.stage();
    return staged(run.pair_greedy(l, q.strategy == "eppstein" ? GreedyRule::Eppstein : GreedyRule::Rate), run.budget, l);
  }
  const Limits l = run.budget.stage();
  PlanResult r = staged(run.greedy_backward(l), run.budget, l);
  // The backward search can die out (maximal moves, or every restart gathering fewer than
  // two cells). Discrete moves on a world too large for a pair table: the scale planner's
  // merge and CollectAB steps, linear in the world, which always end with a plan here
  // (dispatch checked that the particles share one component; Theorem 1). Otherwise pair
  // merging, which also decides collectability.
  const bool died = !r.has_plan && r.status == Status::LimitReached && r.stop_reason == StopReason::DiedOut && !q.cell &&
                    q.strategy.empty() && !run.budget.expired();
  if (died && !run.model.maximal() && run.world.free_count() > pair_bound_cells) {
    note = "the backward search died out; fell back to the scale planner's merge and CollectAB steps";
    const Limits rest = run.budget.stage();
    ScaleOptions so;
    so.endgame_width = 0;
    PlanResult e = staged(scale_collect(run.engine, run.start, without_horizon(rest), so), run.budget, rest);
    carry_bounds(e, r);
    e.nodes_expanded += r.nodes_expanded;
    r = std::move(e);
  } else if (died) {
    note = "the backward search died out; fell back to Eppstein's greedy";
    const Limits rest = run.budget.stage();
    PlanResult e = staged(run.pair_greedy(rest, GreedyRule::Eppstein), run.budget, rest);
    carry_bounds(e, r);
    e.nodes_expanded += r.nodes_expanded;
    r = std::move(e);
  }
  return r;
}

// The theory before any search, in linear time however large the world (analyze's
// `disconnected` and `no_target`): particles in two components of the free space never
// meet, a particle never reaches a cell of another component, and a sticky target's
// particles need a target in their own component. Why the goal is out of reach, if it is.
std::optional<std::string> separated(const Run& run) {
  const World& w = run.world;
  const auto& particles = w.particles();
  if (run.constrained || particles.empty()) return std::nullopt;
  const Components comp = free_components(w);
  if (comp.count() == 1) return std::nullopt;
  if (run.engine.sticky()) {
    std::vector<bool> has_target(static_cast<std::size_t>(comp.count()), false);
    for (auto t : w.targets()) has_target[static_cast<std::size_t>(comp.of(w, t))] = true;
    for (auto p : particles)
      if (!has_target[static_cast<std::size_t>(comp.of(w, p))])
        return "the particle at " + cell_text(w, p) + " lies in a free-space component without a target cell";
    return std::nullopt;
  }
  const std::int32_t first = particles.front();
  if (run.request.cell && comp.of(w, *run.request.cell) != comp.of(w, first))
    return "the particle at " + cell_text(w, first) + " and the cell " + cell_text(w, *run.request.cell) +
           " lie in different components of the free space";
  for (auto p : particles)
    if (comp.of(w, p) != comp.of(w, first))
      return "the particles at " + cell_text(w, first) + " and " + cell_text(w, p) +
             " lie in different components of the free space (" + std::to_string(comp.count()) +
             " components), so they can never meet";
  return std::nullopt;
}

PlanResult dispatch(const Run& run, CollectResult& out, std::string& note) {
  const auto& q = run.request;
  const Budget& budget = run.budget;
  if (const auto why = separated(run)) {
    PlanResult r;
    r.algorithm = "components";
    r.conclude(Status::Infeasible, *why, 0);
    return r;
  }
  if (run.constrained) {
    const Limits l = budget.stage();
    if (run.small && q.algorithm == Algorithm::Greedy) {
      note = "exits or sensitive cells: Eppstein's pair merging under the constraints";
      return staged(constrained_greedy(run.guard, without_horizon(l)), budget, l);
    }
    if (run.small && q.algorithm == Algorithm::Beam) {
      note = "exits or sensitive cells: forward beam under the constraints, seeded by the greedy";
      return staged(constrained_beam(run.guard, without_horizon(l), q.width), budget, l);
    }
    if (q.algorithm == Algorithm::CollectAb) {
      const auto s = q.strategy.empty() ? PairStrategy::ConnectToFirst : *parse_pair_strategy(q.strategy);
      auto ab = collect_ab(run.engine, run.start, s, q.seed, without_horizon(l), &run.guard);
      out.pairs = ab.pairs.size();
      out.max_pair_commands = ab.max_pair_commands;
      out.seed = q.seed;
      return staged(static_cast<PlanResult&&>(std::move(ab)), budget, l);
    }
    note = q.algorithm == Algorithm::Greedy || q.algorithm == Algorithm::Beam
               ? "exits or sensitive cells, large particles: breadth-first search under the constraints within the limits"
               : "exits or sensitive cells: breadth-first search under the constraints";
    return staged(run.constrained_search(l), budget, l);
  }
  switch (q.algorithm) {
    case Algorithm::Bfs: {
      const Limits l = budget.stage();
      return staged(paper_bfs(run.engine, run.start, l), budget, l);
    }
    case Algorithm::Exact: {
      const Limits l = budget.stage();
      return staged(run.exact(l, std::nullopt), budget, l);
    }
    case Algorithm::CollectAb: {
      const auto s = q.strategy.empty() ? PairStrategy::ConnectToFirst : *parse_pair_strategy(q.strategy);
      const Limits l = budget.stage();
      auto ab = collect_ab(run.engine, run.start, s, q.seed, without_horizon(l));
      out.pairs = ab.pairs.size();
      out.max_pair_commands = ab.max_pair_commands;
      out.seed = q.seed;
      return staged(static_cast<PlanResult&&>(std::move(ab)), budget, l);
    }
    case Algorithm::Sticky: {
      const Limits l = budget.stage();
      StickyBound bound;
      auto r = collect_sticky(run.engine, run.start, l, bound);
      if (r.has_plan) out.sticky_bound = bound;
      return staged(std::move(r), budget, l);
    }
    case Algorithm::Greedy:
    case Algorithm::Beam: {
      if (run.small) {
        if (q.algorithm == Algorithm::Beam) {
          const Limits l = budget.stage();
          return staged(run.beam(l), budget, l);
        }
        return run_small_greedy(run, note);
      }
      const Limits l = budget.stage();
      if (run.sticky_ok) {
        note = "large particles with a sticky target: Theorem 4 delivery";
        StickyBound bound;
        auto r = collect_sticky(run.engine, run.start, l, bound);
        if (r.has_plan) out.sticky_bound = bound;
        return staged(std::move(r), budget, l);
      }
      note = "large particles without a sticky target: exact search within the limits";
      return staged(run.exact(l, std::nullopt), budget, l);
    }
    case Algorithm::Scale: {
      const Limits l = budget.stage();
      return staged(scale_collect(run.engine, run.start, without_horizon(l)), budget, l);
    }
    case Algorithm::Auto: break;
  }
  // auto
  if (!run.small) {
    if (run.sticky_ok) {
      note = "auto: large particles with a sticky target and discrete moves -> Theorem 4 delivery";
      const Limits l = budget.stage();
      StickyBound bound;
      auto r = collect_sticky(run.engine, run.start, l, bound);
      if (r.has_plan) out.sticky_bound = bound;
      return staged(std::move(r), budget, l);
    }
    const Limits l = budget.stage(1.0, budget.has_deadline() ? 0 : auto_exact_seconds);
    note = "auto: large particles -> exact search (time limit " + std::to_string(std::lround(l.max_seconds)) + " s)";
    return staged(run.exact(l, std::nullopt), budget, l);
  }
  if (run.world.free_count() <= auto_exact_cells) {
    // The exact solver, seeded with the greedy plan; both stages share one deadline.
    const Budget whole(budget.stage(1.0, budget.has_deadline() ? 0 : auto_exact_seconds), budget.stop_flag());
    const Limits gl = whole.stage();
    const PlanResult g = staged(run.greedy_backward(gl), whole, gl);
    const Limits el = whole.stage();
    note = "auto: " + std::to_string(run.world.free_count()) + " free cells <= " + std::to_string(auto_exact_cells) +
           " -> exact search seeded with the greedy plan (time limit " + std::to_string(std::lround(el.max_seconds)) + " s)";
    PlanResult r = staged(run.exact(el, g.has_plan ? std::optional<Plan>(g.plan) : std::nullopt), whole, el);
    carry_bounds(r, g);  // the exact search's nodes are the ones reported
    return r;
  }
  note = "auto: " + std::to_string(run.world.free_count()) + " free cells > " + std::to_string(auto_exact_cells) + " -> greedy";
  std::string fallback;
  PlanResult r = run_small_greedy(run, fallback);
  if (!fallback.empty()) note += "; " + fallback;
  return r;
}

// A plan longer than the horizon asked for is not an answer to the question asked.
void apply_horizon(PlanResult& r, std::uint64_t horizon) {
  if (!horizon || !r.has_plan || r.plan.size() <= horizon) return;
  const std::uint64_t length = r.plan.size();
  if (r.optimal) r.raise_lower_bound(length, r.algorithm);
  r.plan.clear();
  r.has_plan = false;
  r.optimal = false;
  r.status = Status::LimitReached;
  r.stop_reason = StopReason::Horizon;
  r.remark("the best plan found has " + std::to_string(length) + " moves, more than --max-horizon " + std::to_string(horizon));
}

}  // namespace

std::string_view to_string(Algorithm a) {
  for (const auto& [k, v] : algorithm_table)
    if (k == a) return v;
  return "auto";
}

std::optional<Algorithm> parse_algorithm(std::string_view name) {
  for (const auto& [k, v] : algorithm_table)
    if (v == name) return k;
  return std::nullopt;
}

std::string algorithm_names() {
  std::string s;
  for (const auto& [k, v] : algorithm_table) s.append(s.empty() ? "" : ", ").append(v);
  return s;
}

CollectResult collect(const World& world, const Model& model, const CollectRequest& request, const Budget& budget) {
  const Budget::Scope scope(budget);
  // The memory limit covers the world and its engine too: no search fits beside them when
  // they alone exceed it. A deadline already passed (reading took it all) leaves no time to
  // build them.
  const std::uint64_t mb = budget.limits().max_memory_mb, need = world.memory_bytes() + engine_bytes(world);
  const std::uint64_t need_mb = (need + (1 << 20) - 1) >> 20;
  const auto stopped_before_search = [&](StopReason why, const std::string& remark) {
    CollectResult out;
    out.algorithm = std::string(to_string(request.algorithm));
    out.status = Status::LimitReached;
    out.stop_reason = why;
    if (why == StopReason::Memory) out.peak_memory_mb = need_mb;
    out.remark(remark);
    out.requested = request.algorithm;
    out.model = model;
    out.free_cells = world.free_count();
    out.particle_count = world.particles().size();
    return out;
  };
  if (mb && need > (mb << 20))
    return stopped_before_search(StopReason::Memory, "the world and its motion tables take " + std::to_string(need_mb) +
                                                         " MiB, more than the memory limit of " + std::to_string(mb) +
                                                         " MiB, which covers them too");
  if (budget.expired())
    return stopped_before_search(budget.reason_for(StopReason::Time), "no time was left after reading the world");
  // The motion tables poll the deadline while they are built (seconds on the largest worlds).
  std::optional<Run> built;
  try {
    built.emplace(world, model, request, budget);
  } catch (const LimitReached& e) {
    return stopped_before_search(e.reason, "no time was left after building the motion tables");
  }
  const Run& run = *built;
  check_request(run);
  if (request.cell && !world.is_free(*request.cell)) throw InputError("--cell", 0, 0, "the cell is an obstacle");

  CollectResult out;
  std::string note;
  PlanResult r = dispatch(run, out, note);
  run.raise_cheap_bounds(r);
  if (r.status != Status::Infeasible) run.raise_pair_bound_if_cheap(r);
  apply_horizon(r, budget.limits().max_horizon);
  // A plan whose length meets a proven lower bound is optimal.
  if (r.has_plan && r.plan.size() <= r.lower_bound) {
    r.optimal = true;
    r.status = Status::Found;
    r.stop_reason = StopReason::None;
  }
  if (r.status == Status::Found) r.stop_reason = StopReason::None;
  if (r.has_plan) {
    const auto v = checkers::validate(world, model, r.plan, run.goal);
    if (!v.ok) throw std::runtime_error(r.algorithm + " returned a plan that fails validation (" + v.reason + "); please report");
    out.verified = true;
    if (!world.exits().empty()) out.lost = v.lost;
    // The verified plan under slip: the same estimate `simulate --slip` prints.
    if (request.evaluate_slip) out.slip = slip_trials(world, model, r.plan, *request.evaluate_slip, request.slip_trials, request.seed);
  }
  if (!note.empty()) r.note = r.note.empty() ? note : note + "; " + r.note;

  static_cast<PlanResult&>(out) = std::move(r);
  out.requested = request.algorithm;
  out.model = model;
  out.sticky = run.engine.sticky();
  out.free_cells = world.free_count();
  out.particle_count = run.start.count();
  out.cell = request.cell;
  if (budget.limits().max_horizon) out.max_horizon = budget.limits().max_horizon;
  return out;
}

nlohmann::json to_json(const CollectResult& r, const World& world) {
  nlohmann::json j;
  j["requested"] = std::string(to_string(r.requested));
  j["algorithm"] = r.algorithm;
  j["strategy"] = r.strategy;
  model_json(j, r.model, r.sticky);
  j["free_cells"] = r.free_cells;
  j["particle_count"] = r.particle_count;
  j["status"] = to_string(r.status);
  plan_json(j, r.has_plan ? std::optional<Plan>(r.plan) : std::nullopt, r.verified);
  j["optimal"] = r.optimal;
  outcome_json(j, r);
  // Quality at a glance: how far the plan can be from the optimum, at most.
  j["ratio_to_lower_bound"] = r.has_plan && r.lower_bound > 0
                                  ? nlohmann::json(std::round(1e4 * static_cast<double>(r.plan.size()) /
                                                              static_cast<double>(r.lower_bound)) / 1e4)
                                  : nlohmann::json(nullptr);
  if (r.max_horizon) j["max_horizon"] = *r.max_horizon;
  if (r.lost) j["lost"] = *r.lost;
  if (r.pairs) {
    j["pairs"] = *r.pairs;
    j["max_pair_commands"] = *r.max_pair_commands;
    j["seed"] = *r.seed;
  }
  if (r.sticky_bound) {
    const auto& b = *r.sticky_bound;
    j["bound"] = {{"particles", b.particles}, {"distance", b.distance}, {"commands", b.commands}, {"m_times_d", b.particles * b.distance}};
  }
  if (r.cell) j["cell"] = cell_json(world, *r.cell);
  if (r.slip) j["slip"] = slip_json(*r.slip);
  return j;
}

}  // namespace tilt::plan
