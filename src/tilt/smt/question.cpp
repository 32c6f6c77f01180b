// The smt question: request checks, solve under a budget, validation, JSON (question.hpp).
#include "tilt/smt/question.hpp"

#include "checkers/plan_validator.hpp"
#include "tilt/core/cell_text.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/limit_ranges.hpp"
#include "tilt/core/outcome_json.hpp"

namespace tilt::smt {
namespace {

std::string size_text(const World& w) {
  return std::to_string(w.width()) + " x " + std::to_string(w.height()) +
         (w.layers() > 1 ? " x " + std::to_string(w.layers()) : std::string());
}

Goal checked_goal(World& w, const SmtRequest& q, const std::string& world_name) {
  Goal goal;
  goal.kind = q.goal;
  if (q.allow_loss) {
    if (w.exits().empty()) throw InputError("--allow-loss", 0, 0, "the world has no exit cells");
    if (q.goal != GoalKind::Collect) throw InputError("--allow-loss", 0, 0, "--allow-loss applies to --goal collect");
  }
  goal.allow_loss = q.allow_loss;
  goal.ignore_sensitive = q.ignore_sensitive;
  if (q.cell) {
    if (q.goal != GoalKind::Collect && q.goal != GoalKind::Occupy)
      throw InputError("--cell", 0, 0, "--cell applies to --goal collect (small particles) and occupy");
    goal.cell = *q.cell;
  }
  if (q.goal == GoalKind::Occupy && !goal.cell) throw InputError("--cell", 0, 0, "--goal occupy needs --cell X,Y");
  if (q.particle) {
    if (q.goal != GoalKind::Deliver) throw InputError("--particle", 0, 0, "--particle applies to --goal deliver");
    if (!w.initial().test(static_cast<std::size_t>(*q.particle)))
      throw InputError("--particle", 0, 0, "cell " + coordinates(w, *q.particle) + " holds no particle");
    w.set_designated(*q.particle);
  }
  if (q.goal == GoalKind::Deliver) {
    if (!w.designated())
      throw InputError(world_name, 0, 0, "--goal deliver needs a designated particle: --particle X,Y or a '; deliver X,Y' line");
    if (w.targets().empty()) throw InputError(world_name, 0, 0, "--goal deliver needs target cells (T or *) in the world");
  }
  if (q.goal == GoalKind::Reach) {
    if (!q.target)
      throw InputError("--target-config", 0, 0, "--goal reach needs --target-config FILE (a world whose particles are the goal)");
    const World& t = *q.target;
    if (t.width() != w.width() || t.height() != w.height() || t.layers() != w.layers())
      throw InputError(q.target_name, 0, 0, "the goal world is " + size_text(t) + ", the world " + size_text(w));
    Bitset config(static_cast<std::size_t>(w.grid_size()));
    for (auto i : t.particles()) {
      if (!w.is_free(i)) {
        const Cell c = w.cell(i);
        throw InputError(q.target_name, 0, 0, "goal particle at " + std::to_string(c.x) + "," + std::to_string(c.y) +
                                                  " is an obstacle in " + world_name);
      }
      config.set(static_cast<std::size_t>(i));
    }
    goal.configuration = std::move(config);
  } else if (q.target) {
    throw InputError("--target-config", 0, 0, "--target-config applies to --goal reach");
  }
  return goal;
}

}  // namespace

const char* answer_word(SmtStatus s) {
  return s == SmtStatus::Found ? "yes" : s == SmtStatus::NoneWithinHorizon ? "no" : "unknown";
}

SmtResult solve(World w, const Model& model, const SmtRequest& q, const Budget& budget, const std::string& world_name) {
  const Goal goal = checked_goal(w, q, world_name);
  const Budget::Scope scope(budget);
  SmtOptions so;
  so.model = model;
  so.goal = goal;
  so.designated = w.designated();
  so.max_horizon = q.max_horizon;
  so.max_seconds = budget.has_deadline() ? std::max(budget.seconds_left(), 1e-3) : 0;
  so.max_memory_mb = budget.limits().max_memory_mb ? budget.limits().max_memory_mb : default_memory_mb;
  so.prune_repeats = q.prune_repeats;
  so.want_smt2 = q.want_smt2;
  SmtResult r;
  r.answer = solve_bounded(w, so);
  r.goal = q.goal;
  r.model = model;
  r.sticky = sticky_targets(w, model);
  r.particle_count = w.particles().size();
  r.max_horizon = q.max_horizon;
  const SmtAnswer& a = r.answer;
  if (a.status == SmtStatus::Found) {
    const auto v = checkers::validate(w, model, a.plan, goal);
    r.verified = v.ok;
    if (!v.ok || !a.engine_replay_ok)
      throw std::runtime_error("Z3's plan " + to_string(a.plan) + " fails validation (" + v.reason + "); please report");
  }
  if (a.status == SmtStatus::Unknown)
    r.stop_reason = a.reason_unknown == "time limit"     ? StopReason::Time
                    : a.reason_unknown == "memory limit" ? StopReason::Memory
                    : budget.stop_requested()            ? StopReason::Stopped
                                                         : StopReason::DiedOut;
  return r;
}

nlohmann::json to_json(const SmtResult& r) {
  const SmtAnswer& a = r.answer;
  const bool found = a.status == SmtStatus::Found;
  nlohmann::json j;
  j["goal"] = std::string(to_string(r.goal));
  model_json(j, r.model, r.sticky);
  j["particle_count"] = r.particle_count;
  j["result"] = std::string(to_string(a.status));
  j["answer"] = answer_word(a.status);
  j["horizon"] = a.horizon;
  j["max_horizon"] = r.max_horizon;
  j["proven_none_up_to"] = a.proven_none_up_to;
  plan_json(j, found ? std::optional<Plan>(a.plan) : std::nullopt, found ? std::optional<bool>(r.verified) : std::nullopt);
  Outcome out;
  if (found) {
    out.lower_bound = a.plan.size();  // Z3 proved no shorter plan
    out.lower_bound_method = "smt";
    out.add_upper_bound(a.plan.size(), "smt");
  } else if (a.proven_none_up_to >= 0) {
    out.lower_bound = static_cast<std::uint64_t>(a.proven_none_up_to) + 1;
    out.lower_bound_method = "smt";
  }
  out.stop_reason = r.stop_reason;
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
  return j;
}

}  // namespace tilt::smt
