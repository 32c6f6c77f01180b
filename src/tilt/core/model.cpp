#include "tilt/core/model.hpp"

#include <sstream>

#include "tilt/core/goal.hpp"
#include "tilt/core/input_error.hpp"

namespace tilt {

std::string_view to_string(MoveKind k) { return k == MoveKind::Discrete ? "discrete" : "maximal"; }
std::string_view to_string(ParticleSize s) { return s == ParticleSize::Small ? "small" : "large"; }

std::optional<MoveKind> parse_move_kind(std::string_view s) {
  if (s == "discrete") return MoveKind::Discrete;
  if (s == "maximal") return MoveKind::Maximal;
  return std::nullopt;
}

std::optional<ParticleSize> parse_particle_size(std::string_view s) {
  if (s == "small") return ParticleSize::Small;
  if (s == "large") return ParticleSize::Large;
  return std::nullopt;
}

DeclaredModel parse_declared_model(std::string_view value, const std::string& source) {
  DeclaredModel d;
  // Worlds written before the line was defined carried a remark after a ';': not the model.
  value = value.substr(0, value.find(';'));
  while (!value.empty() && value.back() == ' ') value.remove_suffix(1);
  d.text = std::string(value);
  std::istringstream in{std::string(value)};
  std::string move, size, sticky, extra;
  in >> move >> size >> sticky >> extra;
  const auto bad = [&](const std::string& why) {
    return InputError(source, 0, 0, "'; model " + d.text + "': " + why + " (expected '; model discrete|maximal small|large [sticky|non-sticky]')");
  };
  d.move = parse_move_kind(move);
  if (!d.move) throw bad("unknown move kind '" + move + "'");
  d.size = parse_particle_size(size);
  if (!d.size) throw bad(size.empty() ? "the particle size is missing" : "unknown particle size '" + size + "'");
  if (sticky == "sticky") d.sticky = true;
  else if (sticky == "non-sticky") d.sticky = false;
  else if (!sticky.empty()) throw bad("unknown word '" + sticky + "'");
  if (!extra.empty()) throw bad("unexpected '" + extra + "'");
  return d;
}

std::string model_line(const Model& m) {
  std::string s = std::string(to_string(m.move)) + " " + std::string(to_string(m.size));
  if (m.large()) s += m.sticky ? " sticky" : " non-sticky";
  return s;
}

std::string_view to_string(GoalKind k) {
  switch (k) {
    case GoalKind::Collect: return "collect";
    case GoalKind::Deliver: return "deliver";
    case GoalKind::Occupy: return "occupy";
    case GoalKind::Reach: return "reach";
  }
  return "collect";
}

std::optional<GoalKind> parse_goal_kind(std::string_view s) {
  if (s == "collect") return GoalKind::Collect;
  if (s == "deliver") return GoalKind::Deliver;
  if (s == "occupy") return GoalKind::Occupy;
  if (s == "reach") return GoalKind::Reach;
  return std::nullopt;
}

}  // namespace tilt
