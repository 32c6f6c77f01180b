#pragma once
// The independent reference simulator: moves particles one by one, one unit step at a time,
// with nothing but cell lookups — written to be obviously right, never fast. It shares no
// code with the fast engine (tilt/core/engine) beyond the World's cell kinds.
// Maximal moves are unit steps repeated until nothing moves; large particles move only
// when the cell ahead is free and not held by a particle that stays (spread backwards
// from the particles that cannot move).
#include <cstdint>
#include <vector>

#include "tilt/core/direction.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::checkers {

/// A particle state: its cell and whether a sticky target has absorbed it or an exit has
/// lost it.
struct RefParticle {
  Cell cell;
  bool delivered = false;
  bool lost = false;
  bool active() const { return !delivered && !lost; }
};

/// Particle-by-particle simulator. Small particles that meet are kept as separate entries
/// (merging is only visible through occupied_cells()).
class ReferenceSimulator {
 public:
  /// Particles start on the world's initial cells, in grid order; sticky applies to large
  /// particles in worlds with targets and delivers those starting on a target at once.
  ReferenceSimulator(const World& world, Model model);

  /// Applies one command.
  void apply(Direction d);
  /// Applies every command of a plan.
  void apply(const Plan& plan) {
    for (auto d : plan) apply(d);
  }

  /// All particles, in their initial order (identity is kept).
  const std::vector<RefParticle>& particles() const { return particles_; }
  /// Sorted distinct cells of the particles neither delivered nor lost.
  std::vector<Cell> occupied_cells() const;
  /// Number of delivered particles.
  std::size_t delivered() const;
  /// Number of initial particles lost through exits.
  std::size_t lost() const;
  /// SPEC.md's collection goal, checked independently (losses are the caller's to bound;
  /// in a world with exits at least one particle must remain).
  bool collected() const;

 private:
  bool free_at(Cell c) const;
  bool target_at(Cell c) const;
  bool exit_at(Cell c) const;
  bool unit_step(Direction d);  // returns whether anything moved

  const World* world_;
  Model model_;
  bool sticky_;
  bool exits_;
  std::vector<RefParticle> particles_;
};

}  // namespace tilt::checkers
