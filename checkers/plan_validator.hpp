#pragma once
// The independent plan validator: replays a plan with the reference simulator (never the
// fast engine) and checks the goal. Every plan a planner emits goes through it.
#include <optional>
#include <string>
#include <vector>

#include "tilt/core/direction.hpp"
#include "tilt/core/goal.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::checkers {

/// Outcome of replaying a plan.
struct Validation {
  bool ok = false;            ///< the goal holds after the last command
  std::string reason;         ///< why not, in words (empty when ok)
  std::vector<Cell> final;    ///< occupied cells after the plan, sorted by z, y, x
  std::size_t delivered = 0;  ///< particles absorbed by sticky targets
  std::size_t lost = 0;       ///< initial particles lost through exits
  /// The first command (1-based) after which a particle rests on a sensitive cell, if any.
  std::optional<std::size_t> sensitive_step;
};

/// Replays `plan` from the world's initial particles and checks `goal`:
/// collect — SPEC.md's goal (small: one cell, `goal.cell` if given; large: connected;
/// sticky: all delivered); deliver — the designated particle is on a target cell;
/// occupy — some particle is on `goal.cell`; reach — the occupied cells equal
/// `goal.configuration`. In a world with exits, collect also requires at most
/// `goal.allow_loss` initial particles lost; in a world with sensitive cells every goal
/// requires that no particle rests on one after any command (unless
/// `goal.ignore_sensitive`).
Validation validate(const World& world, const Model& model, const Plan& plan, const Goal& goal);

}  // namespace tilt::checkers
