#pragma once
// `simulate` as one library call: the fast engine applies the plan and, when affordable (or
// asked), the independent reference simulator replays it and must agree (else
// std::runtime_error: a bug). The answer's JSON is built once for the program and the
// Python package (`tiltlab simulate --json`, schemas/simulate.json).
#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "tilt/core/direction.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::checkers {

/// When the reference simulator replays the plan too.
enum class CrossCheck {
  Auto,    ///< when its estimated cost is at most auto_cross_check_steps elementary steps
  Always,
  Never
};
/// Reference replays estimated above this many elementary steps are skipped under Auto.
inline constexpr double auto_cross_check_steps = 2e8;

/// Where the particles end.
struct Simulation {
  Plan plan;
  Model model;
  bool sticky = false;                      ///< sticky targets in force (the engine's resolution)
  std::size_t particle_count = 0;           ///< particles at the start
  std::vector<std::int32_t> final_cells;    ///< occupied grid indices after the plan, ascending (z, y, x order)
  std::size_t delivered = 0;                ///< particles absorbed by sticky targets
  std::size_t lost = 0;                     ///< initial particles lost through exits (merged ones by their count)
  bool has_sensitive = false;               ///< the world has sensitive cells
  std::optional<std::size_t> sensitive_step;  ///< first command (1-based) leaving a particle on one
  bool collected = false;                   ///< the collection goal holds
  bool cross_checked = false;               ///< the reference simulator replayed it and agreed
  std::optional<bool> designated_delivered; ///< the `; deliver` particle is on a target (worlds with both)
};

/// Applies `plan` under `model` from the world's particles (see the header comment).
Simulation simulate(const World& world, const Model& model, const Plan& plan, CrossCheck check = CrossCheck::Auto);

/// The fields of `tiltlab simulate --json` except `world` and `note` (docs/json.md).
nlohmann::json to_json(const Simulation& s, const World& world);

}  // namespace tilt::checkers
