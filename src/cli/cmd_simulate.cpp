// `tiltlab simulate WORLD --moves SEQ`: applies the commands with the fast engine and, when
// affordable (or asked with --check), replays them with the independent reference
// simulator of checkers/ and refuses to answer (exit 2) if the two disagree. It reports the
// particles lost through exits and, in a world with sensitive cells, the first command
// that leaves a particle resting on one.
#include <iostream>

#include "checkers/plan_validator.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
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

// Reference replays estimated above this many elementary steps are skipped unless --check.
constexpr double auto_check_budget = 2e8;

int simulate(const SimulateOptions& o) {
  const World w = load_world(o.path, o.world);
  const Model model = o.model.model(w);
  if (o.moves.empty() && o.plan_file.empty()) throw InputError("--moves", 0, 0, "give the commands with --moves, --plan or --plan-file");
  const Plan plan = o.plan_file.empty() ? parse_plan(o.moves, w.dimensions(), "--moves") : render::read_plan_file(o.plan_file, w.dimensions());
  const Engine engine(w, model);
  std::size_t delivered = 0, lost = 0;
  Bitset config = engine.start(&delivered, &lost);
  // Losses are counted by initial particle (merged small particles keep their count), and
  // the first command after which a particle rests on a sensitive cell is remembered.
  const bool sensitive = !w.sensitive_cells().empty();
  std::optional<std::size_t> sensitive_step;
  std::vector<std::uint32_t> count;
  if (engine.has_exits()) {
    count.assign(static_cast<std::size_t>(w.grid_size()), 0);
    config.for_each([&](std::size_t i) { count[i] = 1; });
  }
  for (std::size_t k = 0; k < plan.size(); ++k) {
    if (engine.has_exits())
      lost += engine.apply_counted(config, count, plan[k], &delivered);
    else
      delivered += engine.apply(config, plan[k]);
    if (sensitive && !sensitive_step) {
      Bitset on = config;
      on &= w.sensitive_mask();
      if (on.any()) sensitive_step = k + 1;
    }
  }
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
    Goal raw;  // the goal without loss or sensitive-cell constraints: compared with `collected`
    raw.allow_loss = any_loss;
    raw.ignore_sensitive = true;
    const auto v = checkers::validate(w, model, plan, raw);
    bool same = v.final.size() == cells.size() && v.delivered == delivered && v.ok == collected && v.lost == lost &&
                v.sensitive_step == sensitive_step;
    for (std::size_t k = 0; same && k < cells.size(); ++k) same = v.final[k] == w.cell(cells[k]);
    if (!same)
      throw std::runtime_error("the fast engine and the reference simulator disagree on this plan (please report)");
  }
  // The delivery question of a `; deliver` line: is the designated particle on a target?
  std::optional<bool> designated_delivered;
  if (w.designated() && !w.targets().empty()) {
    Goal deliver;
    deliver.kind = GoalKind::Deliver;
    deliver.ignore_sensitive = true;  // reported apart, as sensitive_rest_step
    designated_delivered = checkers::validate(w, model, plan, deliver).ok;
  }

  // Slip: the plan's collection probability when each particle may fail to move.
  std::optional<SlipStats> slip;
  if (o.slip) slip = slip_trials(w, model, plan, *o.slip, o.trials, o.seed);

  if (o.json) {
    nlohmann::json j;
    j["world"] = o.path;
    if (slip)
      j["slip"] = {{"p", *o.slip},
                   {"trials", slip->trials},
                   {"seed", o.seed},
                   {"collected", slip->collected},
                   {"probability", slip->probability},
                   {"interval", {slip->low, slip->high}},
                   {"mean_lost", slip->mean_lost},
                   {"mean_unique", slip->mean_unique}};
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
    j["lost"] = lost;
    if (sensitive) j["sensitive_rest_step"] = sensitive_step ? nlohmann::json(*sensitive_step) : nlohmann::json(nullptr);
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
              << "lost: " << lost << "\n";
    if (sensitive)
      std::cout << "sensitive_rest_step: " << (sensitive_step ? std::to_string(*sensitive_step) : "none") << "\n";
    std::cout << "collected: " << (collected ? "true" : "false") << "\n"
              << "cross_checked: " << (cross_check ? "true" : "false") << "\n";
    if (designated_delivered) std::cout << "designated_delivered: " << (*designated_delivered ? "true" : "false") << "\n";
    if (o.model.conflict(w)) std::cout << "note: " << o.model.conflict_note(w) << "\n";
    if (slip)
      std::cout << "slip: p " << *o.slip << ", " << slip->trials << " trials (seed " << o.seed << "): collected "
                << slip->collected << " (probability " << slip->probability << ", 95% interval " << slip->low << " to "
                << slip->high << "), mean lost " << slip->mean_lost << ", mean unique " << slip->mean_unique << "\n";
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
  cmd->add_option("--slip", o->slip, "Also estimate the collection probability when each particle fails to move "
                                     "with probability P at every command (maximal: stops after each unit step)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--trials", o->trials, "Slip: number of random trials")->check(CLI::Range(1, 100000000))->capture_default_str();
  cmd->add_option("--seed", o->seed, "Slip: seed of the trials (the answer is deterministic for a seed)")->capture_default_str();
  add_world_options(cmd, o->world);
  cmd->callback([o, &run] { run = [o] { return simulate(*o); }; });
}

}  // namespace tilt::cli
