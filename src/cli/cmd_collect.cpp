// `tiltlab collect WORLD`: a plan that collects the swarm (SPEC.md "Goals"), by the paper's
// BFS (Alg. 1), the exact solver, the paper's CollectAB (Alg. 2, five pair choices), the
// fast greedy or the thorough beam search, Theorem 4 for large particles with a sticky
// target, or `auto` (exact when the world is small enough to finish, greedy otherwise;
// the JSON note says which and why). Every plan printed has been replayed by the
// independent validator first (`verified: true`); a plan that fails it is an internal error
// (exit 2). Exit 0: a collecting plan was found; 20: proven not collectable; 30: a limit
// stopped the search without a plan.
#include <fstream>
#include <iostream>
#include <memory>

#include "checkers/plan_validator.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/analysis/pair_graph.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/plan/beam.hpp"
#include "tilt/plan/bfs.hpp"
#include "tilt/plan/collect_ab.hpp"
#include "tilt/plan/exact_search.hpp"
#include "tilt/plan/greedy.hpp"
#include "tilt/plan/plan_shortening.hpp"
#include "tilt/plan/sticky_target.hpp"

// `tiltlab collect WORLD`: a plan that collects the swarm (SPEC.md "Goals"), by the paper's
// BFS (Alg. 1), the exact solver, the paper's CollectAB (Alg. 2, five pair choices), the
// fast greedy or the thorough beam search, Theorem 4 for large particles with a sticky
// target, or `auto`. The policy lives in the library (tilt/plan/collect.hpp); this file
// parses options, makes the request, calls it and prints. Every plan printed has been
// replayed by the independent validator (`verified: true`). Exit 0: a collecting plan was
// found; 20: proven not collectable; 30: a limit stopped the search without a plan.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/io/file_io.hpp"
#include "tilt/plan/anytime.hpp"
#include "tilt/plan/collect.hpp"

