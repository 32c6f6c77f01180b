// `tiltlab simulate WORLD --moves SEQ`: applies the commands with the fast engine and, when
// affordable (or asked with --check), replays them with the independent reference
// simulator of checkers/ and refuses to answer (exit 2) if the two disagree. It reports the
// particles lost through exits and, in a world with sensitive cells, the first command
// that leaves a particle resting on one.
#include <iostream>

#include "checkers/simulation.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/core/slip.hpp"
#include "tilt/render/plan_file.hpp"

namespace tilt::cli {
namespace {

struct SimulateOptions {
  std::string path;
  std::string moves;
  std::string plan_file;
  WorldOptions world;
  ModelOptions model;
  bool json = false;
  bool check = false;
  bool no_check = false;
  std::optional<double> slip;
  std::uint64_t trials = 1000;
  std::uint64_t seed = 1;
};

int simulate(const SimulateOptions& o) {
  const World w = load_world(o.path, o.world);
  const Model model = o.model.model(w);
  if (o.moves.empty() && o.plan_file.empty()) throw InputError("--moves", 0, 0, "give the commands with --moves, --plan or --plan-file");
  const Plan plan = o.plan_file.empty() ? parse_plan(o.moves, w.dimensions(), "--moves") : render::read_plan_file(o.plan_file, w.dimensions());
  const auto s = checkers::simulate(w, model, plan,
                                    o.no_check ? checkers::CrossCheck::Never
                                    : o.check  ? checkers::CrossCheck::Always
                                               : checkers::CrossCheck::Auto);
  // Slip: the plan's collection probability when each particle may fail to move.
  std::optional<SlipStats> slip;
  if (o.slip) slip = slip_trials(w, model, plan, *o.slip, o.trials, o.seed);
  if (o.json) {
    nlohmann::json j = checkers::to_json(s, w);
    j["world"] = o.path;
    if (slip) j["slip"] = slip_json(*slip);
    if (o.model.conflict(w)) j["note"] = o.model.conflict_note(w);
    print_json(j);
  } else {
    std::cout << "moves: " << to_string(plan) << " (" << plan.size() << ")\n"
              << "model: " << to_string(model.move) << " " << to_string(model.size)
              << (s.sticky ? " sticky" : "") << "\n"
              << "unique: " << s.final_cells.size() << "\n"
              << "delivered: " << s.delivered << "\n"
              << "lost: " << s.lost << "\n";
    if (s.has_sensitive)
      std::cout << "sensitive_rest_step: " << (s.sensitive_step ? std::to_string(*s.sensitive_step) : "none") << "\n";
    std::cout << "collected: " << (s.collected ? "true" : "false") << "\n"
              << "cross_checked: " << (s.cross_checked ? "true" : "false") << "\n";
    if (s.designated_delivered) std::cout << "designated_delivered: " << (*s.designated_delivered ? "true" : "false") << "\n";
    if (o.model.conflict(w)) std::cout << "note: " << o.model.conflict_note(w) << "\n";
    if (slip) std::cout << "slip: " << slip_line(*slip) << "\n";
    std::cout
              << "final:";
    const auto& cells = s.final_cells;
    constexpr std::size_t shown = 200;
    for (std::size_t k = 0; k < cells.size() && k < shown; ++k) {
      const Cell c = w.cell(cells[k]);
      std::cout << " " << c.x << "," << c.y;
      if (w.dimensions() == 3) std::cout << "," << c.z;
    }
    if (cells.size() > shown) std::cout << " ... (" << cells.size() - shown << " more; --json lists all)";
    std::cout << "\n";
  }
  return exit_ok;
}

}  // namespace

void add_simulate(CLI::App& app, Runner& run) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Apply a sequence of global commands and show where the particles end");
  cmd->add_option("WORLD", o->path, "World file (.tilt, .map, .pbm, .pgm, .png)")->required();
  auto* moves = cmd->add_option("--moves,--plan", o->moves, "Commands, e.g. ulldr (u d l r; f b in 3D)");
  cmd->add_option("--plan-file", o->plan_file, "File with the commands (whitespace and ';' comment lines allowed)")
      ->excludes(moves);
  add_model_options(cmd, o->model);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  auto* check = cmd->add_flag("--check", o->check, "Always replay with the reference simulator (slow on big worlds)");
  cmd->add_flag("--no-check", o->no_check, "Never replay with the reference simulator")->excludes(check);
  cmd->add_option("--slip", o->slip, "Also estimate the collection probability when each particle fails to move "
                                     "with probability P at every command (maximal: stops after each unit step)")
      ->check(real_in(0.0, 1.0));
  cmd->add_option("--trials", o->trials, "Slip: number of random trials")->check(integer_in(1, 100000000))->capture_default_str();
  cmd->add_option("--seed", o->seed, "Slip: seed of the trials (the answer is deterministic for a seed)")->capture_default_str();
  add_world_options(cmd, o->world);
  cmd->callback([o, &run] { run = [o] { return simulate(*o); }; });
}

}  // namespace tilt::cli
