// `tiltlab smt WORLD --goal collect|deliver|occupy|reach`: bounded-horizon reachability by
// Z3 (tilt::smt::solve_bounded). Tries horizons 0..--max-horizon and prints a shortest
// plan (exit 10, after the independent validator accepted it), a proof that none exists
// within the horizon (exit 20: Z3 said unsat at every horizon), or unknown (exit 30: the
// time or memory limit hit, or Z3 gave up). --smt2-out writes the last query for any SMT solver.
#include <fstream>
#include <iostream>

#include "checkers/plan_validator.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/smt/bounded_planner.hpp"

namespace tilt::cli {
namespace {

struct SmtCliOptions {
  std::string path;
  std::string goal = "collect";
  std::string particle;
  std::string cell;
  std::string target_config;
  std::uint32_t max_horizon = 30;
  double max_seconds = 0;
  std::size_t max_memory_mb = 0;
  bool json = false;
  bool no_prune = false;
  std::string smt2_out;
  WorldOptions world;
  ModelOptions model;
};

int run_smt(const SmtCliOptions& o) {
  World w = load_world(o.path, o.world);
  const Model model = o.model.model(w);
  const auto kind = parse_goal_kind(o.goal);
  if (!kind) throw InputError("--goal", 0, 0, "unknown goal '" + o.goal + "' (expected collect, deliver, occupy or reach)");
  Goal goal;
  goal.kind = *kind;
  if (!o.cell.empty()) {
    if (*kind != GoalKind::Collect && *kind != GoalKind::Occupy)
      throw InputError("--cell", 0, 0, "--cell applies to --goal collect (small particles) and occupy");
    goal.cell = parse_cell(w, o.cell, "--cell");
  }
  if (*kind == GoalKind::Occupy && !goal.cell) throw InputError("--cell", 0, 0, "--goal occupy needs --cell X,Y");
  if (!o.particle.empty()) {
    if (*kind != GoalKind::Deliver) throw InputError("--particle", 0, 0, "--particle applies to --goal deliver");
    const auto i = parse_cell(w, o.particle, "--particle");
    if (!w.initial().test(static_cast<std::size_t>(i)))
      throw InputError("--particle", 0, 0, "cell " + o.particle + " holds no particle");
    w.set_designated(i);
  }
  if (*kind == GoalKind::Deliver) {
    if (!w.designated())
      throw InputError(o.path, 0, 0, "--goal deliver needs a designated particle: --particle X,Y or a '; deliver X,Y' line");
    if (w.targets().empty()) throw InputError(o.path, 0, 0, "--goal deliver needs target cells (T or *) in the world");
  }
  if (*kind == GoalKind::Reach) {
    if (o.target_config.empty())
      throw InputError("--target-config", 0, 0, "--goal reach needs --target-config FILE (a world whose particles are the goal)");
    const World t = load_world(o.target_config, o.world);
    if (t.width() != w.width() || t.height() != w.height() || t.layers() != w.layers())
      throw InputError(o.target_config, 0, 0, "the goal world is " + std::to_string(t.width()) + " x " + std::to_string(t.height()) +
                                                 (t.layers() > 1 ? " x " + std::to_string(t.layers()) : std::string()) +
                                                 ", the world " + std::to_string(w.width()) + " x " + std::to_string(w.height()) +
                                                 (w.layers() > 1 ? " x " + std::to_string(w.layers()) : std::string()));
    Bitset config(static_cast<std::size_t>(w.grid_size()));
    for (auto i : t.particles()) {
      if (!w.is_free(i)) {
        const Cell c = w.cell(i);
        throw InputError(o.target_config, 0, 0, "goal particle at " + std::to_string(c.x) + "," + std::to_string(c.y) +
                                                   " is an obstacle in " + o.path);
      }
      config.set(static_cast<std::size_t>(i));
    }
    goal.configuration = std::move(config);
  } else if (!o.target_config.empty()) {
    throw InputError("--target-config", 0, 0, "--target-config applies to --goal reach");
  }

  smt::SmtOptions so;
  so.model = model;
  so.goal = goal;
  so.designated = w.designated();
  so.max_horizon = o.max_horizon;
  so.max_seconds = o.max_seconds;
  so.max_memory_mb = o.max_memory_mb;
  so.prune_repeats = !o.no_prune;
  so.want_smt2 = !o.smt2_out.empty();
  const smt::SmtAnswer a = smt::solve_bounded(w, so);

  bool verified = false;
  std::string reason;
  if (a.status == smt::SmtStatus::Found) {
    const auto v = checkers::validate(w, model, a.plan, goal);
    verified = v.ok;
    reason = v.reason;
    if (!verified || !a.engine_replay_ok)
      throw std::runtime_error("Z3's plan " + to_string(a.plan) + " fails validation (" + reason + "); please report");
  }
  if (!o.smt2_out.empty()) {
    std::ofstream out(o.smt2_out);
    if (!out) throw InputError("--smt2-out", 0, 0, "cannot write '" + o.smt2_out + "'");
    out << a.smt2;
  }
  const Engine engine(w, model);
  const std::string result(smt::to_string(a.status));
  if (o.json) {
    nlohmann::json j;
    j["world"] = o.path;
    j["goal"] = o.goal;
    model_json(j, model, engine.sticky());
    j["particle_count"] = w.particles().size();
    j["result"] = result;
    j["answer"] = a.status == smt::SmtStatus::Found ? "yes" : a.status == smt::SmtStatus::NoneWithinHorizon ? "no" : "unknown";
    j["horizon"] = a.horizon;
    j["max_horizon"] = o.max_horizon;
    j["proven_none_up_to"] = a.proven_none_up_to;
    plan_json(j, a.status == smt::SmtStatus::Found ? std::optional<Plan>(a.plan) : std::nullopt,
              a.status == smt::SmtStatus::Found ? std::optional<bool>(verified) : std::nullopt);
    Outcome out;
    if (a.status == smt::SmtStatus::Found) {
      out.lower_bound = a.plan.size();  // Z3 proved no shorter plan
      out.lower_bound_method = "smt";
      out.add_upper_bound(a.plan.size(), "smt");
    } else if (a.proven_none_up_to >= 0) {
      out.lower_bound = static_cast<std::uint64_t>(a.proven_none_up_to) + 1;
      out.lower_bound_method = "smt";
    }
    if (a.status == smt::SmtStatus::Unknown)
      out.stop_reason = a.reason_unknown == "time limit"     ? StopReason::Time
                        : a.reason_unknown == "memory limit" ? StopReason::Memory
                        : interrupt_flag().load()            ? StopReason::Stopped
                                                             : StopReason::DiedOut;
    out.peak_memory_mb = static_cast<std::uint64_t>(a.peak_memory_mb + 0.999);
    out.seconds = a.seconds;
    outcome_json(j, out);
    if (!a.reason_unknown.empty()) j["reason"] = a.reason_unknown;
    j["variables"] = a.variables;
    j["clauses"] = a.clauses;
    nlohmann::json per = nlohmann::json::array();
    for (const auto& h : a.horizons)
      per.push_back({{"horizon", h.horizon}, {"answer", h.answer}, {"seconds", h.seconds},
                     {"variables", h.variables}, {"clauses", h.clauses}});
    j["horizons"] = std::move(per);
    nlohmann::json st;
    st["conflicts"] = a.conflicts;
    st["decisions"] = a.decisions;
    st["propagations"] = a.propagations;
    nlohmann::json all;
    for (const auto& [k, v] : a.statistics) all[k] = v;
    st["z3"] = std::move(all);
    j["solver_stats"] = std::move(st);
    if (!o.smt2_out.empty()) j["smt2_out"] = o.smt2_out;
    print_json(j);
  } else {
    std::cout << "result: " << result << "\n";
    if (a.status == smt::SmtStatus::Found) {
      std::cout << "plan: " << (a.plan.empty() ? "(empty)" : to_string(a.plan)) << " (" << a.plan.size() << ")\n"
                << "verified: true\n";
    } else if (a.status == smt::SmtStatus::NoneWithinHorizon) {
      std::cout << "proof: unsat at every horizon 0.." << o.max_horizon << "\n";
    } else {
      std::cout << "reason: " << a.reason_unknown << "\n"
                << "proven_none_up_to: " << a.proven_none_up_to << "\n";
    }
    std::cout << "horizon: " << a.horizon << "\n"
              << "model: " << to_string(model.move) << " " << to_string(model.size) << (engine.sticky() ? " sticky" : "") << "\n"
              << "formula: " << a.variables << " variables, " << a.clauses << " clauses\n"
              << "solver: " << a.conflicts << " conflicts, " << a.decisions << " decisions\n"
              << "seconds: " << format_seconds(a.seconds) << "\n";
  }
  switch (a.status) {
    case smt::SmtStatus::Found: return exit_yes;
    case smt::SmtStatus::NoneWithinHorizon: return exit_no;
    case smt::SmtStatus::Unknown: return exit_unknown;
  }
  return exit_internal;
}

}  // namespace

void add_smt(CLI::App& app, Runner& run) {
  auto o = std::make_shared<SmtCliOptions>();
  auto* cmd = app.add_subcommand(
      "smt", "Bounded-horizon reachability by Z3: a shortest plan of at most K commands, or a proof that none exists");
  cmd->add_option("WORLD", o->path, "World file (.tilt, .map, .pbm, .pgm, .png)")->required();
  cmd->add_option("--goal", o->goal, "collect, deliver (designated particle to a target cell), occupy (--cell) or reach (--target-config)")
      ->check(CLI::IsMember({"collect", "deliver", "occupy", "reach"}))
      ->capture_default_str();
  cmd->add_option("--particle", o->particle, "deliver: the designated particle X,Y (overrides the world's '; deliver' line)");
  cmd->add_option("--cell", o->cell, "occupy: the cell X,Y; collect with small particles: gather them on this cell");
  cmd->add_option("--target-config", o->target_config, "reach: a world file of the same size whose particles are the goal configuration");
  cmd->add_option("--max-horizon", o->max_horizon, "Largest number of commands tried")
      ->check(CLI::Range(0u, 100000u))
      ->capture_default_str();
  cmd->add_option("--max-seconds", o->max_seconds, "Stop after this many wall-clock seconds (0 = no limit); answers unknown")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-memory-mb", o->max_memory_mb,
                  "Memory limit in MiB for the encoding and Z3 together (0 = no limit); answers unknown")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 24))
      ->capture_default_str();
  add_model_options(cmd, o->model);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_option("--smt2-out", o->smt2_out, "Write the last query (SMT-LIB 2, Booleans) to this file");
  cmd->add_flag("--no-prune", o->no_prune, "Maximal moves: also allow the same command twice in a row (idempotent, so never needed)");
  add_world_options(cmd, o->world);
  cmd->callback([o, &run] { run = [o] { return run_smt(*o); }; });
}

}  // namespace tilt::cli
