// choose_model and override_note (model_choice.hpp).
#include "tilt/core/model_choice.hpp"

namespace tilt {

DeclaredModel declared_model(const World& w) {
  for (const auto& [k, v] : w.metadata())
    if (k == "model") return parse_declared_model(v, "; model");
  return {};
}

Model choose_model(const World& world, const ModelChoice& c) {
  const DeclaredModel d = declared_model(world);
  Model m;
  if (c.move) m.move = *c.move;
  else if (d.move) m.move = *d.move;
  if (c.size) m.size = *c.size;
  else if (d.size) m.size = *d.size;
  // Sticky targets apply to large particles; the engine ignores the flag without targets.
  m.sticky = m.size == ParticleSize::Large && c.sticky.value_or(d.sticky.value_or(true));
  return m;
}

std::string override_note(const World& world, const ModelChoice& c, const std::string& move_name,
                          const std::string& size_name, const std::string& sticky_name) {
  const DeclaredModel d = declared_model(world);
  if (d.text.empty()) return "";
  std::string given;
  const auto add = [&](const std::string& s) { given += (given.empty() ? "" : " ") + s; };
  if (c.move && d.move && *c.move != *d.move) add(move_name + " " + std::string(to_string(*c.move)));
  if (c.size && d.size && *c.size != *d.size) add(size_name + " " + std::string(to_string(*c.size)));
  if (c.sticky && *c.sticky != d.sticky.value_or(true) && d.size == ParticleSize::Large) add(sticky_name);
  if (given.empty()) return "";
  return given + " overrides the world's '; model " + d.text + "'";
}

}  // namespace tilt
