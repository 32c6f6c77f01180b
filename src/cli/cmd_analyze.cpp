// `tiltlab analyze WORLD [--model] [--particles] [limits] [--json]`: can the world's
// particles be collected, and if not, why (tilt/analysis/verdict.hpp, docs/theory.md).
// Prints the verdict, a machine-readable reason, the witness (cells and regions, in words
// and JSON) and the facts used. Exit 10 collectable, 20 not collectable, 30 unknown. A plan
// found by the configuration search is printed only after the independent validator
// (checkers/) has replayed it; `verified` is its answer.
#include <iostream>

#include "checkers/plan_validator.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/analysis/verdict.hpp"

namespace tilt::cli {
namespace {

/// Memory limit used when --max-memory-mb is not given (the pair graph and the search
/// stop by themselves below it instead of being killed by the system).
constexpr std::uint64_t default_memory_mb = 2048;

struct AnalyzeOptions {
  std::string path;
  WorldOptions world;
  ModelOptions model;
  Limits limits;
  bool json = false;
  bool full_regions = false;
};

std::string cell_words(const World& w, std::int32_t i) {
  const Cell c = w.cell(i);
  std::string s = std::to_string(c.x);
  s.append(",").append(std::to_string(c.y));
  if (w.dimensions() == 3) s.append(",").append(std::to_string(c.z));
  return s;
}

nlohmann::json facts_json(const analysis::Facts& f) {
  nlohmann::json j;
  j["free_cells"] = f.free_cells;
  j["particles"] = f.particles;
  j["components"] = f.components;
  j["particle_components"] = f.particle_components;
  auto opt = [&](const char* k, const auto& v) { j[k] = v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  opt("sccs", f.sccs);
  opt("closed_classes", f.closed_classes);
  opt("occupied_closed_classes", f.occupied_closed_classes);
  j["pair_graph_built"] = f.pair_graph_built;
  opt("pair_graph_bytes_needed", f.pair_graph_bytes_needed);
  opt("pairs", f.pairs);
  opt("mergeable_pairs", f.mergeable_pairs);
  opt("unmergeable_pairs", f.unmergeable_pairs);
  opt("max_merge_distance", f.max_merge_distance);
  opt("initial_pairs_mergeable", f.initial_pairs_mergeable);
  opt("reachable_pairs", f.reachable_pairs);
  opt("reachable_pairs_mergeable", f.reachable_pairs_mergeable);
  opt("every_configuration_collectable", f.every_configuration_collectable);
  opt("merge_lower_bound", f.merge_lower_bound);
  opt("configurations", f.configurations);
  j["seconds"] = f.seconds;
  return j;
}

int analyze_command(const AnalyzeOptions& o, bool memory_given) {
  const World w = load_world(o.path, o.world);
  const Model model = o.model.model();
  Limits limits = o.limits;
  if (!memory_given) limits.max_memory_mb = default_memory_mb;
  const analysis::Analysis a = analysis::analyze(w, model, limits);

  std::optional<bool> verified;
  if (a.plan) {
    const auto v = checkers::validate(w, model, *a.plan, Goal{});
    verified = v.ok;
    if (!v.ok) throw std::runtime_error("the analysis found a plan that the validator rejects: " + v.reason);
  }
  const int code = a.verdict == analysis::Verdict::Collectable      ? exit_yes
                   : a.verdict == analysis::Verdict::NotCollectable ? exit_no
                                                                    : exit_unknown;
  const bool sticky = model.sticky && !w.targets().empty();
  if (o.json) {
    nlohmann::json j;
    j["world"] = o.path;
    j["model"] = std::string(to_string(model.move));
    j["particles"] = std::string(to_string(model.size));
    j["sticky"] = sticky;
    j["verdict"] = std::string(to_string(a.verdict));
    j["reason"] = std::string(to_string(a.reason));
    j["explanation"] = a.explanation;
    nlohmann::json cells = nlohmann::json::array(), regions = nlohmann::json::array();
    for (auto c : a.witness_cells) cells.push_back(cell_json(w, c));
    for (const auto& r : a.witness_regions) {
      nlohmann::json region = nlohmann::json::array();
      for (auto c : r) region.push_back(cell_json(w, c));
      regions.push_back(std::move(region));
    }
    j["witness"] = {{"cells", cells}, {"regions", regions}};
    j["plan"] = a.plan ? nlohmann::json(to_string(*a.plan)) : nlohmann::json(nullptr);
    j["plan_length"] = a.plan ? nlohmann::json(a.plan->size()) : nlohmann::json(nullptr);
    j["verified"] = verified ? nlohmann::json(*verified) : nlohmann::json(nullptr);
    j["limits"] = {{"max_nodes", limits.max_nodes},
                   {"max_memory_mb", limits.max_memory_mb},
                   {"max_seconds", limits.max_seconds}};
    j["facts"] = facts_json(a.facts);
    print_json(j);
    return code;
  }
  std::cout << "verdict: " << to_string(a.verdict) << "\n"
            << "reason: " << to_string(a.reason) << "\n"
            << "explanation: " << a.explanation << "\n"
            << "model: " << to_string(model.move) << " " << to_string(model.size) << (sticky ? " sticky" : "")
            << "\n";
  if (!a.witness_cells.empty()) {
    std::cout << "witness_cells:";
    for (auto c : a.witness_cells) std::cout << " " << cell_words(w, c);
    std::cout << "\n";
  }
  constexpr std::size_t shown = 40;
  for (std::size_t r = 0; r < a.witness_regions.size(); ++r) {
    const auto& reg = a.witness_regions[r];
    std::cout << "witness_region " << r + 1 << " (" << reg.size() << " cells):";
    for (std::size_t k = 0; k < reg.size() && (o.full_regions || k < shown); ++k) std::cout << " " << cell_words(w, reg[k]);
    if (!o.full_regions && reg.size() > shown) std::cout << " ... (--full-regions lists all)";
    std::cout << "\n";
  }
  if (a.plan) {
    std::cout << "plan: " << (a.plan->empty() ? std::string("(empty)") : to_string(*a.plan)) << " (" << a.plan->size() << " commands)\n"
              << "verified: " << (*verified ? "true" : "false") << "\n";
  }
  const nlohmann::json f = facts_json(a.facts);
  for (const auto& [k, v] : f.items())
    if (!v.is_null()) std::cout << k << ": " << v.dump() << "\n";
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
  add_limit_options(cmd, o->limits);
  add_world_options(cmd, o->world);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_flag("--full-regions", o->full_regions, "Text output: list every cell of the witness regions");
  cmd->footer("Without --max-memory-mb, analyze limits its storage to " + std::to_string(default_memory_mb) +
              " MiB. Criteria and their soundness: docs/theory.md.");
  cmd->callback([o, cmd, &run] {
    const bool memory_given = cmd->count("--max-memory-mb") > 0;
    run = [o, memory_given] { return analyze_command(*o, memory_given); };
  });
}

}  // namespace tilt::cli
