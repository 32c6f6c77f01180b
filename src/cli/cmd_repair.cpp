// `tiltlab repair WORLD [--max-walls K] [-o FILE] [--json]`: the fewest extra obstacle
// cells (virtual walls) that make the world's particles collectable (plan::repair, SPEC.md
// "Virtual walls"). Prints the cells, writes the repaired world with -o, and a collecting
// plan for it that the independent validator has replayed. Exit 10 found, 20 proven
// impossible with at most K walls, 30 unknown.
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/io/format_loss.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/repair.hpp"

namespace tilt::cli {
namespace {

struct RepairOptions {
  std::string path;
  std::string out;
  WorldOptions world;
  ModelOptions model;
  GoalOptions goal;
  Limits limits;
  plan::RepairRequest request;
  bool json = false;
};

int repair_command(const RepairOptions& o) {
  const Budget budget = command_budget(o.limits);  // from the start: reading the world counts against the limits
  const Budget::Scope scope(budget);
  const World w = load_world(o.path, o.world);
  const Model model = o.model.model(w);
  plan::RepairRequest request = o.request;
  request.allow_loss = o.goal.loss();
  request.ignore_sensitive = o.goal.ignore_sensitive;
  std::optional<io::Format> format;
  if (!o.out.empty()) {
    format = io::format_from_extension(o.out);
    if (!format) format = io::Format::Tilt;
  }
  const auto r = plan::repair(w, model, request, budget);
  if (format && r.repaired) {
    const auto lost = io::format_losses(*r.repaired, *format);
    if (!lost.empty()) {
      std::string what;
      for (const auto& l : lost) what += (what.empty() ? "" : "; ") + l;
      throw InputError(o.out, 0, 0, std::string(io::to_string(*format)) + " cannot hold " + what + " (write a .tilt file)");
    }
    io::write_world(*r.repaired, o.out, format);
  }
  const int code = exit_for(r.answer);
  nlohmann::json j;
  j["world"] = o.path;
  j.update(plan::to_json(r, w));
  j["output"] = r.repaired && !o.out.empty() ? nlohmann::json(o.out) : nlohmann::json(nullptr);
  if (o.model.conflict(w)) j["note"] = o.model.conflict_note(w);
  if (o.json) {
    print_json(j);
    return code;
  }
  std::cout << "answer: " << j["answer"].get<std::string>() << "\n";
  if (r.answer == analysis::Verdict::Collectable) {
    std::cout << "walls (" << r.walls.size() << "):";
    for (auto c : r.walls) {
      const Cell cell = w.cell(c);
      std::cout << " " << cell.x << "," << cell.y;
      if (w.dimensions() == 3) std::cout << "," << cell.z;
    }
    std::cout << (r.walls.empty() ? " none: the world is collectable as it is" : "") << "\n";
  }
  print_text(j, {"explanation", "minimal", "none_below", "method", "original_reason", "candidates", "sets_decided", "sets_unknown",
                 "plan", "length", "verified", "stop_reason", "output"});
  if (!j["note"].get<std::string>().empty()) std::cout << "note: " << j["note"].get<std::string>() << "\n";
  return code;
}

}  // namespace

void add_repair(CLI::App& app, Runner& run) {
  auto o = std::make_shared<RepairOptions>();
  auto* cmd = app.add_subcommand(
      "repair", "The fewest extra obstacle cells (virtual walls) that make the world collectable (exit 10 found, "
                "20 impossible with at most K walls, 30 unknown)");
  cmd->add_option("WORLD", o->path, "World file (.tilt, .map, .pbm, .pgm, .png)")->required();
  cmd->add_option("--max-walls", o->request.max_walls, "The most walls to try (0-64)")
      ->capture_default_str()
      ->check(CLI::Range(0u, 64u));
  cmd->add_option("--seed", o->request.seed, "Seed of the random sets tried where there are too many to try all")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->out, "Write the repaired world to FILE (format by extension, .tilt by default)");
  add_model_options(cmd, o->model);
  add_goal_options(cmd, o->goal);
  add_limit_options(cmd, o->limits, 0);
  add_world_options(cmd, o->world);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->footer(
      "Walls are chosen among the free cells that are not exits or targets and hold no particle at the start. With\n"
      "exits the goal loses no particle (or at most --allow-loss K); sensitive cells may become walls. Sets of k\n"
      "cells, k = 0, 1, ..., are each decided by the analysis (as `tiltlab analyze`); the first that makes the\n"
      "world collectable is the minimum, `minimal: true` when every smaller set was decided not collectable.\n"
      "Sizes with more than 200,000 sets get random sets instead (not proven minimal). docs/cli.md, docs/json.md.");
  cmd->callback([o, &run] { run = [o] { return repair_command(*o); }; });
}

}  // namespace tilt::cli
