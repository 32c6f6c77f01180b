#pragma once
// Exhaustive delivery search (the reduction's own verifier, trusting no planner): breadth-
// first search over every configuration of large particles under maximal moves reachable
// from the world's start. A configuration is the list of particle cells in identity order
// (the designated particle first), stepped by reductions::Swarm; identities are kept, so a
// configuration and its relabelling count twice — exact all the same, and in the gadget
// worlds no two particles can ever trade places, so nothing is counted twice there. It
// answers "can the designated particle reach a target cell?" exactly, with a shortest plan
// when it can, or reports that a limit was hit.
#include <cstdint>
#include <string>

#include "tilt/core/direction.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/world.hpp"

namespace tilt::reductions {

/// Outcome of search_delivery.
struct DeliverySearch {
  /// Delivered: a plan exists (and `plan` is a shortest one); Undeliverable: every
  /// reachable configuration was seen and none has the designated particle on a target;
  /// LimitReached: stopped by a limit before deciding.
  enum class Status { Delivered, Undeliverable, LimitReached } status = Status::LimitReached;
  Plan plan;                     ///< for Delivered
  std::uint64_t configurations = 0;  ///< distinct configurations stored
  std::uint64_t expanded = 0;    ///< configurations whose successors were generated
  double seconds = 0;            ///< wall-clock time
  double memory_mb = 0;          ///< peak size of the search's own tables
  std::string limit;             ///< which limit stopped it ("nodes", "seconds", "memory")
};

/// "delivered" / "undeliverable" / "limit reached".
std::string to_string(DeliverySearch::Status s);

/// Decides delivery of world.designated() to a target cell under large particles and
/// maximal moves (no sticky targets) by exhaustive BFS. Limits: max_nodes bounds the
/// expanded configurations, max_seconds the time, max_memory_mb the tables, max_horizon
/// the plan length (depth). Throws std::invalid_argument when the world names no
/// designated particle.
DeliverySearch search_delivery(const World& world, const Limits& limits = {});

}  // namespace tilt::reductions
