#include "tilt/core/model.hpp"

#include "tilt/core/goal.hpp"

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
