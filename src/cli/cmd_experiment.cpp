// `tiltlab experiment paper [--out DIR] [--quick]`: the paper's experiments
// (tilt/experiments/paper.hpp) on the worlds in ../shared, or on generated stand-ins when
// that folder is absent.
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/experiments/paper.hpp"

#ifndef TILT_SHARED_DIR
#define TILT_SHARED_DIR ""
#endif

namespace fs = std::filesystem;

namespace tilt::cli {
namespace {

struct ExperimentOptions {
  std::string name;
  std::string out = "experiment-paper";
  std::string shared;
  bool quick = false;
  bool quiet = false;
  bool json = false;
  bool no_png = false;
  double seconds_per_run = 0;  // 0: the mode's default
  std::uint64_t seed = 1;
  UnitCliOptions units;
};

// --shared, else $TILT_SHARED_DIR, ../shared or the build's shared folder when it has worlds/.
std::optional<std::string> find_shared(const ExperimentOptions& o) {
  std::vector<std::string> candidates;
  if (!o.shared.empty()) return o.shared;  // run_paper refuses one without worlds/
  if (const char* env = std::getenv("TILT_SHARED_DIR")) candidates.push_back(env);
  candidates.push_back("../shared");
  candidates.push_back(TILT_SHARED_DIR);
  for (const auto& c : candidates)
    if (!c.empty() && fs::is_directory(fs::path(c) / "worlds")) return c;
  return std::nullopt;
}

int experiment(const ExperimentOptions& o) {
  if (o.name != "paper") throw InputError("NAME", 0, 0, "unknown experiment '" + o.name + "' (known: paper)");
  set_progress_quiet(o.quiet || progress_quiet());
  experiments::PaperRequest q;
  q.out = o.units.units_out.empty() ? o.out : "";  // a shard writes only its units file
  q.shared = find_shared(o);
  q.quick = o.quick;
  q.png = !o.no_png;
  q.seconds_per_run = o.seconds_per_run;
  q.seed = o.seed;
  auto units = o.units.options();
  units.progress = true;  // units done/total while they run in children or on ranks (not with --quiet)
  const auto r = run_units([&] {
    return experiments::run_paper(q, command_budget({}), experiments::unit_map(units, "experiment paper", experiments::paper_settings(q)));
  });
  if (!r) return exit_ok;
  if (o.json) {
    print_json(r->to_json(q));
  } else {
    std::ostringstream secs;
    secs << std::fixed << std::setprecision(1) << r->seconds;
    std::cout << "wrote tables and figures to " << r->out << " (" << r->runs << " planner runs, " << secs.str()
              << " s); see " << r->summary << "\n";
  }
  return exit_ok;
}

}  // namespace

void add_experiment(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ExperimentOptions>();
  auto* cmd = app.add_subcommand("experiment", "Rerun the paper's experiments and write tables and figures beside its numbers");
  cmd->add_option("NAME", o->name, "Which experiment: paper")->required();
  cmd->add_option("--out", o->out, "Folder for the CSV/Markdown tables, SVG/PNG figures and summary.md")->capture_default_str();
  cmd->add_option("--shared", o->shared, "Folder with worlds/ (default: $TILT_SHARED_DIR, ../shared, the build's shared folder)");
  cmd->add_flag("--quick", o->quick, "Small versions of every experiment (seconds, not minutes): lower limits, a smaller leaf");
  cmd->add_option("--max-seconds", o->seconds_per_run, "Time limit per planner run (default 300, --quick 10)")
      ->check(real_in(0, max_seconds_option));
  cmd->add_option("--seed", o->seed, "Seed of the random pair rule")->check(integer_in(0, std::numeric_limits<std::uint64_t>::max()))->capture_default_str();
  add_unit_options(cmd, o->units, "Units (one map's runs, or one pair rule on one leaf) at once, each in its own process");
  cmd->add_flag("--no-png", o->no_png, "Write SVG figures only");
  cmd->add_flag("--quiet", o->quiet, "No progress line on stderr");
  cmd->add_flag("--json", o->json, "Print one JSON object with the headline numbers");
  cmd->callback([o, &run] { run = [o] { return experiment(*o); }; });
}

}  // namespace tilt::cli