namespace tilt::cli {
namespace {

struct CollectCliOptions {
  std::string path;
  std::string algorithm = "auto";
  std::string strategy;
  std::uint64_t seed = 1;
  std::size_t width = 0;
  std::string cell;
  std::uint32_t max_horizon = 0;
  unsigned threads = 0;
  bool json = false;
  std::string plan_out;
  std::optional<double> evaluate_slip;
  std::uint64_t trials = 1000;
  Limits limits;
  WorldOptions world;
  ModelOptions model;
  GoalOptions goal;
};

int run_collect(const CollectCliOptions& o) {
  Limits limits = o.limits;
  limits.max_horizon = o.max_horizon;
  const Budget budget = command_budget(limits);  // from the start: reading the world counts against the limits
  const Budget::Scope scope(budget);
  const World w = load_world(o.path, o.world);
  const Model model = o.model.model(w);
  plan::CollectRequest q;
  q.algorithm = *plan::parse_algorithm(o.algorithm);
  q.strategy = o.strategy;
  q.seed = o.seed;
  q.width = o.width;
  q.threads = o.threads;
  q.allow_loss = o.goal.loss();
  q.ignore_sensitive = o.goal.ignore_sensitive;
  q.evaluate_slip = o.evaluate_slip;
  q.slip_trials = o.trials;
  if (!o.cell.empty()) {
    if (model.large()) throw InputError("--cell", 0, 0, "--cell applies to small particles");
    q.cell = parse_cell(w, o.cell, "--cell");
  }
  const auto r = plan::collect(w, model, q, budget);
  if (!o.plan_out.empty() && r.has_plan) write_text_file(o.plan_out, "--plan-out", to_string(r.plan) + "\n");
  const int code = r.has_plan ? exit_ok : (r.status == plan::Status::Infeasible ? exit_no : exit_unknown);
  nlohmann::json j;
  j["world"] = o.path;
  j.update(plan::to_json(r, w));
  if (o.model.conflict(w)) j["note"] = o.model.conflict_note(w) + (r.note.empty() ? "" : "; " + r.note);
  if (o.json) {
    print_json(j);
  } else {
    print_text(j, {"algorithm", "strategy", "status", "stop_reason", "plan", "length", "optimal", "lower_bound",
                   "lower_bound_method", "ratio_to_lower_bound", "upper_bounds", "nodes_expanded", "peak_memory_mb", "seconds", "verified", "lost", "note"});
    if (r.slip) {
      std::cout << "slip: " << slip_line(*r.slip) << "\n";
      io::finish_stdout();
    }
  }
  return code;
}

}  // namespace

void add_collect(CLI::App& app, Runner& run) {
  auto o = std::make_shared<CollectCliOptions>();
  auto* cmd = app.add_subcommand("collect", "Find a plan that collects the swarm (verified by the independent validator)");
  cmd->add_option("WORLD", o->path, "World file (.tilt, .map, .pbm, .pgm, .png)")->required();
  cmd->add_option("--algorithm", o->algorithm,
                  "auto (exact seeded with greedy on worlds of at most " + std::to_string(plan::auto_exact_cells) +
                      " free cells, else greedy), bfs (paper Alg. 1), exact, collect_ab (paper Alg. 2), "
                      "greedy (fast), beam (thorough), sticky (Theorem 4, large particles), scale (no quadratic tables: "
                      "worlds of 10^5-10^6 cells, small particles, discrete moves)")
      ->check(CLI::IsMember({"auto", "bfs", "exact", "collect_ab", "greedy", "beam", "sticky", "scale"}))
      ->capture_default_str();
  cmd->add_option("--strategy", o->strategy,
                  "collect_ab: closest, furthest, connect_to_first (default), random, first_to_last; "
                  "greedy: backward (default), eppstein, rate");
  cmd->add_option("--seed", o->seed, "Seed of the random pair choice (collect_ab) and of the slip trials (--evaluate-slip)")->check(integer_in(0, std::numeric_limits<std::uint64_t>::max()))->capture_default_str();
  cmd->add_option("--width", o->width, "Beam width (greedy backward: 12 on grids of 20,480 cells or more, up to 1000 on smaller ones; beam: 3000)")->check(integer_in(1, 1000000));
  cmd->add_option("--cell", o->cell, "Small particles: collect on this cell X,Y");
  cmd->add_option("--max-horizon", o->max_horizon, "Return no plan longer than this, for every algorithm (0 = no limit)")
      ->check(integer_in(0, std::numeric_limits<std::uint32_t>::max()))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Exact search, small particles: threads (0 = one per core); the result does not depend on it")
      ->check(integer_in(0, 64))
      ->capture_default_str();
  add_model_options(cmd, o->model);
  add_goal_options(cmd, o->goal);
  add_limit_options(cmd, o->limits);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_option("--plan-out", o->plan_out, "Write the plan (one line of move letters) to this file");
  cmd->add_option("--evaluate-slip", o->evaluate_slip,
                  "After the plan is found and verified, estimate its collection probability when each particle fails "
                  "to move with probability P at every command (as simulate --slip)")
      ->check(real_in(0.0, 1.0));
  cmd->add_option("--trials", o->trials, "--evaluate-slip: number of random trials")->check(integer_in(1, 100000000))->capture_default_str();
  add_world_options(cmd, o->world);
  cmd->footer("Without --max-seconds, auto gives its exact stage " + std::to_string(static_cast<int>(plan::auto_exact_seconds)) +
              " s and beam (the anytime thorough planner) improves its plan for " +
              std::to_string(static_cast<int>(plan::thorough_default_seconds)) +
              " s; every other algorithm runs until it finishes or another limit stops it. Ctrl-C stops the search "
              "and prints the best plan found. JSON fields: docs/json.md.");
  cmd->callback([o, &run] { run = [o] { return run_collect(*o); }; });
}

}  // namespace tilt::cli
