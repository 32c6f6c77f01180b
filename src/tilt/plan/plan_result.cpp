#include "tilt/plan/plan_result.hpp"

namespace tilt::plan {

const char* to_string(Status s) {
  switch (s) {
    case Status::Found: return "found";
    case Status::Infeasible: return "infeasible";
    case Status::LimitReached: return "limit_reached";
  }
  return "found";
}

void PlanResult::conclude(Status s, StopReason why, std::string_view remark, double elapsed_seconds) {
  stop_reason = why;
  conclude(s, remark, elapsed_seconds);
}

void PlanResult::conclude(Status s, std::string_view remark, double elapsed_seconds) {
  status = s;
  Outcome::remark(std::string(remark));
  seconds = elapsed_seconds;
  const bool stands = s == Status::Found || (s == Status::LimitReached && has_plan);
  if (!stands) {
    plan.clear();
    has_plan = false;
  }
}

}  // namespace tilt::plan
