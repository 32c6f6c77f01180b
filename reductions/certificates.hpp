#pragma once
// Certificates both ways for the reduction of sat_to_tilt.hpp:
//  * forward: a satisfying assignment -> an explicit command sequence that delivers the
//    designated particle (the caller replays it with checkers::validate, GoalKind::Deliver);
//  * backward: any command sequence -> the assignment its choosers committed to (the
//    decoder). docs/reductions.md proves that the decoded assignment of a delivering
//    sequence satisfies the formula; the tests check it on plans found by search.
#include <optional>
#include <string>

#include "reductions/cnf.hpp"
#include "reductions/sat_to_tilt.hpp"
#include "tilt/core/direction.hpp"

namespace tilt::reductions {

/// The result of forward_plan.
struct ForwardPlan {
  bool ok = false;       ///< a delivering plan was built
  Plan plan;             ///< the plan (when ok)
  std::string reason;    ///< why not (e.g. "clause 3 is not satisfied"), when !ok
};

/// Builds the delivering plan for assignment `a` (a[v] for v in 1..variables): the choice
/// rounds ("l d" for true, "r d" for false, in rank order), the commit
/// moves "l d r d", then for every clause a shortest local route of D through the branch of
/// a true literal (found by a small search over D and that clause's particles only, which
/// no other particle can touch). Fails exactly when some clause has no true literal.
ForwardPlan forward_plan(const Reduction& r, const Assignment& a);

/// The decoder: replays `plan` and returns, for every variable, the side its first
/// chooser copy committed to (left valve = true, right = false; uncommitted or not
/// occurring = false). For a delivering plan the result satisfies the formula.
Assignment decode_plan(const Reduction& r, const Plan& plan);

/// Whether the copy particles of every variable are in the same state (all uncommitted,
/// or all committed to the same side) after `plan`: the synchronisation invariant.
bool copies_synchronised(const Reduction& r, const Plan& plan);

}  // namespace tilt::reductions
