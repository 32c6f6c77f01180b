#pragma once
// The fast engine: applies global commands to a configuration (a bitset over grid cells).
// Small particles with discrete moves: one masked shift of the whole bitset (a few word
// operations per 64 cells). Small + maximal: every occupied cell jumps to its precomputed
// stop cell. Large particles, discrete: each run of particles along the command is resolved
// once from the occupied cells (it moves iff the cell beyond its front is empty); maximal:
// one pass over the obstacle-free segments, packing each at its far end. Sticky targets
// absorb (deliver) particles as they enter; exit cells absorb (lose) them in every model.
#include <array>
#include <cstdint>
#include <vector>

#include "tilt/core/bitset.hpp"
#include "tilt/core/direction.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt {

/// Where a lone particle at free grid cell `c` ends after command d under `move` (one
/// step, or a slide to the last free cell, staying put when blocked): the one definition
/// of a lone particle's move. A particle that enters an exit ends on it — it is lost
/// there (Engine::track says no_cell): a step onto an exit, or a slide that stops at the
/// first exit it reaches, never past it. Callers that model no losses (pair graph,
/// automaton, transition graph, backward beam, shortening) run only where the world has
/// no exits: the front doors send such worlds to the constrained searches and heuristics.
std::int32_t lone_move(const World& world, MoveKind move, std::int32_t c, Direction d);

/// The bytes an Engine's tables take for `world` (per direction: a movable mask, stop and
/// segment tables per grid cell, the segments' cells), known before it is built.
std::uint64_t engine_bytes(const World& world);

/// Whether target cells absorb particles under `model` in `world` (what Engine::sticky
/// says, without building the engine): large particles, sticky asked, targets present.
inline bool sticky_targets(const World& world, const Model& model) {
  return model.sticky && model.large() && !world.targets().empty();
}

/// Applies commands under one motion model in one world. Cheap to copy-free share; immutable.
class Engine {
 public:
  /// Precomputes masks, stop tables and segments. `model.sticky` is honoured only for
  /// large particles in a world with target cells.
  Engine(const World& world, Model model);

  const World& world() const { return *world_; }
  /// The model in force (sticky already resolved).
  const Model& model() const { return model_; }
  /// Whether target cells absorb particles.
  bool sticky() const { return model_.sticky; }

  /// Whether the world has exit cells.
  bool has_exits() const { return has_exits_; }

  /// The starting configuration: the world's particles, minus those a sticky target
  /// delivers and those an exit loses before the first move; `delivered` and `lost`
  /// (optional) receive their numbers.
  Bitset start(std::size_t* delivered = nullptr, std::size_t* lost = nullptr) const;
  /// Applies one command in place; returns the number of particles delivered by it and
  /// adds to `lost` (optional) the number of occupied cells lost through exits.
  std::size_t apply(Bitset& config, Direction d, std::size_t* lost = nullptr) const;
  /// Applies a plan in place; returns the number of particles delivered (`lost` as above).
  std::size_t apply(Bitset& config, const Plan& plan, std::size_t* lost = nullptr) const;
  /// Applies one command keeping, per grid cell, how many initial particles it holds
  /// (`count`, indexed by grid cell; merged small particles add up). Returns the number of
  /// initial particles lost through exits; `delivered` (optional) is added to.
  std::size_t apply_counted(Bitset& config, std::vector<std::uint32_t>& count, Direction d,
                            std::size_t* delivered = nullptr) const;
  /// Where the particle at cell `i` of `before` is after command d (large particles keep
  /// their identity; small ones trivially). Returns no_cell when it is absorbed (delivered
  /// or lost).
  std::int32_t track(const Bitset& before, std::int32_t i, Direction d) const;
  /// SPEC.md's goal: small — at most one occupied cell; large — occupied cells connected;
  /// sticky — no particle left (all delivered). In a world with exits (not sticky) at
  /// least one particle must remain. Losses are the caller's to count and bound.
  bool collected(const Bitset& config) const;

  /// Cell where a lone particle at i stops when sliding in direction d (itself if
  /// blocked; the first exit on its way when it would cross one — it is lost there).
  std::int32_t slide(std::int32_t i, Direction d) const { return stop_[static_cast<int>(d)][static_cast<std::size_t>(i)]; }
  /// tilt::lone_move under the engine's move kind (maximal moves read the slide table,
  /// which holds the same cells).
  std::int32_t lone_move(std::int32_t i, Direction d) const {
    return model_.maximal() ? slide(i, d) : tilt::lone_move(*world_, MoveKind::Discrete, i, d);
  }
  /// The free cells whose neighbour in direction d is free (a discrete move takes a lone
  /// particle there, to grid index + shift(d)); the others stay.
  const Bitset& movable(Direction d) const { return movable_[static_cast<std::size_t>(d)]; }
  /// The grid index change of a one-cell step in direction d.
  std::int64_t shift(Direction d) const { return shift_[static_cast<std::size_t>(d)]; }

 private:
  void apply_small_discrete(Bitset& config, Direction d) const;
  void apply_small_maximal(Bitset& config, Direction d) const;
  std::size_t apply_large(Bitset& config, Direction d, std::size_t* lost) const;

  const World* world_;
  Model model_;
  bool has_exits_ = false;
  std::array<std::int64_t, 6> shift_{};             // grid index change per direction
  std::array<Bitset, 6> movable_;                   // cells whose neighbour in d is free
  std::array<std::vector<std::int32_t>, 6> stop_;   // slide destination per cell
  // Segments per direction: cells listed from the front (far end) backwards.
  std::array<std::vector<std::int32_t>, 6> seg_cells_;
  std::array<std::vector<std::int32_t>, 6> seg_begin_;  // offsets into seg_cells_, plus end
  std::array<std::vector<std::int32_t>, 6> seg_of_;     // segment id of each grid cell
};

}  // namespace tilt
