// `tiltlab analyze WORLD [--model] [--particles] [limits] [--json]`: can the world's
// particles be collected, and if not, why (tilt/analysis/verdict.hpp, docs/theory.md).
// Prints the verdict, a machine-readable reason, the witness (cells and regions, in words
// and JSON) and the facts used. Exit 10 collectable, 20 not collectable, 30 unknown. A plan
// found by the configuration search is printed only after the independent validator
// (checkers/) has replayed it; `verified` is its answer.
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/analysis/decide.hpp"
#include "tilt/core/cell_text.hpp"

namespace tilt::cli {
namespace {

struct AnalyzeOptions {
  std::string path;
  WorldOptions world;
  ModelOptions model;
  Limits limits;
  bool json = false;
  bool full_regions = false;
  GoalOptions goal;
};

int analyze_command(const AnalyzeOptions& o) {
  // From the start: reading the world counts against the limits (memory: the default when none is given).
  Limits limits = o.limits;
  if (!limits.max_memory_mb) limits.max_memory_mb = default_memory_mb;
  const Budget budget = command_budget(limits);
  const Budget::Scope scope(budget);
  const World w = load_world(o.path, o.world);
  const Model model = o.model.model(w);
  Goal goal;
  goal.allow_loss = o.goal.loss();
  goal.ignore_sensitive = o.goal.ignore_sensitive;
  const analysis::Decision d = analysis::decide(w, model, budget, goal);
  const analysis::Analysis& a = d.analysis;
  const int code = exit_for(a.verdict);
  nlohmann::json j;
  j["world"] = o.path;
  j.update(analysis::to_json(d, w));
  if (o.model.conflict(w)) j["note"] = o.model.conflict_note(w);
  if (o.json) {
    print_json(j);
    return code;
  }
  std::cout << "verdict: " << to_string(a.verdict) << "\n"
            << "answer: " << analysis::answer_word(a.verdict) << "\n"
            << "reason: " << to_string(a.reason) << "\n"
            << "explanation: " << a.explanation << "\n"
            << "model: " << to_string(model.move) << " " << to_string(model.size) << (d.sticky ? " sticky" : "")
            << "\n";
  if (!a.witness_cells.empty()) {
    std::cout << "witness_cells:";
    for (auto c : a.witness_cells) std::cout << " " << coordinates(w, c);
    std::cout << "\n";
  }
  constexpr std::size_t shown = 40;
  for (std::size_t r = 0; r < a.witness_regions.size(); ++r) {
    const auto& reg = a.witness_regions[r];
    std::cout << "witness_region " << r + 1 << " (" << reg.size() << " cells):";
    for (std::size_t k = 0; k < reg.size() && (o.full_regions || k < shown); ++k) std::cout << " " << coordinates(w, reg[k]);
    if (!o.full_regions && reg.size() > shown) std::cout << " ... (--full-regions lists all)";
    std::cout << "\n";
  }
  print_text(j, {"plan", "length", "verified", "stop_reason", "lower_bound", "lower_bound_method"});
  for (const auto& [k, v] : j["facts"].items())
    if (!v.is_null() && k != "particles") std::cout << k << ": " << (k == "seconds" ? format_seconds(v.get<double>()) : v.dump()) << "\n";
  if (!j["note"].get<std::string>().empty()) std::cout << "note: " << j["note"].get<std::string>() << "\n";
  return code;
}

}  // namespace

void add_analyze(CLI::App& app, Runner& run) {
  auto o = std::make_shared<AnalyzeOptions>();
  auto* cmd = app.add_subcommand(
      "analyze",
      "Decide whether the particles can be collected; give the reason and a witness (exit 10 yes, 20 no, 30 unknown)");
  cmd->add_option("WORLD", o->path, "World file (.tilt, .map, .pbm, .pgm, .png)")->required();
  add_model_options(cmd, o->model);
  add_limit_options(cmd, o->limits, default_memory_mb);
  add_world_options(cmd, o->world);
  add_goal_options(cmd, o->goal);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_flag("--full-regions", o->full_regions, "Text output: list every cell of the witness regions");
  cmd->footer("Criteria and their soundness: docs/theory.md. JSON fields: docs/json.md.");
  cmd->callback([o, &run] { run = [o] { return analyze_command(*o); }; });
}

}  // namespace tilt::cli
