#pragma once
// Collection under SPEC.md's exit and sensitive-cell constraints ("Exits, sensitive cells,
// losses"): breadth-first search over configurations in which a command is forbidden when
// it loses more initial particles than the goal allows or leaves a particle resting on a
// sensitive cell. Its first collected configuration is a shortest plan under the
// constraints; an exhausted search proves that none exists. Small particles carry, per
// occupied cell, how many initial particles it holds when the allowance is neither none
// nor all (only then can two plans reaching one configuration differ in what they may
// still lose). Also the cheap impossibility witness: a pair of particles that cannot merge
// by commands that keep both (small particles, no loss allowed).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tilt/core/engine.hpp"
#include "tilt/core/goal.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/world.hpp"

namespace tilt::analysis {

/// Whether a collection goal in this world carries constraints beyond SPEC.md's plain goal:
/// the world has exits, or sensitive cells that the goal does not ignore.
bool constrained(const World& world, const Goal& goal);

/// The loss allowance in force: `goal.allow_loss` capped at one less than the world's
/// initial particles (at least one must remain, or be delivered).
std::size_t loss_allowance(const World& world, const Goal& goal);

/// What constrained_collect() found.
struct ConstrainedResult {
  enum class Status { Found, Infeasible, LimitReached } status = Status::LimitReached;
  StopReason stop_reason = StopReason::None;
  Plan plan;                      ///< a shortest collecting plan (Found)
  std::uint64_t lower_bound = 0;  ///< proven: the plan length, or the depth completed
  std::uint64_t nodes = 0;        ///< states stored
  std::uint64_t memory_bytes = 0; ///< estimate of the store
  std::string explanation;        ///< in words (Infeasible: why)
  std::vector<std::int32_t> witness_cells;  ///< Infeasible: particles involved, if any
};

/// Breadth-first search from the engine's start under the goal's constraints (collect
/// only; `goal.cell` asks small particles to end on that cell). Honours max_nodes (states
/// stored), max_memory_mb, max_seconds and max_horizon.
ConstrainedResult constrained_collect(const Engine& engine, const Goal& goal, const Limits& limits);

/// Small particles, no loss allowed: two initial particles that no sequence of commands,
/// each keeping both of them (no exit entered, no sensitive rest unless ignored), brings
/// into one cell — a proof that the swarm cannot be collected. Checks at most `max_pairs`
/// pairs; nothing when none is found.
std::optional<std::pair<std::int32_t, std::int32_t>> unmergeable_pair(const Engine& engine, const Goal& goal,
                                                                      std::size_t max_pairs = 256);

}  // namespace tilt::analysis
