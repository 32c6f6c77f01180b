#pragma once
// What a plan must achieve (SPEC.md "Goals").
#include <cstdint>
#include <optional>
#include <string_view>

#include "tilt/core/bitset.hpp"

namespace tilt {

/// The kinds of goal.
enum class GoalKind { Collect, Deliver, Occupy, Reach };

/// A goal. Collect may name a cell (small particles: all in that cell); Occupy names the
/// cell; Deliver uses the world's designated particle and target region; Reach names a
/// configuration.
struct Goal {
  GoalKind kind = GoalKind::Collect;
  std::optional<std::int32_t> cell;
  std::optional<Bitset> configuration;
};

/// "collect" / "deliver" / "occupy" / "reach".
std::string_view to_string(GoalKind k);
/// Parses a goal name.
std::optional<GoalKind> parse_goal_kind(std::string_view s);

}  // namespace tilt
