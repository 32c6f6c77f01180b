// `tiltlab simulate WORLD --moves SEQ`: applies the commands with the fast engine and, when
// affordable (or asked with --check), replays them with the independent reference
// simulator of checkers/ and refuses to answer (exit 2) if the two disagree.
#include <iostream>

#include "checkers/plan_validator.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/engine.hpp"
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

// Reference replays estimated above this many elementary steps are skipped unless --check.
constexpr double auto_check_budget = 2e8;

int simulate(const SimulateOptions& o) {
  const World w = load_world(o.path, o.world);
  const Model model = o.model.model(w);
  if (o.moves.empty() && o.plan_file.empty()) throw InputError("--moves", 0, 0, "give the commands with --moves, --plan or --plan-file");
  const Plan plan = o.plan_file.empty() ? parse_plan(o.moves, w.dimensions(), "--moves") : render::read_plan_file(o.plan_file, w.dimensions());
  const Engine engine(w, model);
  std::size_t delivered = 0;
  Bitset config = engine.start(&delivered);
  delivered += engine.apply(config, plan);
  const bool collected = engine.collected(config);
  std::vector<std::int32_t> cells;
  config.for_each([&](std::size_t i) { cells.push_back(static_cast<std::int32_t>(i)); });
  // Grid index order is z, y, x order, as SPEC.md asks for `final`.

  // The reference simulator's cost: every unit step visits every particle, and with large
  // particles compares it with every other one (it is written to be obviously right).
  const double span = model.maximal() ? std::max({w.width(), w.height(), w.layers()}) : 1.0;
  const auto m = static_cast<double>(w.particles().size());
  const double cost = (model.large() ? m * m : m) * static_cast<double>(std::max<std::size_t>(plan.size(), 1)) * span;
  const bool cross_check = !o.no_check && (o.check || cost <= auto_check_budget);
  if (cross_check) {
    const auto v = checkers::validate(w, model, plan, Goal{});
    bool same = v.final.size() == cells.size() && v.delivered == delivered && v.ok == collected;
    for (std::size_t k = 0; same && k < cells.size(); ++k) same = v.final[k] == w.cell(cells[k]);
    if (!same)
      throw std::runtime_error("the fast engine and the reference simulator disagree on this plan (please report)");
  }
  // The delivery question of a `; deliver` line: is the designated particle on a target?
  std::optional<bool> designated_delivered;
  if (w.designated() && !w.targets().empty()) {
    Goal deliver;
    deliver.kind = GoalKind::Deliver;
    designated_delivered = checkers::validate(w, model, plan, deliver).ok;
  }

  if (o.json) {
    nlohmann::json j;
    j["world"] = o.path;
    j["moves"] = to_string(plan);
    j["length"] = plan.size();
    j["model"] = std::string(to_string(model.move));
    j["particles"] = std::string(to_string(model.size));
    j["sticky"] = engine.sticky();
    j["particle_count"] = w.particles().size();
    nlohmann::json fin = nlohmann::json::array();
    for (auto i : cells) fin.push_back(cell_json(w, i));
    j["final"] = std::move(fin);
    j["unique"] = cells.size();
    j["delivered"] = delivered;
    j["collected"] = collected;
    j["cross_checked"] = cross_check;
    j["designated_delivered"] = designated_delivered ? nlohmann::json(*designated_delivered) : nlohmann::json(nullptr);
    if (o.model.conflict(w)) j["note"] = o.model.conflict_note(w);
    print_json(j);
  } else {
    std::cout << "moves: " << to_string(plan) << " (" << plan.size() << ")\n"
              << "model: " << to_string(model.move) << " " << to_string(model.size)
              << (engine.sticky() ? " sticky" : "") << "\n"
              << "unique: " << cells.size() << "\n"
              << "delivered: " << delivered << "\n"
              << "collected: " << (collected ? "true" : "false") << "\n"
              << "cross_checked: " << (cross_check ? "true" : "false") << "\n";
    if (designated_delivered) std::cout << "designated_delivered: " << (*designated_delivered ? "true" : "false") << "\n";
    if (o.model.conflict(w)) std::cout << "note: " << o.model.conflict_note(w) << "\n";
    std::cout
              << "final:";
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
