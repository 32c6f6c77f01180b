#pragma once
// What every collection planner returns: a status value, never an exception.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "tilt/core/direction.hpp"
#include "tilt/core/outcome.hpp"

namespace tilt::plan {

/// Outcome of a planner run.
enum class Status {
  Found,        ///< plan collects (optimal only if `optimal`)
  Infeasible,   ///< proven: no collecting plan exists
  LimitReached  ///< a limit stopped the search; `plan` may hold the best plan found
};

/// "found" / "infeasible" / "limit_reached".
const char* to_string(Status s);

/// A planner's answer with its bounds and statistics (the shared fields are in Outcome).
struct PlanResult : Outcome {
  Status status = Status::LimitReached;
  Plan plan;                         ///< best collecting plan found (may be empty)
  bool has_plan = false;             ///< whether `plan` collects (empty plan may collect too)
  bool optimal = false;              ///< true only when proven shortest
  std::string algorithm;             ///< e.g. "bfs", "exact", "greedy", "beam"
  std::string strategy;              ///< pair choice or variant, when meaningful

  /// Ends a run: sets `status`, appends `remark` to `note` (after "; " when there is one
  /// already), stamps `seconds`, and drops a plan that does not stand. The plan is kept for
  /// Found, and for LimitReached when `has_plan` (the best collecting plan found before a
  /// limit stopped the run); otherwise it is cleared and `has_plan` set false.
  void conclude(Status s, std::string_view remark, double elapsed_seconds);
  /// conclude(), and records why the run stopped early (for LimitReached).
  void conclude(Status s, StopReason why, std::string_view remark, double elapsed_seconds);
};

/// conclude() and move the result out: `return finished(result, Status::Found, "", clock.elapsed());`
/// (works for types derived from PlanResult, e.g. CollectAbResult).
template <class Result>
Result finished(Result& result, Status s, std::string_view remark, double elapsed_seconds) {
  result.conclude(s, remark, elapsed_seconds);
  return std::move(result);
}
/// The same, recording why a run stopped early.
template <class Result>
Result finished(Result& result, Status s, StopReason why, std::string_view remark, double elapsed_seconds) {
  result.conclude(s, why, remark, elapsed_seconds);
  return std::move(result);
}

}  // namespace tilt::plan
