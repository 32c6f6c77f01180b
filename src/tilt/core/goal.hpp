#pragma once
// What a plan must achieve (SPEC.md "Goals").
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "tilt/core/bitset.hpp"

namespace tilt {

/// The kinds of goal.
enum class GoalKind { Collect, Deliver, Occupy, Reach };

/// `Goal::allow_loss` value for `--allow-loss all`: any number lost, at least one remains.
inline constexpr std::size_t any_loss = static_cast<std::size_t>(-1);

/// A goal. Collect may name a cell (small particles: all in that cell); Occupy names the
/// cell; Deliver uses the world's designated particle and target region; Reach names a
/// configuration. In a world with exits at most `allow_loss` initial particles may be lost
/// (SPEC.md "Exits, sensitive cells, losses"); in a world with sensitive cells no particle
/// may rest on one after any command unless `ignore_sensitive`.
struct Goal {
  GoalKind kind = GoalKind::Collect;
  std::optional<std::int32_t> cell;
  std::optional<Bitset> configuration;
  std::size_t allow_loss = 0;
  bool ignore_sensitive = false;
};

/// "collect" / "deliver" / "occupy" / "reach".
std::string_view to_string(GoalKind k);
/// Parses a goal name.
std::optional<GoalKind> parse_goal_kind(std::string_view s);

}  // namespace tilt
