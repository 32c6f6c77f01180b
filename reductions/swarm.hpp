#pragma once
// Sparse large-particle maximal-move stepping with particle identities: a configuration
// is the list of occupied cells in identity order (index 0 is the designated particle).
// In every obstacle-free segment along the command the particles end on the cells at the
// segment's far end in their order (SPEC.md "maximal + large"); the segment front of a
// cell is Engine::slide, so the geometry comes from the core engine, while the cost is
// O(p log p) for p particles instead of O(free cells) — what makes the exhaustive search
// of gadget worlds (hundreds of particles in tens of thousands of cells) affordable.
// tests/reductions checks it against Engine::apply and Engine::track.
#include <array>
#include <cstdint>
#include <vector>

#include "tilt/core/direction.hpp"
#include "tilt/core/world.hpp"

namespace tilt::reductions {

/// Steps particle lists under large particles with maximal moves (non-sticky).
class Swarm {
 public:
  /// `world` must outlive the Swarm.
  explicit Swarm(const World& world);

  /// The world.
  const World& world() const { return *world_; }
  /// Moves every particle of `cells` (grid indices, any order, distinct) by command d in
  /// place; cells[i] stays particle i's cell.
  void apply(std::vector<std::int32_t>& cells, Direction d) const;
  /// Applies a plan in place.
  void apply(std::vector<std::int32_t>& cells, const Plan& plan) const;

 private:
  const World* world_;
  std::array<std::int32_t, 6> step_{};
  // key_[d][dense cell] = (dense index of its segment front << 36) | (distance to it << 16).
  std::array<std::vector<std::uint64_t>, 6> key_;
  mutable std::vector<std::uint64_t> scratch_;
  mutable std::vector<std::uint16_t> count_;  // particles per segment front, by dense index (kept zero)
};

}  // namespace tilt::reductions
