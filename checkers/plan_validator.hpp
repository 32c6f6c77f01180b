#pragma once
// The independent plan validator: replays a plan with the reference simulator (never the
// fast engine) and checks the goal. Every plan a planner emits goes through it.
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
};

/// Replays `plan` from the world's initial particles and checks `goal`:
/// collect — SPEC.md's goal (small: one cell, `goal.cell` if given; large: connected;
/// sticky: all delivered); deliver — the designated particle is on a target cell;
/// occupy — some particle is on `goal.cell`; reach — the occupied cells equal
/// `goal.configuration`.
Validation validate(const World& world, const Model& model, const Plan& plan, const Goal& goal);

}  // namespace tilt::checkers
