// `tiltlab collect WORLD`: a plan that collects the swarm (SPEC.md "Goals"), by the paper's
// BFS (Alg. 1), the exact solver, the paper's CollectAB (Alg. 2, five pair choices), the
// fast greedy or the thorough beam search, Theorem 4 for large particles with a sticky
// target, or `auto` (exact when the world is small enough to finish, greedy otherwise;
// the JSON note says which and why). Every plan printed has been replayed by the
// independent validator first (`verified: true`); a plan that fails it is an internal error
// (exit 2). Exit 0: a collecting plan was found; 20: proven not collectable; 30: a limit
// stopped the search without a plan.
#include <fstream>
#include <iostream>
#include <memory>

#include "checkers/plan_validator.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/analysis/pair_graph.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/plan/anytime.hpp"
#include "tilt/plan/beam.hpp"
#include "tilt/plan/bfs.hpp"
#include "tilt/plan/collect_ab.hpp"
#include "tilt/plan/exact_search.hpp"
#include "tilt/plan/greedy.hpp"
#include "tilt/plan/plan_shortening.hpp"
#include "tilt/plan/sticky_target.hpp"

namespace tilt::cli {
namespace {

struct CollectCliOptions {
  std::string path;
  std::string algorithm = "auto";
  std::string strategy;
  std::uint64_t seed = 1;
  std::size_t width = 0;
  std::string cell;
  std::uint32_t max_horizon = 0;
  unsigned threads = 0;
  bool json = false;
  std::string plan_out;
  Limits limits;
  WorldOptions world;
  ModelOptions model;
};

// Worlds up to this many free cells go to the exact solver under --algorithm auto.
constexpr std::int32_t auto_exact_cells = 120;
// Seconds auto gives the exact solver when the user set no time limit.
constexpr double auto_exact_seconds = 60;
// The fast heuristic for small particles: the narrow backward beam, post-optimised.
plan::PlanResult run_greedy_backward(const Engine& engine, const Bitset& start, const Limits& limits,
                                     std::size_t width, std::optional<std::int32_t> cell) {
  plan::BeamOptions bo;
  bo.width = width ? width : plan::greedy_width(engine.world());
  bo.fast = true;
  bo.cell = cell;
  Progress progress("greedy");  // drawn only when stderr is a terminal
  bo.progress = &progress;
  auto r = plan::beam_collect_shortened(engine, start, limits, bo);
  r.algorithm = "greedy";
  r.strategy = "backward";
  return r;
}

// The limits with what is left of the time after `used` seconds; nothing when the time is
// up (a fallback search then has no time of its own and is skipped).
std::optional<Limits> time_left(const Limits& limits, double used) {
  if (limits.max_seconds <= 0) return limits;
  if (used >= limits.max_seconds) return std::nullopt;
  Limits rest = limits;
  rest.max_seconds = limits.max_seconds - used;
  return rest;
}

plan::PlanResult run_pair_greedy(const World& w, const Engine& engine, const Bitset& start, const Limits& limits,
                                 plan::GreedyRule rule) {
  const Deadline clock(0);
  const auto pg = analysis::build_pair_graph(w, engine.model().move, limits);
  if (!pg) {
    plan::PlanResult r;
    r.algorithm = "greedy";
    r.strategy = std::string(plan::to_string(rule));
    r.status = plan::Status::LimitReached;
    r.note = "a limit stopped the pair graph construction";
    r.seconds = clock.elapsed();
    return r;
  }
  Limits rest = limits;
  if (limits.max_seconds > 0) rest.max_seconds = std::max(0.01, limits.max_seconds - clock.elapsed());
  plan::GreedyOptions go;
  go.rule = rule;
  auto r = plan::greedy_collect(engine, start, *pg, rest, go);
  r.note = (r.note.empty() ? "" : r.note + "; ") + "pair graph built in " + std::to_string(clock.elapsed() - r.seconds) + " s";
  r.seconds = clock.elapsed();
  return r;
}

int run_collect(const CollectCliOptions& o) {
  World w = load_world(o.path, o.world);
  const Model model = o.model.model();
  const Engine engine(w, model);
  const Bitset start = engine.start();
  Limits limits = o.limits;
  limits.max_horizon = o.max_horizon;
  const bool small = !model.large();
  const bool sticky_ok = engine.sticky() && !model.maximal();
  std::optional<std::int32_t> cell;
  if (!o.cell.empty()) {
    if (!small) throw InputError("--cell", 0, 0, "--cell applies to small particles");
    cell = parse_cell(w, o.cell, "--cell");
  }

  const std::string& algo = o.algorithm;
  // Which strategies each algorithm accepts.
  if (!o.strategy.empty()) {
    if (algo == "collect_ab") {
      if (!plan::parse_pair_strategy(o.strategy))
        throw InputError("--strategy", 0, 0, "unknown pair choice '" + o.strategy +
                                                 "' (expected closest, furthest, connect_to_first, random or first_to_last)");
    } else if (algo == "greedy") {
      if (o.strategy != "backward" && o.strategy != "eppstein" && o.strategy != "rate")
        throw InputError("--strategy", 0, 0, "unknown greedy strategy '" + o.strategy + "' (expected backward, eppstein or rate)");
    } else {
      throw InputError("--strategy", 0, 0, "--strategy applies to --algorithm collect_ab and greedy");
    }
  }
  if (algo == "collect_ab" && !small) throw InputError("--algorithm", 0, 0, "collect_ab (Alg. 2) is defined for small particles");
  if (algo == "sticky" && !sticky_ok)
    throw InputError("--algorithm", 0, 0, "sticky (Theorem 4) needs --particles large, --model discrete and target cells in the world");
  if (cell && (algo == "collect_ab" || algo == "bfs"))
    throw InputError("--cell", 0, 0, "--cell applies to --algorithm exact, greedy, beam and auto");

  plan::PlanResult r;
  std::string note;
  plan::StickyBound bound;
  std::optional<plan::CollectAbResult> ab;
  const auto exact = [&](Limits l, std::optional<Plan> incumbent) {
    plan::ExactOptions eo;
    eo.cell = cell;
    eo.incumbent = std::move(incumbent);
    eo.threads = o.threads;
    Progress progress("exact");  // drawn only when stderr is a terminal
    eo.progress = &progress;
    return plan::exact_search(engine, start, l, eo);
  };
  if (algo == "bfs") {
    if (limits.max_horizon) note = "bfs ignores --max-horizon";
    r = plan::paper_bfs(engine, start, limits);
  } else if (algo == "exact") {
    r = exact(limits, std::nullopt);
  } else if (algo == "collect_ab") {
    const auto s = o.strategy.empty() ? plan::PairStrategy::ConnectToFirst : *plan::parse_pair_strategy(o.strategy);
    ab = plan::collect_ab(engine, start, s, o.seed, limits);
    r = *ab;
  } else if (algo == "sticky") {
    r = plan::collect_sticky(engine, start, limits, bound);
  } else if (algo == "greedy" || algo == "beam") {
    if (small) {
      if (algo == "beam") {  // the anytime thorough planner (anytime.hpp); the lead redoes this dispatch
        plan::ThoroughOptions to;
        to.width = o.width;
        to.cell = cell;
        Progress progress("thorough");  // drawn only when stderr is a terminal
        to.progress = &progress;
        r = plan::thorough_collect(engine, start, limits, to);
      } else if (o.strategy == "eppstein" || o.strategy == "rate") {
        if (cell) throw InputError("--cell", 0, 0, "--cell is not supported by the pair-graph greedy; use --strategy backward");
        r = run_pair_greedy(w, engine, start, limits, o.strategy == "eppstein" ? plan::GreedyRule::Eppstein : plan::GreedyRule::Rate);
      } else {
        r = run_greedy_backward(engine, start, limits, o.width, cell);
      }
      const auto rest = time_left(limits, r.seconds);
      if (!r.has_plan && r.status == plan::Status::LimitReached && !cell && algo == "greedy" && o.strategy.empty() && rest) {
        // The backward search can die out (maximal moves); pair merging decides collectability.
        note = "backward search: " + r.note + "; fell back to Eppstein's greedy";
        const double used = r.seconds;
        r = run_pair_greedy(w, engine, start, *rest, plan::GreedyRule::Eppstein);
        r.seconds += used;
      }
    } else if (sticky_ok) {
      note = "large particles with a sticky target: Theorem 4 delivery";
      r = plan::collect_sticky(engine, start, limits, bound);
    } else {
      note = "large particles without a sticky target: exact search within the limits";
      r = exact(limits, std::nullopt);
    }
  } else {  // auto
    if (!small) {
      if (sticky_ok) {
        note = "auto: large particles with a sticky target and discrete moves -> Theorem 4 delivery";
        r = plan::collect_sticky(engine, start, limits, bound);
      } else {
        Limits l = limits;
        if (l.max_seconds == 0) l.max_seconds = auto_exact_seconds;
        note = "auto: large particles -> exact search (time limit " + std::to_string(static_cast<int>(l.max_seconds)) + " s)";
        r = exact(l, std::nullopt);
      }
    } else if (w.free_count() <= auto_exact_cells) {
      Limits l = limits;
      if (l.max_seconds == 0) l.max_seconds = auto_exact_seconds;
      const auto g = run_greedy_backward(engine, start, l, 0, cell);
      note = "auto: " + std::to_string(w.free_count()) + " free cells <= " + std::to_string(auto_exact_cells) +
             " -> exact search seeded with the greedy plan (time limit " + std::to_string(static_cast<int>(l.max_seconds)) + " s)";
      r = exact(l, g.has_plan ? std::optional<Plan>(g.plan) : std::nullopt);
      r.seconds += g.seconds;
    } else {
      note = "auto: " + std::to_string(w.free_count()) + " free cells > " + std::to_string(auto_exact_cells) + " -> greedy";
      r = run_greedy_backward(engine, start, limits, 0, cell);
      const auto rest = time_left(limits, r.seconds);
      if (!r.has_plan && r.status == plan::Status::LimitReached && !cell && rest) {
        note += "; backward search: " + r.note + "; fell back to Eppstein's greedy";
        const double used = r.seconds;
        r = run_pair_greedy(w, engine, start, *rest, plan::GreedyRule::Eppstein);
        r.seconds += used;
      }
    }
  }

  // Validate every plan before printing it.
  bool verified = false;
  if (r.has_plan) {
    Goal goal;
    goal.cell = cell;
    const auto v = checkers::validate(w, model, r.plan, goal);
    if (!v.ok)
      throw std::runtime_error(r.algorithm + " returned a plan that fails validation (" + v.reason + "); please report");
    verified = true;
  }
  if (!o.plan_out.empty() && r.has_plan) {
    std::ofstream out(o.plan_out);
    if (!out) throw InputError("--plan-out", 0, 0, "cannot write '" + o.plan_out + "'");
    out << to_string(r.plan) << "\n";
  }
  if (!note.empty()) r.note = r.note.empty() ? note : note + "; " + r.note;
  const int code = r.has_plan ? exit_ok : (r.status == plan::Status::Infeasible ? exit_no : exit_unknown);
  if (o.json) {
    nlohmann::json j;
    j["world"] = o.path;
    j["requested"] = o.algorithm;
    j["algorithm"] = r.algorithm;
    j["strategy"] = r.strategy;
    j["model"] = std::string(to_string(model.move));
    j["particles"] = std::string(to_string(model.size));
    j["sticky"] = engine.sticky();
    j["free_cells"] = w.free_count();
    j["particle_count"] = start.count();
    j["status"] = plan::to_string(r.status);
    if (r.has_plan) {
      j["plan"] = to_string(r.plan);
      j["length"] = r.plan.size();
    } else {
      j["plan"] = nullptr;
      j["length"] = nullptr;
    }
    j["optimal"] = r.optimal;
    j["lower_bound"] = r.lower_bound;
    j["nodes_expanded"] = r.nodes_expanded;
    j["peak_memory_mb"] = r.peak_memory_mb;
    j["seconds"] = r.seconds;
    j["verified"] = verified;
    j["note"] = r.note;
    if (ab) {
      j["pairs"] = ab->pairs.size();
      j["max_pair_commands"] = ab->max_pair_commands;
      j["seed"] = o.seed;
    }
    if (r.algorithm == "sticky" && r.has_plan) {
      j["bound"] = {{"particles", bound.particles}, {"distance", bound.distance},
                    {"commands", bound.commands}, {"m_times_d", bound.particles * bound.distance}};
    }
    if (cell) j["cell"] = cell_json(w, *cell);
    print_json(j);
  } else {
    std::cout << "algorithm: " << r.algorithm << (r.strategy.empty() ? "" : " (" + r.strategy + ")") << "\n"
              << "status: " << plan::to_string(r.status) << "\n";
    if (r.has_plan)
      std::cout << "plan: " << (r.plan.empty() ? "(empty)" : to_string(r.plan)) << "\n"
                << "length: " << r.plan.size() << "\n";
    std::cout << "optimal: " << (r.optimal ? "true" : "false") << "\n"
              << "lower_bound: " << r.lower_bound << "\n"
              << "nodes_expanded: " << r.nodes_expanded << "\n"
              << "seconds: " << r.seconds << "\n"
              << "verified: " << (verified ? "true" : "false") << "\n";
    if (!r.note.empty()) std::cout << "note: " << r.note << "\n";
  }
  return code;
}

}  // namespace

void add_collect(CLI::App& app, Runner& run) {
  auto o = std::make_shared<CollectCliOptions>();
  auto* cmd = app.add_subcommand("collect", "Find a plan that collects the swarm (verified by the independent validator)");
  cmd->add_option("WORLD", o->path, "World file (.tilt, .map, .pbm, .pgm, .png)")->required();
  cmd->add_option("--algorithm", o->algorithm,
                  "auto (exact when small enough, else greedy), bfs (paper Alg. 1), exact, collect_ab (paper Alg. 2), "
                  "greedy (fast), beam (thorough), sticky (Theorem 4, large particles)")
      ->check(CLI::IsMember({"auto", "bfs", "exact", "collect_ab", "greedy", "beam", "sticky"}))
      ->capture_default_str();
  cmd->add_option("--strategy", o->strategy,
                  "collect_ab: closest, furthest, connect_to_first (default), random, first_to_last; "
                  "greedy: backward (default), eppstein, rate");
  cmd->add_option("--seed", o->seed, "Seed of the random pair choice")->capture_default_str();
  cmd->add_option("--width", o->width, "Beam width (greedy backward: 12 on grids of 20,480 cells or more, up to 1000 on smaller ones; beam: 3000)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--cell", o->cell, "Small particles: collect on this cell X,Y");
  cmd->add_option("--max-horizon", o->max_horizon, "Give up on plans longer than this (0 = no limit)")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Exact search, small particles: threads (0 = one per core); the result does not depend on it")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  add_model_options(cmd, o->model);
  add_limit_options(cmd, o->limits);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_option("--plan-out", o->plan_out, "Write the plan (one line of move letters) to this file");
  add_world_options(cmd, o->world);
  cmd->callback([o, &run] { run = [o] { return run_collect(*o); }; });
}

}  // namespace tilt::cli
