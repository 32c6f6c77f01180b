#pragma once
// Virtual walls (SPEC.md "Exits, sensitive cells, losses", `tiltlab repair`): the fewest
// free cells to turn into obstacles so that the collection goal becomes achievable. The
// candidates are the free cells that are not exits, targets, or occupied at the start.
// Method: exhaustive search by increasing wall count k = 0, 1, …, max_walls over every
// k-set of candidates in lexicographic order, each repaired world decided by
// analysis::decide under the goal's constraints; the first collectable one is minimal
// when every smaller set was decided. A plan for it comes from the collect front door
// (validated there). Exact only while the sets fit `max_sets`; beyond, the answer is
// unknown (no heuristic answer is given).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tilt/core/goal.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::plan {

/// What to repair.
struct RepairRequest {
  std::size_t max_walls = 2;         ///< largest wall count tried
  Goal goal;                         ///< loss allowance, sensitive cells (collect only)
  std::uint64_t max_sets = 100'000;  ///< wall sets decided at most
};

/// The answer.
struct RepairResult {
  enum class Status { Found, Impossible, Unknown } status = Status::Unknown;
  std::vector<std::int32_t> walls;  ///< the cells turned into obstacles (Found)
  std::optional<World> repaired;    ///< the world with them (Found)
  Plan plan;                        ///< a validated collecting plan for it (Found)
  bool minimal = false;             ///< Found: every smaller wall set was decided not collectable
  std::uint64_t sets_checked = 0;   ///< wall sets decided
  std::size_t candidates = 0;       ///< cells that may become walls
  std::string explanation;          ///< in words
};

/// The world with `walls` turned into obstacles (particles, metadata and the designated
/// particle kept).
World with_walls(const World& world, const std::vector<std::int32_t>& walls);

/// Searches for the fewest walls (see above) within `budget`.
RepairResult repair(const World& world, const Model& model, const RepairRequest& request, const Budget& budget);

}  // namespace tilt::plan
