// `tiltlab smt WORLD --goal collect|deliver|occupy|reach`: bounded-horizon reachability by
// Z3 (tilt::smt::solve_bounded). Tries horizons 0..--max-horizon and prints a shortest
// plan (exit 10, after the independent validator accepted it), a proof that none exists
// within the horizon (exit 20: Z3 said unsat at every horizon), or unknown (exit 30: the
// time or memory limit hit, or Z3 gave up). --smt2-out writes the last query for any SMT solver.
#include <iostream>
#include <optional>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/limit_ranges.hpp"
#include "tilt/smt/question.hpp"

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
  std::uint64_t max_memory_mb = 0;
  bool json = false;
  bool no_prune = false;
  std::string smt2_out;
  WorldOptions world;
  ModelOptions model;
  GoalOptions goal_options;
};

int run_smt(const SmtCliOptions& o) {
  // From the start: reading the world counts against the limits.
  const Budget budget =
      command_budget(Limits{0, o.max_memory_mb ? o.max_memory_mb : default_memory_mb, o.max_seconds, 0});
  const Budget::Scope scope(budget);
  const World w = load_world(o.path, o.world);
  const Model model = o.model.model(w);
  smt::SmtRequest q;
  const auto kind = parse_goal_kind(o.goal);
  if (!kind) throw InputError("--goal", 0, 0, "unknown goal '" + o.goal + "' (expected collect, deliver, occupy or reach)");
  q.goal = *kind;
  if (!o.cell.empty()) q.cell = parse_cell(w, o.cell, "--cell");
  if (!o.particle.empty()) q.particle = parse_cell(w, o.particle, "--particle");
  std::optional<World> target;
  if (!o.target_config.empty()) {
    target = load_world(o.target_config, o.world);
    q.target = &*target;
    q.target_name = o.target_config;
  }
  q.max_horizon = o.max_horizon;
  q.allow_loss = o.goal_options.loss();
  q.ignore_sensitive = o.goal_options.ignore_sensitive;
  q.prune_repeats = !o.no_prune;
  q.want_smt2 = !o.smt2_out.empty();
  const smt::SmtResult r = smt::solve(w, model, q, budget, o.path);
  const smt::SmtAnswer& a = r.answer;
  if (!o.smt2_out.empty()) write_text_file(o.smt2_out, "--smt2-out", a.smt2);
  if (o.json) {
    nlohmann::json j = smt::to_json(r);
    j["world"] = o.path;
    if (!o.smt2_out.empty()) j["smt2_out"] = o.smt2_out;
    print_json(j);
  } else {
    std::cout << "result: " << smt::to_string(a.status) << "\n";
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
              << "model: " << to_string(model.move) << " " << to_string(model.size) << (r.sticky ? " sticky" : "") << "\n"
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
      ->check(integer_in(0, 100000))
      ->capture_default_str();
  cmd->add_option("--max-seconds", o->max_seconds, "Stop after this many wall-clock seconds (0 = no limit); answers unknown")
      ->check(real_in(0, max_seconds_option))
      ->capture_default_str();
  cmd->add_option("--max-memory-mb", o->max_memory_mb,
                  "Memory limit in MiB for the world, the encoding and Z3 together (0 or not given = " + std::to_string(default_memory_mb) + "); answers unknown")
      ->check(integer_in(0, max_memory_mb_option))
      ->capture_default_str();
  add_model_options(cmd, o->model);
  add_goal_options(cmd, o->goal_options);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_option("--smt2-out", o->smt2_out, "Write the last query (SMT-LIB 2, Booleans) to this file");
  cmd->add_flag("--no-prune", o->no_prune, "Maximal moves: also allow the same command twice in a row (idempotent, so never needed)");
  add_world_options(cmd, o->world);
  cmd->callback([o, &run] { run = [o] { return run_smt(*o); }; });
}

}  // namespace tilt::cli
