// `tiltlab simulate WORLD --moves SEQ`: applies the commands with the fast engine and, when
// affordable (or asked with --check), replays them with the independent reference
// simulator of checkers/ and refuses to answer (exit 2) if the two disagree.
#include <iostream>

#include "checkers/simulation.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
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
  if (o.json) {
    nlohmann::json j = checkers::to_json(s, w);
    j["world"] = o.path;
    if (o.model.conflict(w)) j["note"] = o.model.conflict_note(w);
    print_json(j);
  } else {
    std::cout << "moves: " << to_string(plan) << " (" << plan.size() << ")\n"
              << "model: " << to_string(model.move) << " " << to_string(model.size)
              << (s.sticky ? " sticky" : "") << "\n"
              << "unique: " << s.final_cells.size() << "\n"
              << "delivered: " << s.delivered << "\n"
              << "collected: " << (s.collected ? "true" : "false") << "\n"
              << "cross_checked: " << (s.cross_checked ? "true" : "false") << "\n";
    if (s.designated_delivered) std::cout << "designated_delivered: " << (*s.designated_delivered ? "true" : "false") << "\n";
    if (o.model.conflict(w)) std::cout << "note: " << o.model.conflict_note(w) << "\n";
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
  add_world_options(cmd, o->world);
  cmd->callback([o, &run] { run = [o] { return simulate(*o); }; });
}

}  // namespace tilt::cli
