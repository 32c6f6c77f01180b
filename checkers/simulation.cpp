// simulate and its JSON (simulation.hpp).
#include "checkers/simulation.hpp"

#include <algorithm>
#include <stdexcept>

#include "checkers/plan_validator.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/outcome_json.hpp"

namespace tilt::checkers {

Simulation simulate(const World& w, const Model& model, const Plan& plan, CrossCheck check) {
  Simulation s;
  s.plan = plan;
  s.model = model;
  s.particle_count = w.particles().size();
  const Engine engine(w, model);
  s.sticky = engine.sticky();
  Bitset config = engine.start(&s.delivered, &s.lost);
  // Losses are counted by initial particle (merged small particles keep their count), and
  // the first command after which a particle rests on a sensitive cell is remembered.
  s.has_sensitive = !w.sensitive_cells().empty();
  std::vector<std::uint32_t> count;
  if (engine.has_exits()) {
    count.assign(static_cast<std::size_t>(w.grid_size()), 0);
    config.for_each([&](std::size_t i) { count[i] = 1; });
  }
  for (std::size_t k = 0; k < plan.size(); ++k) {
    if (engine.has_exits())
      s.lost += engine.apply_counted(config, count, plan[k], &s.delivered);
    else
      s.delivered += engine.apply(config, plan[k]);
    if (s.has_sensitive && !s.sensitive_step) {
      Bitset on = config;
      on &= w.sensitive_mask();
      if (on.any()) s.sensitive_step = k + 1;
    }
  }
  s.collected = engine.collected(config);
  config.for_each([&](std::size_t i) { s.final_cells.push_back(static_cast<std::int32_t>(i)); });
  // The reference simulator's cost: every unit step visits every particle, and with large
  // particles compares it with every other one (it is written to be obviously right).
  const double span = model.maximal() ? std::max({w.width(), w.height(), w.layers()}) : 1.0;
  const auto m = static_cast<double>(w.particles().size());
  const double cost = (model.large() ? m * m : m) * static_cast<double>(std::max<std::size_t>(plan.size(), 1)) * span;
  s.cross_checked = check == CrossCheck::Always || (check == CrossCheck::Auto && cost <= auto_cross_check_steps);
  if (s.cross_checked) {
    Goal raw;  // the goal without loss or sensitive-cell constraints: compared with `collected`
    raw.allow_loss = any_loss;
    raw.ignore_sensitive = true;
    const auto v = validate(w, model, plan, raw);
    bool same = v.final.size() == s.final_cells.size() && v.delivered == s.delivered && v.ok == s.collected &&
                v.lost == s.lost && v.sensitive_step == s.sensitive_step;
    for (std::size_t k = 0; same && k < s.final_cells.size(); ++k) same = v.final[k] == w.cell(s.final_cells[k]);
    if (!same) throw std::runtime_error("the fast engine and the reference simulator disagree on this plan (please report)");
  }
  // The delivery question of a `; deliver` line: is the designated particle on a target?
  if (w.designated() && !w.targets().empty()) {
    Goal deliver;
    deliver.kind = GoalKind::Deliver;
    deliver.ignore_sensitive = true;  // reported apart, as sensitive_rest_step
    s.designated_delivered = validate(w, model, plan, deliver).ok;
  }
  return s;
}

nlohmann::json to_json(const Simulation& s, const World& w) {
  nlohmann::json j;
  j["moves"] = to_string(s.plan);
  j["length"] = s.plan.size();
  model_json(j, s.model, s.sticky);
  j["particle_count"] = s.particle_count;
  nlohmann::json fin = nlohmann::json::array();
  for (auto i : s.final_cells) fin.push_back(cell_json(w, i));
  j["final"] = std::move(fin);
  j["unique"] = s.final_cells.size();
  j["delivered"] = s.delivered;
  j["lost"] = s.lost;
  if (s.has_sensitive)
    j["sensitive_rest_step"] = s.sensitive_step ? nlohmann::json(*s.sensitive_step) : nlohmann::json(nullptr);
  j["collected"] = s.collected;
  j["cross_checked"] = s.cross_checked;
  j["designated_delivered"] = s.designated_delivered ? nlohmann::json(*s.designated_delivered) : nlohmann::json(nullptr);
  return j;
}

}  // namespace tilt::checkers
