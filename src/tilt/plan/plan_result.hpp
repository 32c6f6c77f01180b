#pragma once
// What every collection planner returns: a status value, never an exception.
#include <cstdint>
#include <string>

#include "tilt/core/direction.hpp"

namespace tilt::plan {

/// Outcome of a planner run.
enum class Status {
  Found,        ///< plan collects (optimal only if `optimal`)
  Infeasible,   ///< proven: no collecting plan exists
  LimitReached  ///< a limit stopped the search; `plan` may hold the best plan found
};

/// "found" / "infeasible" / "limit_reached".
const char* to_string(Status s);

/// A planner's answer with its bounds and statistics.
struct PlanResult {
  Status status = Status::LimitReached;
  Plan plan;                         ///< best collecting plan found (may be empty)
  bool has_plan = false;             ///< whether `plan` collects (empty plan may collect too)
  bool optimal = false;              ///< true only when proven shortest
  std::uint64_t lower_bound = 0;     ///< proven lower bound on the optimum
  std::uint64_t nodes_expanded = 0;  ///< configurations expanded
  std::uint64_t peak_memory_mb = 0;  ///< the search's own storage at its peak (estimate)
  double seconds = 0;
  std::string algorithm;             ///< e.g. "bfs", "exact", "greedy", "beam"
  std::string strategy;              ///< pair choice or variant, when meaningful
  std::string note;                  ///< a short human-readable remark (e.g. which limit)
};

}  // namespace tilt::plan
