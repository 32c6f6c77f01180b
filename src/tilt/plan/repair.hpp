#pragma once
// Virtual walls (`tiltlab repair`, SPEC.md "Virtual walls"): the fewest extra obstacle
// cells that make the world's particles collectable, chosen among the free cells that are
// not exits, targets or occupied at the start. Exact for small counts: the sets of k
// candidate cells, k = 0, 1, 2, ..., are decided one by one by the analysis front door
// (analysis::decide), so the first k with a collectable set is the minimum — proven when
// every smaller set was decided not collectable. Candidates are tried nearest to the
// analysis witness first (the trapped class, the unmergeable pair), which finds a set early
// without changing what is proven. Where a size has more sets than the budget allows, random
// sets of that size are tried instead, and a set found that way is marked as not proven
// minimal. Walls never join free-space components, so a world whose particles lie in two
// components is answered at once: no number of walls helps.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tilt/analysis/verdict.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/outcome.hpp"
#include "tilt/core/world.hpp"
#include "tilt/plan/collect.hpp"

namespace tilt::plan {

/// The walls `repair` tries at most when the request names none.
inline constexpr std::uint32_t repair_default_max_walls = 3;

/// What to repair.
struct RepairRequest {
  std::uint32_t max_walls = repair_default_max_walls;  ///< the largest set tried
  /// Sizes with at most this many sets (together with the smaller sizes) are tried
  /// exhaustively; larger ones by random sets.
  std::uint64_t max_exhaustive_sets = 200'000;
  std::uint64_t seed = 1;  ///< the random sets' seed
  /// Worlds with exits: initial particles a plan may lose (`any_loss`: all but one); worlds
  /// with sensitive cells: whether particles may rest on them (the goal of `collect`).
  std::size_t allow_loss = 0;
  bool ignore_sensitive = false;
};

/// What `repair` found.
struct RepairResult : Outcome {
  /// Collectable: `walls` make the world collectable (an empty list: it already is);
  /// NotCollectable: proven that no set of at most max_walls candidates does (or, with
  /// reason Disconnected, that no number of walls does); Unknown: a limit or an undecided
  /// set stopped the proof.
  analysis::Verdict answer = analysis::Verdict::Unknown;
  std::vector<std::int32_t> walls;  ///< grid cells to turn into obstacles
  bool minimal = false;             ///< proven: no set with fewer walls makes it collectable
  /// Every set of fewer walls than this was decided not collectable.
  std::uint32_t none_below = 0;
  Model model;                       ///< the model repaired for
  bool sticky = false;               ///< whether sticky targets were in force
  std::uint32_t max_walls = 0;       ///< the request's bound
  std::uint64_t candidates = 0;      ///< free cells that may become walls
  std::uint64_t sets_decided = 0;    ///< candidate sets analysed
  std::uint64_t sets_unknown = 0;    ///< of those: the analysis could not decide
  std::string method;                ///< "exhaustive", "random sets", "theory (...)"
  analysis::Reason original_reason = analysis::Reason::LimitReached;  ///< the world's own verdict
  std::optional<World> repaired;     ///< the world with the walls (when found)
  std::optional<CollectResult> plan; ///< `collect` (auto) on the repaired world, validated
};

/// Answers the repair question for the collection goal of `model`; see the header comment.
/// Throws InputError for a request that does not fit (max_walls over 64).
RepairResult repair(const World& world, const Model& model, const RepairRequest& request, const Budget& budget);

/// `world` with `walls` turned into obstacles (particles, metadata and dimensions kept).
World with_walls(const World& world, const std::vector<std::int32_t>& walls);

/// The result in the JSON vocabulary of docs/json.md (`walls` as [x, y] or [x, y, z]).
nlohmann::json to_json(const RepairResult& r, const World& world);

}  // namespace tilt::plan
