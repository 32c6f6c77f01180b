// run_bounds, run_worst and their JSON (check_questions.hpp).
#include "checkers/check_questions.hpp"

#include <algorithm>
#include <stdexcept>

#include "tilt/core/input_error.hpp"
#include "tilt/generate/families.hpp"

namespace tilt::checkers {
namespace {

nlohmann::json fit_json(const LogLogFit& f) {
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

bool collect_ab_objective(WorstObjective o) {
  return o == WorstObjective::CollectAbSwarm || o == WorstObjective::CollectAbPair;
}

}  // namespace

std::string checker_list() {
  std::string names;
  for (const auto& n : checker_names()) names += (names.empty() ? "" : ", ") + n;
  return names;
}

std::vector<CheckerReport> run_bounds(const SweepOptions& s) {
  for (const auto& f : s.families)
    if (!generate::is_family(f)) throw InputError("--family", 0, 0, "unknown family '" + f + "'");
  for (const auto& c : s.checkers)
    if (std::find(checker_names().begin(), checker_names().end(), c) == checker_names().end())
      throw InputError("--checker", 0, 0, "unknown checker '" + c + "' (expected " + checker_list() + ")");
  if (s.seeds < 1) throw InputError("--seeds", 0, 0, "expected at least one seed");
  const auto reports = [&] {
    try {
      return check_bounds(s);
    } catch (const std::invalid_argument& e) {  // a family refuses a size of the range
      throw InputError("--sizes", 0, 0, e.what());
    }
  }();
  std::size_t runs = 0;
  for (const auto& r : reports) runs += r.runs.size();
  if (runs == 0)
    throw InputError("--sizes", 0, 0, "no world ran: the checkers, families and sizes given have nothing in common "
                                      "(each checker's families: docs/bounds.md)");
  return reports;
}

nlohmann::json bounds_json(const std::vector<CheckerReport>& reports, const SweepOptions& sweep) {
  bool holds = true;
  for (const auto& r : reports) holds = holds && r.holds;
  nlohmann::json j;
  j["holds"] = holds;
  j["quick"] = sweep.quick;
  j["seeds"] = sweep.seeds;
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
}

WorstSweep run_worst(const WorstOptions& options, int lo, int hi) {
  if (lo < 1 || hi < lo) throw InputError("--sizes", 0, 0, "expected 1 <= A <= B");
  if (hi > 64) throw InputError("--sizes", 0, 0, "the worst-case search takes boxes up to 64 x 64");
  if (options.iterations < 0) throw InputError("--iterations", 0, 0, "expected at least 0 iterations");
  WorstSweep sweep;
  sweep.options = options;
  std::vector<double> xs, ys;
  for (int side = lo; side <= hi; ++side) {
    WorstOptions w = options;
    w.width = w.height = side;
    sweep.rows.push_back({side, worst_search(w)});
    const auto& r = sweep.rows.back().result;
    if (r.valid && r.commands > 0)
      xs.push_back(static_cast<double>(side) * side), ys.push_back(static_cast<double>(r.commands));
  }
  sweep.fit = fit_log_log(xs, ys);
  return sweep;
}

nlohmann::json worst_json(const WorstSweep& sweep) {
  const WorstOptions& o = sweep.options;
  nlohmann::json j;
  j["objective"] = std::string(to_string(o.objective));
  if (collect_ab_objective(o.objective)) j["strategy"] = std::string(plan::to_string(o.strategy));
  j["iterations"] = o.iterations;
  j["seed"] = o.seed;
  j["exponent"] = o.exponent;
  j["worlds"] = nlohmann::json::array();
  for (const auto& row : sweep.rows) {
    const auto& r = row.result;
    const auto n = static_cast<std::int64_t>(row.side) * row.side;
    const double f = static_cast<double>(r.free_cells);
    j["worlds"].push_back({{"side", row.side},       {"n", n},           {"free_cells", r.free_cells},
                           {"commands", r.commands}, {"score", r.score}, {"cerny", (f - 1) * (f - 1)},
                           {"cubic_bound", (f * f * f - f) / 6},       {"valid", r.valid}, {"optimal", r.optimal}});
  }
  j.update(fit_json(sweep.fit));
  j["bound_exponent"] = 3;
  return j;
}

}  // namespace tilt::checkers
