#include "tilt/core/outcome_json.hpp"

#include <cmath>
#include <cstdio>

namespace tilt {

std::string format_seconds(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) seconds = 0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", seconds);
  return buf;
}

double rounded_seconds(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return 0;
  return std::round(seconds * 1e6) / 1e6;
}

nlohmann::json cell_json(const World& w, std::int32_t i) {
  const Cell c = w.cell(i);
  if (w.dimensions() == 3) return nlohmann::json::array({c.x, c.y, c.z});
  return nlohmann::json::array({c.x, c.y});
}

void model_json(nlohmann::json& j, const Model& model, bool sticky) {
  j["model"] = std::string(to_string(model.move));
  j["particles"] = std::string(to_string(model.size));
  j["sticky"] = sticky;
}

void plan_json(nlohmann::json& j, const std::optional<Plan>& plan, std::optional<bool> verified) {
  if (plan) {
    j["plan"] = to_string(*plan);
    j["length"] = plan->size();
    j["verified"] = verified.value_or(false);
  } else {
    j["plan"] = nullptr;
    j["length"] = nullptr;
    j["verified"] = nullptr;
  }
}

void outcome_json(nlohmann::json& j, const Outcome& o) {
  j["stop_reason"] = std::string(to_string(o.stop_reason));
  j["lower_bound"] = o.lower_bound;
  j["lower_bound_method"] = o.lower_bound_method.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.lower_bound_method);
  nlohmann::json ub = nlohmann::json::array();
  for (const auto& u : o.upper_bounds) ub.push_back({{"length", u.length}, {"algorithm", u.algorithm}});
  j["upper_bounds"] = std::move(ub);
  j["nodes_expanded"] = o.nodes_expanded;
  j["nodes_generated"] = o.nodes_generated;
  j["peak_memory_mb"] = o.peak_memory_mb;
  j["seconds"] = rounded_seconds(o.seconds);
  j["note"] = o.note;
}

nlohmann::json slip_json(const SlipStats& s) {
  return {{"p", s.p},
          {"trials", s.trials},
          {"seed", s.seed},
          {"collected", s.collected},
          {"probability", s.probability},
          {"interval", {s.low, s.high}},
          {"mean_lost", s.mean_lost},
          {"mean_unique", s.mean_unique}};
}

}  // namespace tilt
