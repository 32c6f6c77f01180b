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

}  // namespace tilt::plan
