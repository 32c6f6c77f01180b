// The questions: analyze, smt, reduce / verify, generate, check bounds / worst (and
// collect, through plan::collect). Each runs the library call off the GIL (Ctrl-C stops
// it), replays every plan with the independent validator as the program does, and returns
// the program's --json object as a dict. Where the program builds that object in
// src/cli/cmd_*.cpp, the same fields are built here from the library's result.
#include <algorithm>

#include "binding.hpp"
#include "checkers/bound_checkers.hpp"
#include "checkers/plan_validator.hpp"
#include "checkers/reduction_verifier.hpp"
#include "checkers/worst_search.hpp"
#include "reductions/certificates.hpp"
#include "reductions/dimacs.hpp"
#include "reductions/sat_to_tilt.hpp"
#include "reductions/world_search.hpp"
#include "tilt/analysis/decide.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/collect.hpp"
#include "tilt/smt/bounded_planner.hpp"
#include "tilt/smt/cnf_solver.hpp"

namespace tilt::python {
namespace {

Limits make_limits(std::uint64_t max_nodes, std::uint64_t max_memory_mb, double max_seconds, std::uint32_t max_horizon = 0) {
  if (!(max_seconds >= 0)) throw InputError("max_seconds", 0, 0, "expected max_seconds >= 0");
  return Limits{max_nodes, max_memory_mb, max_seconds, max_horizon};
}


// ------------------------------------------------------------------ analyze, collect

// `tiltlab analyze --json`: analysis::decide, the program's own call.
py::object analyze(const PyWorld& pw, const Model& model, std::uint64_t max_nodes, std::uint64_t max_memory_mb,
                   double max_seconds, const py::object& progress) {
  const Limits limits = make_limits(max_nodes, max_memory_mb, max_seconds);
  const nlohmann::json j = run_interruptible(
      [&](const std::atomic<bool>& stop) {
        const auto d = timed([&] { return analysis::decide(pw.world, model, Budget(limits, &stop)); });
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
                   double max_seconds, const py::object& progress) {
  plan::CollectRequest q;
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

// ------------------------------------------------------------------ smt

// `tiltlab smt --json` (built in src/cli/cmd_smt.cpp).
py::object smt(const PyWorld& pw, const std::string& goal_name, const Model& model, const py::object& particle,
               const py::object& cell, const py::object& target, std::uint32_t max_horizon, double max_seconds,
               std::size_t max_memory_mb, bool prune, bool want_smt2, const py::object& progress) {
  World w = pw.world;
  const auto kind = parse_goal_kind(goal_name);
  if (!kind) throw InputError("goal", 0, 0, "unknown goal '" + goal_name + "' (expected collect, deliver, occupy or reach)");
  if (!(max_seconds >= 0)) throw InputError("max_seconds", 0, 0, "expected max_seconds >= 0");
  Goal goal;
  goal.kind = *kind;
  if (!cell.is_none()) {
    if (*kind != GoalKind::Collect && *kind != GoalKind::Occupy)
      throw InputError("cell", 0, 0, "cell applies to goal 'collect' (small particles) and 'occupy'");
    goal.cell = cell_index(w, cell, "cell");
  }
  if (*kind == GoalKind::Occupy && !goal.cell) throw InputError("cell", 0, 0, "goal 'occupy' needs cell=(x, y)");
  if (!particle.is_none()) {
    if (*kind != GoalKind::Deliver) throw InputError("particle", 0, 0, "particle applies to goal 'deliver'");
    const auto i = cell_index(w, particle, "particle");
    if (!w.initial().test(static_cast<std::size_t>(i))) throw InputError("particle", 0, 0, "that cell holds no particle");
    w.set_designated(i);
  }
  if (*kind == GoalKind::Deliver) {
    if (!w.designated())
      throw InputError(pw.name, 0, 0, "goal 'deliver' needs a designated particle: particle=(x, y) or a '; deliver X,Y' line");
    if (w.targets().empty()) throw InputError(pw.name, 0, 0, "goal 'deliver' needs target cells (T or *) in the world");
  }
  if (*kind == GoalKind::Reach) {
    if (target.is_none()) throw InputError("target", 0, 0, "goal 'reach' needs target= (a World whose particles are the goal)");
    if (!py::isinstance<PyWorld>(target)) throw InputError("target", 0, 0, "expected a World whose particles are the goal");
    const World& t = target.cast<const PyWorld&>().world;
    if (t.width() != w.width() || t.height() != w.height() || t.layers() != w.layers())
      throw InputError("target", 0, 0, "the goal world's size differs from the world's");
    Bitset config(static_cast<std::size_t>(w.grid_size()));
    for (auto i : t.particles()) {
      if (!w.is_free(i)) throw InputError("target", 0, 0, "a goal particle sits on an obstacle of the world");
      config.set(static_cast<std::size_t>(i));
    }
    goal.configuration = std::move(config);
  } else if (!target.is_none()) {
    throw InputError("target", 0, 0, "target applies to goal 'reach'");
  }
  smt::SmtOptions so;
  so.model = model;
  so.goal = goal;
  so.designated = w.designated();
  so.max_horizon = max_horizon;
  so.max_seconds = max_seconds;
  so.max_memory_mb = max_memory_mb;
  so.prune_repeats = prune;
  so.want_smt2 = want_smt2;
  const nlohmann::json j = run_interruptible(
      [&](const std::atomic<bool>& stop) {
        const smt::SmtAnswer a = smt::solve_bounded(w, so);
        bool verified = false;
        if (a.status == smt::SmtStatus::Found) {
          const auto v = checkers::validate(w, model, a.plan, goal);
          verified = v.ok;
          if (!verified || !a.engine_replay_ok)
            throw std::runtime_error("Z3's plan " + to_string(a.plan) + " fails validation (" + v.reason + "); please report");
        }
        const Engine engine(w, model);
        nlohmann::json j;
        j["world"] = pw.name;
        j["goal"] = goal_name;
        model_json(j, model, engine.sticky());
        j["particle_count"] = w.particles().size();
        j["result"] = std::string(smt::to_string(a.status));
        j["answer"] = a.status == smt::SmtStatus::Found ? "yes" : a.status == smt::SmtStatus::NoneWithinHorizon ? "no" : "unknown";
        j["horizon"] = a.horizon;
        j["max_horizon"] = max_horizon;
        j["proven_none_up_to"] = a.proven_none_up_to;
        plan_json(j, a.status == smt::SmtStatus::Found ? std::optional<Plan>(a.plan) : std::nullopt,
                  a.status == smt::SmtStatus::Found ? std::optional<bool>(verified) : std::nullopt);
        Outcome out;
        if (a.status == smt::SmtStatus::Found) {
          out.lower_bound = a.plan.size();  // Z3 proved no shorter plan
          out.lower_bound_method = "smt";
          out.add_upper_bound(a.plan.size(), "smt");
        } else if (a.proven_none_up_to >= 0) {
          out.lower_bound = static_cast<std::uint64_t>(a.proven_none_up_to) + 1;
          out.lower_bound_method = "smt";
        }
        if (a.status == smt::SmtStatus::Unknown)
          out.stop_reason = a.reason_unknown == "time limit"     ? StopReason::Time
                            : a.reason_unknown == "memory limit" ? StopReason::Memory
                            : stop.load()                        ? StopReason::Stopped
                                                                 : StopReason::DiedOut;
        out.peak_memory_mb = static_cast<std::uint64_t>(a.peak_memory_mb + 0.999);
        out.seconds = a.seconds;
        outcome_json(j, out);
        if (!a.reason_unknown.empty()) j["reason"] = a.reason_unknown;
        j["variables"] = a.variables;
        j["clauses"] = a.clauses;
        nlohmann::json per = nlohmann::json::array();
        for (const auto& h : a.horizons)
          per.push_back({{"horizon", h.horizon}, {"answer", h.answer}, {"seconds", h.seconds},
                         {"variables", h.variables}, {"clauses", h.clauses}});
        j["horizons"] = std::move(per);
        nlohmann::json st;
        st["conflicts"] = a.conflicts;
        st["decisions"] = a.decisions;
        st["propagations"] = a.propagations;
        nlohmann::json all = nlohmann::json::object();
        for (const auto& [k, v] : a.statistics) all[k] = v;
        st["z3"] = std::move(all);
        j["solver_stats"] = std::move(st);
        if (want_smt2) j["smt2"] = a.smt2;
        return j;
      },
      progress);
  return to_python(j);
}

// ------------------------------------------------------------------ reduce / verify

const Model kGadgetModel{MoveKind::Maximal, ParticleSize::Large, false};
const Goal kDeliver{GoalKind::Deliver, {}, {}};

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

// `tiltlab reduce --json`'s size fields (built in src/cli/cmd_reduce.cpp).
nlohmann::json size_json(const reductions::Reduction& r, const std::string& formula) {
  const auto s = reductions::size_of(r);
  nlohmann::json j;
  j["formula"] = formula;
  j["variables"] = r.formula.variables;
  j["clauses"] = r.formula.clauses.size();
  j["occurrences"] = s.occurrences;
  j["occurring_variables"] = s.occurring_variables;
  j["max_clause_width"] = reductions::max_width(r.formula);
  j["width"] = s.width;
  j["height"] = s.height;
  j["cells"] = s.cells;
  j["particles"] = s.particles;
  j["designated"] = cell_json(r.world, r.designated);
  j["target"] = cell_json(r.world, r.target);
  j["gates"] = r.ranks;
  return j;
}

// `tiltlab reduce FORMULA [--assignment A] --json` and the gadget world.
py::tuple reduce(const py::object& formula, std::optional<int> variables, const py::object& assignment) {
  using namespace reductions;
  const Cnf f = formula_of(formula, variables);
  const std::string name = formula_name(formula);
  const Reduction r = reductions::reduce(f);
  nlohmann::json j = size_json(r, name);
  if (!assignment.is_none()) {
    Assignment a;
    if (py::isinstance<py::str>(assignment)) {
      a = parse_assignment(assignment.cast<std::string>(), f.variables);
    } else {
      std::string text;
      for (const auto& lit : assignment) text += std::to_string(lit.cast<int>()) + " ";
      a = parse_assignment(text, f.variables);
    }
    j["assignment"] = to_string(a);
    const bool sat = satisfies(f, a);
    j["satisfied"] = sat;
    if (sat) {
      const auto fp = forward_plan(r, a);
      if (!fp.ok) throw std::runtime_error("no forward plan for a satisfying assignment: " + fp.reason);
      const auto v = checkers::validate(r.world, kGadgetModel, fp.plan, kDeliver);
      if (!v.ok) throw std::runtime_error("the forward plan fails validation (" + v.reason + "); please report");
      j["plan_length"] = fp.plan.size();
      j["verified"] = true;
      j["plan"] = to_string(fp.plan);
    } else {
      for (std::size_t c = 0; c < f.clauses.size(); ++c) {
        Cnf one{f.variables, {f.clauses[c]}};
        if (!satisfies(one, a)) {
          j["unsatisfied_clause"] = c + 1;
          break;
        }
      }
      j["plan"] = nullptr;
    }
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
        nlohmann::json j = size_json(r, name);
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

nlohmann::json fit_json(const checkers::LogLogFit& f) {
  nlohmann::json j;
  if (f.valid) {
    j["fitted_exponent"] = f.slope;
    j["exponent_ci"] = {f.ci_low, f.ci_high};
  } else {
    j["fitted_exponent"] = nullptr;
    j["exponent_ci"] = nullptr;
  }
  return j;
}

// `tiltlab check bounds --json` (built in src/cli/cmd_check.cpp).
py::object check_bounds(const std::vector<std::string>& families, const std::vector<std::string>& checker_list,
                        std::optional<std::pair<int, int>> sizes, int seeds, bool quick, double max_seconds,
                        const py::object& progress) {
  checkers::SweepOptions s;
  s.families = families;
  s.checkers = checker_list;
  for (const auto& f : s.families)
    if (!generate::is_family(f)) throw InputError("families", 0, 0, "unknown family '" + f + "'");
  const auto& names = checkers::checker_names();
  for (const auto& c : s.checkers)
    if (std::find(names.begin(), names.end(), c) == names.end()) throw InputError("checkers", 0, 0, "unknown checker '" + c + "'");
  if (sizes) {
    if (sizes->first < 1 || sizes->second < sizes->first) throw InputError("sizes", 0, 0, "expected (a, b) with 1 <= a <= b");
    s.min_size = sizes->first, s.max_size = sizes->second;
  }
  if (seeds < 1) throw InputError("seeds", 0, 0, "expected seeds >= 1");
  s.seeds = seeds;
  s.quick = quick;
  s.limits = make_limits(0, 0, max_seconds);
  const nlohmann::json j = run_interruptible(
      [&](const std::atomic<bool>&) {
        const auto reports = checkers::check_bounds(s);
        bool holds = true;
        for (const auto& r : reports) holds = holds && r.holds;
        nlohmann::json j;
        j["holds"] = holds;
        j["quick"] = quick;
        j["seeds"] = seeds;
        j["checkers"] = nlohmann::json::array();
        for (const auto& r : reports) {
          nlohmann::json c;
          c["name"] = r.name;
          c["theorem"] = r.theorem;
          c["bound"] = r.bound;
          c["holds"] = r.holds;
          c["runs"] = r.runs.size();
          c["max_ratio"] = r.max_ratio;
          c.update(fit_json(r.fit));
          c["bound_exponent"] = r.bound_exponent;
          c["skipped"] = r.skipped;
          c["families"] = nlohmann::json::array();
          for (const auto& g : r.families) {
            nlohmann::json fj{{"family", g.family},         {"runs", g.runs},   {"max_ratio", g.max_ratio},
                              {"x_min", g.x_min},           {"x_max", g.x_max}, {"max_scaled", g.max_scaled},
                              {"exceeds_bound_exponent", g.exceeds_bound_exponent}};
            fj.update(fit_json(g.fit));
            c["families"].push_back(fj);
          }
          c["violations"] = nlohmann::json::array();
          for (const auto& run : r.runs)
            if (!run.holds)
              c["violations"].push_back({{"family", run.family}, {"size", run.size}, {"seed", run.seed},
                                         {"strategy", run.strategy}, {"observed", run.observed}, {"bound", run.bound},
                                         {"valid", run.valid}, {"note", run.note}, {"world", run.world_tilt}});
          if (!r.note.empty()) c["note"] = r.note;
          j["checkers"].push_back(c);
        }
        return j;
      },
      progress);
  return to_python(j);
}

// `tiltlab check worst --json` (built in src/cli/cmd_check.cpp), with the worst worlds.
py::tuple check_worst(const std::string& objective_name, const std::string& strategy_name, std::pair<int, int> sizes,
                      int iterations, std::uint64_t seed, double exponent, std::uint64_t max_nodes, double max_seconds,
                      const py::object& progress) {
  const auto objective = checkers::parse_worst_objective(objective_name);
  if (!objective) throw InputError("objective", 0, 0, "unknown objective '" + objective_name + "'");
  const auto strategy = plan::parse_pair_strategy(strategy_name);
  if (!strategy) throw InputError("strategy", 0, 0, "unknown pair strategy '" + strategy_name + "'");
  const auto [lo, hi] = sizes;
  if (lo < 1 || hi < lo) throw InputError("sizes", 0, 0, "expected (a, b) with 1 <= a <= b");
  if (hi > 64) throw InputError("sizes", 0, 0, "the worst-case search takes boxes up to 64 x 64");
  if (iterations < 0) throw InputError("iterations", 0, 0, "expected iterations >= 0");
  const Limits limits = make_limits(max_nodes, 0, max_seconds);
  const bool ab = objective_name.rfind("collect_ab", 0) == 0;
  auto [j, worlds] = run_interruptible(
      [&](const std::atomic<bool>&) {
        std::vector<PyWorld> worlds;
        std::vector<double> xs, ys;
        nlohmann::json j;
        j["objective"] = objective_name;
        if (ab) j["strategy"] = strategy_name;
        j["iterations"] = iterations;
        j["seed"] = seed;
        j["exponent"] = exponent;
        j["worlds"] = nlohmann::json::array();
        for (int side = lo; side <= hi; ++side) {
          checkers::WorstOptions o;
          o.width = o.height = side;
          o.objective = *objective;
          o.strategy = *strategy;
          o.exponent = exponent;
          o.iterations = iterations;
          o.seed = seed;
          o.limits = limits;
          auto r = checkers::worst_search(o);
          if (!r.valid) throw std::runtime_error("the worst world's plan fails validation; please report");
          const auto n = static_cast<std::int64_t>(side) * side;
          const double f = static_cast<double>(r.free_cells);
          j["worlds"].push_back({{"side", side},        {"n", n},           {"free_cells", r.free_cells},
                                 {"commands", r.commands}, {"score", r.score}, {"cerny", (f - 1) * (f - 1)},
                                 {"cubic_bound", (f * f * f - f) / 6},       {"valid", r.valid}, {"optimal", r.optimal}});
          if (r.commands > 0) xs.push_back(static_cast<double>(n)), ys.push_back(static_cast<double>(r.commands));
          worlds.push_back({std::move(r.world), "worst " + objective_name + " " + std::to_string(side) + "x" + std::to_string(side), {}});
        }
        j.update(fit_json(checkers::fit_log_log(xs, ys)));
        j["bound_exponent"] = 3;
        return std::make_pair(std::move(j), std::move(worlds));
      },
      progress);
  return py::make_tuple(to_python(j), py::cast(std::move(worlds)));
}

}  // namespace

void bind_questions(py::module_& m) {
  m.def("collect", &collect, py::arg("world"), py::arg("algorithm"), py::arg("strategy"), py::arg("seed"), py::arg("width"),
        py::arg("cell"), py::arg("max_horizon"), py::arg("threads"), py::arg("model"), py::arg("max_nodes"),
        py::arg("max_memory_mb"), py::arg("max_seconds"), py::arg("progress"));
  m.def("analyze", &analyze, py::arg("world"), py::arg("model"), py::arg("max_nodes"), py::arg("max_memory_mb"),
        py::arg("max_seconds"), py::arg("progress"));
  m.def("smt", &smt, py::arg("world"), py::arg("goal"), py::arg("model"), py::arg("particle"), py::arg("cell"),
        py::arg("target"), py::arg("max_horizon"), py::arg("max_seconds"), py::arg("max_memory_mb"), py::arg("prune"),
        py::arg("smt2"), py::arg("progress"));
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
