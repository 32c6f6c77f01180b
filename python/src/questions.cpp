// The questions: analyze, smt, reduce / verify, generate, check bounds / worst (and
// collect, through plan::collect). Each runs the library call off the GIL (Ctrl-C stops
// it), replays every plan with the independent validator as the program does, and returns
// the program's --json object as a dict. Where the program builds that object in
// src/cli/cmd_*.cpp, the same fields are built here from the library's result.
#include <algorithm>
#include <cstdio>

#include "binding.hpp"
#include "checkers/check_questions.hpp"
#include "checkers/reduction_verifier.hpp"
#include "reductions/certificates.hpp"
#include "reductions/dimacs.hpp"
#include "reductions/sat_to_tilt.hpp"
#include "reductions/world_search.hpp"
#include "tilt/analysis/decide.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/limit_ranges.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/collect.hpp"
#include "tilt/plan/repair.hpp"
#include "tilt/smt/question.hpp"
#include "tilt/smt/cnf_solver.hpp"

namespace tilt::python {
namespace {

// The limits as keywords, under the program's ranges for them (limit_ranges.hpp).
Limits make_limits(std::uint64_t max_nodes, std::uint64_t max_memory_mb, double max_seconds, std::uint32_t max_horizon = 0) {
  if (!(max_seconds >= 0 && max_seconds <= max_seconds_accepted)) {
    char got[32];
    std::snprintf(got, sizeof got, "%g", max_seconds);
    throw InputError("max_seconds", 0, 0, std::string("expected a number from 0 to 1000000000, got ") + got);
  }
  if (max_memory_mb > max_memory_mb_accepted)
    throw InputError("max_memory_mb", 0, 0, "expected an integer from 0 to " + std::to_string(max_memory_mb_accepted) +
                                                ", got " + std::to_string(max_memory_mb));
  return Limits{max_nodes, max_memory_mb, max_seconds, max_horizon};
}


// ------------------------------------------------------------------ analyze, collect

// `--allow-loss K|all` as a keyword: None or an integer >= 0, or "all".
std::size_t loss_keyword(const py::object& allow_loss) {
  if (allow_loss.is_none()) return 0;
  if (py::isinstance<py::str>(allow_loss)) {
    if (allow_loss.cast<std::string>() == "all") return any_loss;
  } else if (py::isinstance<py::int_>(allow_loss) && !py::isinstance<py::bool_>(allow_loss)) {
    const auto v = allow_loss.cast<long long>();
    if (v >= 0) return static_cast<std::size_t>(v);
  }
  throw InputError("allow_loss", 0, 0, "expected a number of particles (>= 0) or 'all', got " + py::repr(allow_loss).cast<std::string>());
}

// The goal's keywords: allow_loss, ignore_sensitive (as --allow-loss, --ignore-sensitive).
Goal goal_keywords(const World& w, const py::object& allow_loss, bool ignore_sensitive) {
  Goal g;
  g.allow_loss = loss_keyword(allow_loss);
  if (g.allow_loss && w.exits().empty()) throw InputError("allow_loss", 0, 0, "the world has no exit cells");
  g.ignore_sensitive = ignore_sensitive;
  return g;
}

// `tiltlab analyze --json`: analysis::decide, the program's own call.
py::object analyze(const PyWorld& pw, const Model& model, std::uint64_t max_nodes, std::uint64_t max_memory_mb,
                   double max_seconds, const py::object& allow_loss, bool ignore_sensitive, const py::object& progress) {
  const Limits limits = make_limits(max_nodes, max_memory_mb, max_seconds);
  const Goal goal = goal_keywords(pw.world, allow_loss, ignore_sensitive);
  const nlohmann::json j = run_interruptible(
      [&](const std::atomic<bool>& stop) {
        const auto d = timed([&] { return analysis::decide(pw.world, model, Budget(limits, &stop), goal); });
        nlohmann::json j;
        j["world"] = pw.name;
        j.update(analysis::to_json(d, pw.world));
        return j;
      },
      progress);
  return to_python(j);
}

// `tiltlab collect --json`: plan::collect, the program's own call.
py::object collect(const PyWorld& pw, const std::string& algorithm, const std::optional<std::string>& strategy,
                   std::uint64_t seed, std::size_t width, const py::object& cell, std::uint32_t max_horizon,
                   unsigned threads, const Model& model, std::uint64_t max_nodes, std::uint64_t max_memory_mb,
                   double max_seconds, const py::object& allow_loss, bool ignore_sensitive,
                   std::optional<double> evaluate_slip, std::uint64_t trials, const py::object& progress) {
  plan::CollectRequest q;
  const Goal goal = goal_keywords(pw.world, allow_loss, ignore_sensitive);
  q.allow_loss = goal.allow_loss;
  q.ignore_sensitive = goal.ignore_sensitive;
  q.evaluate_slip = evaluate_slip;
  q.slip_trials = trials;
  const auto a = plan::parse_algorithm(algorithm);
  if (!a) throw InputError("algorithm", 0, 0, "unknown algorithm '" + algorithm + "' (expected " + plan::algorithm_names() + ")");
  q.algorithm = *a;
  q.strategy = strategy.value_or("");
  q.seed = seed;
  q.width = width;
  q.threads = threads;
  q.progress = false;  // no terminal line from inside Python; progress= is the callback
  if (!cell.is_none()) {
    if (model.large()) throw InputError("cell", 0, 0, "cell applies to small particles");
    q.cell = cell_index(pw.world, cell, "cell");
  }
  const Limits limits = make_limits(max_nodes, max_memory_mb, max_seconds, max_horizon);
  const nlohmann::json j = run_interruptible(
      [&](const std::atomic<bool>& stop) {
        const auto r = timed([&] { return plan::collect(pw.world, model, q, Budget(limits, &stop)); });
        nlohmann::json j;
        j["world"] = pw.name;
        j.update(plan::to_json(r, pw.world));
        return j;
      },
      progress);
  return to_python(j);
}

// `tiltlab repair --json` (without -o: `output` null) and the repaired world, if any.
py::tuple repair(const PyWorld& pw, std::uint32_t max_walls, std::uint64_t seed, const Model& model,
                 std::uint64_t max_nodes, std::uint64_t max_memory_mb, double max_seconds, const py::object& allow_loss,
                 bool ignore_sensitive, const py::object& progress) {
  if (max_walls > 64) throw InputError("max_walls", 0, 0, "expected an integer from 0 to 64, got " + std::to_string(max_walls));
  const Goal goal = goal_keywords(pw.world, allow_loss, ignore_sensitive);
  plan::RepairRequest q;
  q.max_walls = max_walls;
  q.seed = seed;
  q.allow_loss = goal.allow_loss;
  q.ignore_sensitive = goal.ignore_sensitive;
  const Limits limits = make_limits(max_nodes, max_memory_mb, max_seconds);
  auto [j, repaired] = run_interruptible(
      [&](const std::atomic<bool>& stop) {
        const auto r = plan::repair(pw.world, model, q, Budget(limits, &stop));
        nlohmann::json j;
        j["world"] = pw.name;
        j.update(plan::to_json(r, pw.world));
        j["output"] = nullptr;
        return std::make_pair(std::move(j), r.repaired);
      },
      progress);
  py::object world = py::none();
  if (repaired) world = py::cast(PyWorld{std::move(*repaired), pw.name + " (repaired)", {}});
  return py::make_tuple(to_python(j), world);
}

// ------------------------------------------------------------------ smt

// `tiltlab smt --json`: smt::solve and smt::to_json, the program's own calls.
py::object smt(const PyWorld& pw, const std::string& goal_name, const Model& model, const py::object& particle,
               const py::object& cell, const py::object& target, std::uint32_t max_horizon, double max_seconds,
               std::uint64_t max_memory_mb, bool prune, bool want_smt2, const py::object& allow_loss, bool ignore_sensitive,
               const py::object& progress) {
  const World& w = pw.world;
  const auto kind = parse_goal_kind(goal_name);
  if (!kind) throw InputError("goal", 0, 0, "unknown goal '" + goal_name + "' (expected collect, deliver, occupy or reach)");
  smt::SmtRequest q;
  q.goal = *kind;
  if (!cell.is_none()) q.cell = cell_index(w, cell, "cell");
  if (!particle.is_none()) q.particle = cell_index(w, particle, "particle");
  if (!target.is_none()) {
    if (!py::isinstance<PyWorld>(target)) throw InputError("target", 0, 0, "expected a World whose particles are the goal");
    q.target = &target.cast<const PyWorld&>().world;
    q.target_name = target.cast<const PyWorld&>().name;
  }
  q.max_horizon = max_horizon;
  q.allow_loss = loss_keyword(allow_loss);
  q.ignore_sensitive = ignore_sensitive;
  q.prune_repeats = prune;
  q.want_smt2 = want_smt2;
  const Limits limits = make_limits(0, max_memory_mb, max_seconds);
  const nlohmann::json j = run_interruptible(
      [&](const std::atomic<bool>& stop) {
        const smt::SmtResult r = smt::solve(w, model, q, Budget(limits, &stop), pw.name);
        nlohmann::json j = smt::to_json(r);
        j["world"] = pw.name;
        if (want_smt2) j["smt2"] = r.answer.smt2;
        return j;
      },
      progress);
  return to_python(j);
}

// ------------------------------------------------------------------ reduce / verify


// A formula given as a DIMACS path or as clauses (lists of DIMACS literals).
reductions::Cnf formula_of(const py::object& formula, std::optional<int> variables) {
  if (py::isinstance<py::str>(formula)) return reductions::read_dimacs(formula.cast<std::string>());
  reductions::Cnf f;
  try {
    f.clauses = formula.cast<std::vector<std::vector<int>>>();
  } catch (const py::cast_error&) {
    throw InputError("formula", 0, 0, "expected a DIMACS file path or a list of clauses (lists of nonzero integers)");
  }
  int top = 0;
  for (std::size_t c = 0; c < f.clauses.size(); ++c) {
    if (f.clauses[c].empty()) throw InputError("formula", 0, 0, "clause " + std::to_string(c + 1) + " is empty");
    for (int lit : f.clauses[c]) {
      if (lit == 0) throw InputError("formula", 0, 0, "clause " + std::to_string(c + 1) + " has the literal 0");
      top = std::max(top, std::abs(lit));
    }
  }
  f.variables = variables.value_or(top);
  if (f.variables < top) throw InputError("variables", 0, 0, "a literal names a variable above variables=" + std::to_string(f.variables));
  return f;
}

std::string formula_name(const py::object& formula) {
  return py::isinstance<py::str>(formula) ? formula.cast<std::string>() : std::string("<clauses>");
}

// `tiltlab reduce FORMULA [--assignment A] --json` and the gadget world.
py::tuple reduce(const py::object& formula, std::optional<int> variables, const py::object& assignment) {
  using namespace reductions;
  const Cnf f = formula_of(formula, variables);
  const std::string name = formula_name(formula);
  const Reduction r = reductions::reduce(f);
  nlohmann::json j = checkers::reduction_json(r, name);
  if (!assignment.is_none()) {
    Assignment a;
    if (py::isinstance<py::str>(assignment)) {
      a = parse_assignment(assignment.cast<std::string>(), f.variables);
    } else {
      std::string text;
      for (const auto& lit : assignment) text += std::to_string(lit.cast<int>()) + " ";
      a = parse_assignment(text, f.variables);
    }
    j.update(checkers::to_json(checkers::certify_assignment(f, r, a)));
  }
  return py::make_tuple(to_python(j), PyWorld{r.world, "<reduction of " + name + ">", {}});
}

// `tiltlab reduce FORMULA --verify --json`: checkers::verify_reduction, the program's own call.
py::object verify(const py::object& formula, std::optional<int> variables, std::uint64_t max_nodes,
                  std::uint64_t max_memory_mb, double max_seconds, const py::object& progress) {
  const reductions::Cnf f = formula_of(formula, variables);
  const std::string name = formula_name(formula);
  const Limits limits = make_limits(max_nodes, max_memory_mb, max_seconds);
  const nlohmann::json j = run_interruptible(
      [&](const std::atomic<bool>& stop) {
        const reductions::Reduction r = reductions::reduce(f);
        nlohmann::json j = checkers::reduction_json(r, name);
        const auto v = checkers::verify_reduction(f, r, Budget(limits, &stop));
        j.update(checkers::to_json(v));
        if (v.answer == checkers::ReductionVerdict::Answer::Disagree)
          throw std::runtime_error("Z3 says " + v.formula_result + " but the world is " + j["world_result"].get<std::string>() +
                                   "; please report");
        return j;
      },
      progress);
  return to_python(j);
}

// ------------------------------------------------------------------ generate, check

PyWorld generate_world(const std::string& family, int size, std::uint64_t seed, double loops, double density,
                       const std::optional<std::string>& target) {
  if (!generate::is_family(family)) {
    std::string names;
    for (const auto& n : generate::family_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("family", 0, 0, "unknown family '" + family + "' (expected one of " + names + ")");
  }
  generate::FamilyOptions f;
  f.loops = loops;
  f.density = density;
  if (target) {
    const auto t = generate::parse_target_placement(*target);
    if (!t) throw InputError("target", 0, 0, "expected 'none', 'centre', 'random' or 'corner', got '" + *target + "'");
    f.target = t;
  }
  try {
    return {generate::generate(family, size, seed, f), family + " size " + std::to_string(size) + " seed " + std::to_string(seed), {}};
  } catch (const std::invalid_argument& e) {
    throw InputError("size", 0, 0, e.what());
  }
}

// `tiltlab check bounds --json`: checkers::run_bounds and bounds_json, the program's own calls.
py::object check_bounds(const std::vector<std::string>& families, const std::vector<std::string>& checker_list,
                        std::optional<std::pair<int, int>> sizes, int seeds, bool quick, double max_seconds,
                        const py::object& progress) {
  checkers::SweepOptions s;
  s.families = families;
  s.checkers = checker_list;
  if (sizes) {
    if (sizes->first < 1 || sizes->second < sizes->first) throw InputError("sizes", 0, 0, "expected (a, b) with 1 <= a <= b");
    s.min_size = sizes->first, s.max_size = sizes->second;
  }
  s.seeds = seeds;
  s.quick = quick;
  s.limits = make_limits(0, 0, max_seconds);
  const nlohmann::json j = run_interruptible(
      [&](const std::atomic<bool>&) { return checkers::bounds_json(checkers::run_bounds(s), s); }, progress);
  return to_python(j);
}

// `tiltlab check worst --json`: checkers::run_worst and worst_json, with the worst worlds.
py::tuple check_worst(const std::string& objective_name, const std::string& strategy_name, std::pair<int, int> sizes,
                      int iterations, std::uint64_t seed, double exponent, std::uint64_t max_nodes, double max_seconds,
                      const py::object& progress) {
  const auto objective = checkers::parse_worst_objective(objective_name);
  if (!objective) throw InputError("objective", 0, 0, "unknown objective '" + objective_name + "'");
  const auto strategy = plan::parse_pair_strategy(strategy_name);
  if (!strategy) throw InputError("strategy", 0, 0, "unknown pair strategy '" + strategy_name + "'");
  checkers::WorstOptions o;
  o.objective = *objective;
  o.strategy = *strategy;
  o.exponent = exponent;
  o.iterations = iterations;
  o.seed = seed;
  o.limits = make_limits(max_nodes, 0, max_seconds);
  auto [j, worlds] = run_interruptible(
      [&](const std::atomic<bool>&) {
        const checkers::WorstSweep sweep = checkers::run_worst(o, sizes.first, sizes.second);
        std::vector<PyWorld> worlds;
        for (const auto& [side, r] : sweep.rows) {
          if (!r.valid) throw std::runtime_error("the worst world's plan fails validation; please report");
          worlds.push_back({r.world, "worst " + objective_name + " " + std::to_string(side) + "x" + std::to_string(side), {}});
        }
        return std::make_pair(checkers::worst_json(sweep), std::move(worlds));
      },
      progress);
  return py::make_tuple(to_python(j), py::cast(std::move(worlds)));
}

}  // namespace

void bind_questions(py::module_& m) {
  m.def("collect", &collect, py::arg("world"), py::arg("algorithm"), py::arg("strategy"), py::arg("seed"), py::arg("width"),
        py::arg("cell"), py::arg("max_horizon"), py::arg("threads"), py::arg("model"), py::arg("max_nodes"),
        py::arg("max_memory_mb"), py::arg("max_seconds"), py::arg("allow_loss"), py::arg("ignore_sensitive"),
        py::arg("evaluate_slip"), py::arg("trials"), py::arg("progress"));
  m.def("repair", &repair, py::arg("world"), py::arg("max_walls"), py::arg("seed"), py::arg("model"), py::arg("max_nodes"),
        py::arg("max_memory_mb"), py::arg("max_seconds"), py::arg("allow_loss"), py::arg("ignore_sensitive"),
        py::arg("progress"));
  m.def("analyze", &analyze, py::arg("world"), py::arg("model"), py::arg("max_nodes"), py::arg("max_memory_mb"),
        py::arg("max_seconds"), py::arg("allow_loss"), py::arg("ignore_sensitive"), py::arg("progress"));
  m.def("smt", &smt, py::arg("world"), py::arg("goal"), py::arg("model"), py::arg("particle"), py::arg("cell"),
        py::arg("target"), py::arg("max_horizon"), py::arg("max_seconds"), py::arg("max_memory_mb"), py::arg("prune"),
        py::arg("smt2"), py::arg("allow_loss"), py::arg("ignore_sensitive"), py::arg("progress"));
  m.def("reduce", &reduce, py::arg("formula"), py::arg("variables"), py::arg("assignment"));
  m.def("verify", &verify, py::arg("formula"), py::arg("variables"), py::arg("max_nodes"), py::arg("max_memory_mb"),
        py::arg("max_seconds"), py::arg("progress"));
  m.def("generate", &generate_world, py::arg("family"), py::arg("size"), py::arg("seed"), py::arg("loops"),
        py::arg("density"), py::arg("target"));
  m.def("family_names", [] { return generate::family_names(); });
  m.def("check_bounds", &check_bounds, py::arg("families"), py::arg("checkers"), py::arg("sizes"), py::arg("seeds"),
        py::arg("quick"), py::arg("max_seconds"), py::arg("progress"));
  m.def("checker_names", [] { return checkers::checker_names(); });
  m.def("_last_search_seconds", [] { return last_search_seconds.load(); },
        "Seconds the last analyze/collect library call took (for bench/python_overhead.py)");
  m.def("check_worst", &check_worst, py::arg("objective"), py::arg("strategy"), py::arg("sizes"), py::arg("iterations"),
        py::arg("seed"), py::arg("exponent"), py::arg("max_nodes"), py::arg("max_seconds"), py::arg("progress"));
}

}  // namespace tilt::python
