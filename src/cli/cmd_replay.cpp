// `tiltlab replay WORLD --plan SEQ|--plan-file F -o page.html`: one self-contained HTML
// page animating the plan (play, pause, step, speed), whose own simulator is checked
// against tiltlab's trace embedded in the page.
#include <filesystem>
#include <iostream>

#include "checkers/plan_validator.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/render/plan_file.hpp"
#include "tilt/render/replay_page.hpp"

namespace tilt::cli {
namespace {

struct ReplayCmdOptions {
  std::string path, output, plan, plan_file, title;
  WorldOptions world;
  ModelOptions model;
  bool json = false;
};

constexpr std::size_t max_steps = 2'000'000;
constexpr double validate_budget = 2e8;

int replay_cmd(const ReplayCmdOptions& o) {
  const World w = load_world(o.path, o.world);
  const Model model = o.model.model(w);
  if (o.plan.empty() && o.plan_file.empty()) throw InputError("--plan", 0, 0, "give the commands with --plan or --plan-file");
  Plan plan = o.plan_file.empty() ? parse_plan(o.plan, w.dimensions(), "--plan") : render::read_plan_file(o.plan_file, w.dimensions());
  if (plan.size() > max_steps)
    throw InputError("--plan", 0, 0, "plan of " + std::to_string(plan.size()) + " commands is too long for a page (at most " +
                                         std::to_string(max_steps) + ")");
  render::ReplayOptions r;
  r.title = o.title.empty() ? "tiltlab replay: " + std::filesystem::path(o.path).filename().string() : o.title;
  r.source = o.path;
  const render::ReplayTrace trace = render::replay_trace(w, model, plan, 0);
  render::write_replay(o.output, w, model, plan, r);
  std::optional<checkers::Validation> v;
  const double cost = static_cast<double>(w.particles().size()) * (model.large() ? static_cast<double>(w.particles().size()) : 1.0) *
                        static_cast<double>(std::max<std::size_t>(plan.size(), 1)) *
                      (model.maximal() ? std::max({w.width(), w.height(), w.layers()}) : 1);
  if (cost <= validate_budget) v = checkers::validate(w, model, plan, Goal{});
  if (o.json) {
    nlohmann::json j;
    j["world"] = o.path;
    j["output"] = o.output;
    j["steps"] = plan.size();
    j["plan"] = to_string(plan);
    j["length"] = plan.size();
    j["unique"] = trace.unique.back();
    j["delivered"] = trace.delivered.back();
    j["bytes"] = std::filesystem::file_size(o.output);
    if (v) j["collected"] = v->ok;
    j["verified"] = v.has_value();
    print_json(j);
  } else {
    std::cout << "wrote " << o.output << " (" << plan.size() << " steps, final unique " << trace.unique.back() << ")\n";
    if (v) std::cout << "collected: " << (v->ok ? "yes" : "no") << " (checked by the reference simulator)\n";
  }
  return exit_ok;
}

}  // namespace

void add_replay(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ReplayCmdOptions>();
  auto* cmd = app.add_subcommand("replay", "Write one self-contained HTML page that animates a plan");
  cmd->add_option("WORLD", o->path, "World file (.tilt, .map, .pbm, .pgm, .png)")->required();
  cmd->add_option("-o,--output", o->output, "Page to write (page.html)")->required();
  auto* p = cmd->add_option("--plan", o->plan, "Commands to replay, e.g. ulldr");
  cmd->add_option("--plan-file", o->plan_file, "File with the commands (whitespace and ';' comment lines allowed)")
      ->excludes(p);
  cmd->add_option("--title", o->title, "Page title");
  add_model_options(cmd, o->model);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  add_world_options(cmd, o->world);
  cmd->callback([o, &run] { run = [o] { return replay_cmd(*o); }; });
}

}  // namespace tilt::cli
