#include "checkers/reduction_verifier.hpp"

#include <stdexcept>

#include "checkers/plan_validator.hpp"
#include "reductions/certificates.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/smt/cnf_solver.hpp"

namespace tilt::checkers {

namespace {
const Model kModel{MoveKind::Maximal, ParticleSize::Large, false};
const Goal kDeliver{GoalKind::Deliver, {}, {}};

const char* search_word(reductions::DeliverySearch::Status s) {
  switch (s) {
    case reductions::DeliverySearch::Status::Delivered: return "delivered";
    case reductions::DeliverySearch::Status::Undeliverable: return "undeliverable";
    case reductions::DeliverySearch::Status::LimitReached: return "limit_reached";
  }
  return "limit_reached";
}
}  // namespace

const char* to_string(ReductionVerdict::Answer a) {
  switch (a) {
    case ReductionVerdict::Answer::Satisfiable: return "satisfiable";
    case ReductionVerdict::Answer::Unsatisfiable: return "unsatisfiable";
    case ReductionVerdict::Answer::Unknown: return "unknown";
    case ReductionVerdict::Answer::Disagree: return "disagree";
  }
  return "unknown";
}

ReductionVerdict verify_reduction(const reductions::Cnf& f, const reductions::Reduction& r, const Budget& budget) {
  using reductions::DeliverySearch;
  const Budget::Scope scope(budget);
  ReductionVerdict v;
  const Limits z3_limits = budget.stage(0.5);
  const auto z3 = smt::solve_cnf(f.variables, f.clauses, z3_limits.max_seconds);
  v.formula_result = z3.result == smt::CnfAnswer::Result::Sat     ? "sat"
                     : z3.result == smt::CnfAnswer::Result::Unsat ? "unsat"
                                                                  : "unknown";
  // Z3's model, built forward into a delivering plan and replayed: the sat side's certificate.
  if (z3.result == smt::CnfAnswer::Result::Sat) {
    reductions::Assignment model(static_cast<std::size_t>(f.variables) + 1, false);
    for (std::size_t k = 1; k < model.size() && k < z3.model.size(); ++k) model[k] = z3.model[k];
    const auto fp = reductions::forward_plan(r, model);
    v.forward_verified = fp.ok && validate(r.world, kModel, fp.plan, kDeliver).ok;
    if (!v.forward_verified) throw std::runtime_error("Z3's model gives no validated forward plan; please report");
    v.forward_plan_length = fp.plan.size();
    v.plan = fp.plan;
    v.plan_source = "forward_certificate";
    v.assignment = model;
    v.add_upper_bound(fp.plan.size(), "forward_certificate");
  }
  const Limits search_limits = budget.stage();
  v.search = reductions::search_delivery(r.world, search_limits);
  const bool delivered = v.search.status == DeliverySearch::Status::Delivered;
  const bool exhausted = v.search.status == DeliverySearch::Status::Undeliverable;
  if (delivered) {
    if (!validate(r.world, kModel, v.search.plan, kDeliver).ok)
      throw std::runtime_error("the search's plan fails validation; please report");
    const auto decoded = reductions::decode_plan(r, v.search.plan);
    if (!reductions::satisfies(f, decoded)) throw std::runtime_error("a delivering plan decodes to a non-model; please report");
    v.plan = v.search.plan;  // the shortest delivering plan
    v.plan_source = "search";
    v.assignment = decoded;
    v.add_upper_bound(v.search.plan.size(), "search");
    v.raise_lower_bound(v.search.plan.size(), "search");
  }
  const bool world_yes = delivered || v.forward_verified;
  if ((world_yes && z3.result == smt::CnfAnswer::Result::Unsat) || (exhausted && v.forward_verified))
    v.answer = ReductionVerdict::Answer::Disagree;
  else if (world_yes)
    v.answer = ReductionVerdict::Answer::Satisfiable;
  else if (exhausted && z3.result == smt::CnfAnswer::Result::Unsat)
    v.answer = ReductionVerdict::Answer::Unsatisfiable;
  else if (exhausted && z3.result == smt::CnfAnswer::Result::Sat)
    v.answer = ReductionVerdict::Answer::Disagree;
  if (v.answer == ReductionVerdict::Answer::Unknown) {
    StopReason why = StopReason::Time;
    if (v.search.limit == "nodes") why = StopReason::Nodes;
    else if (v.search.limit == "memory") why = StopReason::Memory;
    v.stop_reason = budget.reason_for(why);
  }
  v.nodes_expanded = v.search.expanded;
  v.peak_memory_mb = static_cast<std::uint64_t>(v.search.memory_mb + 0.999);
  v.seconds = budget.elapsed();
  return v;
}

nlohmann::json to_json(const ReductionVerdict& v) {
  nlohmann::json j;
  j["formula_result"] = v.formula_result;
  j["world_result"] = search_word(v.search.status);
  j["configurations"] = v.search.configurations;
  j["expanded"] = v.search.expanded;
  j["memory_mb"] = v.search.memory_mb;  // kept for scripts; peak_memory_mb is the shared name
  if (!v.search.limit.empty()) j["limit"] = v.search.limit;
  const bool decided = v.answer != ReductionVerdict::Answer::Unknown;
  j["agree"] = decided ? nlohmann::json(v.answer != ReductionVerdict::Answer::Disagree) : nlohmann::json(nullptr);
  plan_json(j, v.plan, v.plan ? std::optional<bool>(true) : std::nullopt);
  j["plan_length"] = j["length"];
  j["plan_source"] = v.plan ? nlohmann::json(v.plan_source) : nlohmann::json(nullptr);
  j["assignment"] = v.assignment ? nlohmann::json(reductions::to_string(*v.assignment)) : nlohmann::json(nullptr);
  if (v.plan_source == "search" && v.assignment) {
    j["decoded_assignment"] = reductions::to_string(*v.assignment);
    j["decoded_satisfies"] = true;
  }
  if (v.forward_plan_length) {
    j["forward_plan_length"] = *v.forward_plan_length;
    j["forward_verified"] = v.forward_verified;
  }
  j["verdict"] = to_string(v.answer);
  j["answer"] = v.answer == ReductionVerdict::Answer::Satisfiable     ? "yes"
                : v.answer == ReductionVerdict::Answer::Unsatisfiable ? "no"
                                                                      : "unknown";
  outcome_json(j, v);
  return j;
}

}  // namespace tilt::checkers

