#pragma once
// The front door of `tiltlab reduce --verify` (and Python's `tiltlab.verify`): decides a
// formula with Z3 and its gadget world by the reduction's exhaustive search, under one
// budget, and cross-checks them. A validated certificate decides a side by itself: a
// delivering plan of the world — found by the search, or built forward from Z3's model and
// replayed by the independent validator — proves the world deliverable, which the
// reduction's theorem equates with satisfiability. Unsatisfiability needs the search to
// exhaust the world and Z3 to agree.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "reductions/cnf.hpp"
#include "reductions/sat_to_tilt.hpp"
#include "reductions/world_search.hpp"
#include "tilt/core/direction.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/outcome.hpp"

namespace tilt::checkers {

/// What --verify concluded.
struct ReductionVerdict : Outcome {
  /// satisfiable / unsatisfiable / unknown / disagree (a bug: Z3 and the world differ).
  enum class Answer { Satisfiable, Unsatisfiable, Unknown, Disagree } answer = Answer::Unknown;
  std::string formula_result = "unknown";  ///< Z3 on the formula: sat, unsat, unknown
  reductions::DeliverySearch search;       ///< the world's exhaustive search
  std::optional<Plan> plan;                ///< a validated delivering plan of the world
  std::string plan_source;                 ///< "search" or "forward_certificate"
  std::optional<reductions::Assignment> assignment;  ///< the satisfying assignment the plan stands for
  std::optional<std::uint64_t> forward_plan_length;  ///< Z3's model's forward certificate, when built
  bool forward_verified = false;                     ///< it was replayed by the validator
};

/// "satisfiable", "unsatisfiable", "unknown", "disagree".
const char* to_string(ReductionVerdict::Answer a);

/// Decides `r` (the reduction of `f`) within `budget`: Z3 gets half of the time left, the
/// search the rest. Throws std::runtime_error on a plan that fails validation or decodes to
/// a non-model (bugs).
ReductionVerdict verify_reduction(const reductions::Cnf& f, const reductions::Reduction& r, const Budget& budget);

/// The verdict in the JSON vocabulary (fields added to those `reduce` prints).
nlohmann::json to_json(const ReductionVerdict& v);

/// The sizes `reduce` prints for every formula (`formula` is its name): formula,
/// variables, clauses, occurrences, occurring_variables, max_clause_width, width, height,
/// cells, particles (the count), designated, target, gates.
nlohmann::json reduction_json(const reductions::Reduction& r, const std::string& formula);

/// `reduce --assignment`: whether the assignment satisfies the formula and, when it does,
/// its forward certificate replayed by the independent validator.
struct AssignmentCertificate {
  reductions::Assignment assignment;
  bool satisfied = false;
  std::optional<Plan> plan;                          ///< satisfied: the validated delivering plan
  std::optional<std::size_t> unsatisfied_clause;     ///< not satisfied: the first clause it fails (1-based)
};
/// Builds and validates the certificate (std::runtime_error when it fails: a bug).
AssignmentCertificate certify_assignment(const reductions::Cnf& f, const reductions::Reduction& r,
                                         const reductions::Assignment& a);
/// assignment, satisfied, and plan, plan_length, verified (true) or unsatisfied_clause with plan null.
nlohmann::json to_json(const AssignmentCertificate& c);

}  // namespace tilt::checkers
