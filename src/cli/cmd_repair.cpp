// `tiltlab repair WORLD [--max-walls K] [-o FILE]`: the fewest free cells to turn into
// obstacles (virtual walls) so that the collection goal becomes achievable
// (tilt/plan/repair.hpp). Prints the cells, writes the repaired world with -o, and a plan
// for it that the independent validator replayed. Exit 10 found, 20 proven impossible with
// at most K walls, 30 unknown (a limit stopped it).
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/repair.hpp"

namespace tilt::cli {
namespace {

struct RepairOptions {
  std::string path;
  std::string out;
  std::size_t max_walls = 2;
  std::uint64_t max_sets = 100'000;
  WorldOptions world;
  ModelOptions model;
  GoalOptions goal;
  Limits limits;
  bool json = false;
};

int run_repair(const RepairOptions& o) {
  const World w = load_world(o.path, o.world);
  const Model model = o.model.model(w);
  plan::RepairRequest q;
  q.max_walls = o.max_walls;
  q.max_sets = o.max_sets;
  q.goal.allow_loss = o.goal.loss();
  q.goal.ignore_sensitive = o.goal.ignore_sensitive;
  const auto r = plan::repair(w, model, q, command_budget(o.limits));
  using S = plan::RepairResult::Status;
  const int code = r.status == S::Found ? exit_yes : r.status == S::Impossible ? exit_no : exit_unknown;
  if (r.repaired && !o.out.empty()) io::write_world(*r.repaired, o.out);
  nlohmann::json j;
  j["world"] = o.path;
  model_json(j, model, model.large() && model.sticky && !w.targets().empty());
  j["particle_count"] = w.particles().size();
  j["answer"] = r.status == S::Found ? "yes" : r.status == S::Impossible ? "no" : "unknown";
  nlohmann::json walls = nlohmann::json::array();
  for (auto c : r.walls) walls.push_back(cell_json(w, c));
  j["walls"] = walls;
  j["max_walls"] = o.max_walls;
  j["minimal"] = r.status == S::Found && r.minimal;
  j["candidates"] = r.candidates;
  j["sets_checked"] = r.sets_checked;
  j["explanation"] = r.explanation;
  plan_json(j, r.status == S::Found ? std::optional<Plan>(r.plan) : std::nullopt,
            r.status == S::Found ? std::optional<bool>(true) : std::nullopt);
  if (o.json) {
    print_json(j);
  } else {
    std::cout << "answer: " << j["answer"].get<std::string>() << "\n" << "explanation: " << r.explanation << "\n";
    std::cout << "walls:";
    for (auto c : r.walls) {
      const Cell p = w.cell(c);
      std::cout << " " << p.x << "," << p.y;
      if (w.dimensions() == 3) std::cout << "," << p.z;
    }
    std::cout << "\n";
    if (r.status == S::Found) std::cout << "plan: " << to_string(r.plan) << " (" << r.plan.size() << ")\nverified: true\n";
    std::cout << "sets_checked: " << r.sets_checked << "\n";
  }
  return code;
}

}  // namespace

void add_repair(CLI::App& app, Runner& run) {
  auto o = std::make_shared<RepairOptions>();
  auto* cmd = app.add_subcommand("repair", "Fewest virtual walls (new obstacle cells) that make the world collectable");
  cmd->add_option("WORLD", o->path, "World file (.tilt, .map, .pbm, .pgm, .png)")->required();
  cmd->add_option("--max-walls", o->max_walls, "Largest number of walls tried")->check(CLI::Range(0, 64))->capture_default_str();
  cmd->add_option("--max-sets", o->max_sets, "Wall sets decided at most (beyond: unknown)")->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_option("-o,--out", o->out, "Write the repaired world (.tilt) to this file");
  add_model_options(cmd, o->model);
  add_goal_options(cmd, o->goal);
  add_limit_options(cmd, o->limits);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  add_world_options(cmd, o->world);
  cmd->callback([o, &run] { run = [o] { return run_repair(*o); }; });
}

}  // namespace tilt::cli