namespace tilt::checkers {

nlohmann::json reduction_json(const reductions::Reduction& r, const std::string& formula) {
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

AssignmentCertificate certify_assignment(const reductions::Cnf& f, const reductions::Reduction& r,
                                         const reductions::Assignment& a) {
  AssignmentCertificate c;
  c.assignment = a;
  c.satisfied = reductions::satisfies(f, a);
  if (c.satisfied) {
    const auto fp = reductions::forward_plan(r, a);
    if (!fp.ok) throw std::runtime_error("no forward plan for a satisfying assignment: " + fp.reason);
    const auto v = validate(r.world, kModel, fp.plan, kDeliver);
    if (!v.ok) throw std::runtime_error("the forward plan fails validation (" + v.reason + "); please report");
    c.plan = fp.plan;
    return c;
  }
  for (std::size_t k = 0; k < f.clauses.size(); ++k) {
    const reductions::Cnf one{f.variables, {f.clauses[k]}};
    if (!reductions::satisfies(one, a)) {
      c.unsatisfied_clause = k + 1;
      break;
    }
  }
  return c;
}

nlohmann::json to_json(const AssignmentCertificate& c) {
  nlohmann::json j;
  j["assignment"] = reductions::to_string(c.assignment);
  j["satisfied"] = c.satisfied;
  if (c.plan) {
    j["plan_length"] = c.plan->size();
    j["verified"] = true;
    j["plan"] = to_string(*c.plan);
  } else {
    if (c.unsatisfied_clause) j["unsatisfied_clause"] = *c.unsatisfied_clause;
    j["plan"] = nullptr;
  }
  return j;
}

}  // namespace tilt::checkers
