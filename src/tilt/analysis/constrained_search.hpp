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

/// A forward walk under the goal's constraints, for the heuristic planners (greedy, beam,
/// CollectAB under exits and sensitive cells): the state a plan prefix has reached and
/// whether a command may follow it — the same rule as constrained_collect(): a command is
/// refused when the initial particles lost so far would exceed loss_allowance(), when it
/// would leave no particle, or (sensitive cells not ignored) when a particle would rest on
/// a sensitive cell after it.
class GoalGuard {
 public:
  /// A plan prefix's end: the configuration, the initial particles on each grid cell (kept
  /// only for small particles when the allowance is neither none nor all), the lost count.
  struct State {
    Bitset config;
    std::vector<std::uint32_t> count;
    std::uint64_t lost = 0;
  };
  GoalGuard(const Engine& engine, const Goal& goal);
  /// The start; nullopt when the particles an exit loses before the first move exceed the
  /// allowance (then no plan exists).
  std::optional<State> start() const;
  /// Applies d to s when the goal allows it and returns true; otherwise returns false and
  /// leaves s unchanged.
  bool step(State& s, Direction d) const;
  /// Whether s ends a plan for the goal (Engine::collected, and on goal.cell if asked).
  bool collected(const State& s) const;
  /// A key equal for two states exactly when every continuation is allowed from both alike.
  std::string key(const State& s) const;
  /// Small particles: where a lone particle at grid cell c is after d, or no_cell when d
  /// would lose it or leave it resting on a sensitive cell the goal avoids.
  std::int32_t lone_step(std::int32_t c, Direction d) const;
  std::size_t allowance() const { return k_; }
  bool avoids_sensitive() const { return avoid_; }
  const Engine& engine() const { return *engine_; }
  const Goal& goal() const { return goal_; }

 private:
  const Engine* engine_;
  Goal goal_;
  std::size_t k_;
  bool avoid_, counts_, small_;
};

/// Merge distances of pairs of small particles under the goal's constraints on the pair
/// itself: a command is allowed for the pair when neither particle is lost by it nor rests
/// on an avoided sensitive cell (GoalGuard::lone_step). With no loss allowed every
/// collecting plan moves each occupied pair this way until it merges, so the largest
/// distance over occupied pairs is a lower bound and an unmergeable pair a proof; with
/// losses allowed it is only a guide. One backward breadth-first search from the merged
/// pairs; a full n x n table of 16-bit distances over dense free-cell indices.
class ConstrainedPairs {
 public:
  /// Worlds with more free cells get no table (build() returns nullopt).
  static constexpr std::int32_t max_cells = 4096;
  /// Builds the table; nullopt beyond max_cells, over limits.max_memory_mb or max_seconds.
  static std::optional<ConstrainedPairs> build(const GoalGuard& guard, const Limits& limits);
  /// Merge distance of the particles at grid cells a and b (0 when equal, -1 never).
  std::int32_t distance(std::int32_t a, std::int32_t b) const;
  /// A shortest allowed merge word of the particles at grid cells a and b (empty when they
  /// are equal or cannot merge): each command lowers the distance by one, the first such
  /// in the world's letter order.
  Plan merge_word(std::int32_t a, std::int32_t b) const;
  std::uint64_t memory_bytes() const { return table_.size() * sizeof(std::uint16_t); }

 private:
  const GoalGuard* guard_ = nullptr;
  std::size_t n_ = 0;
  std::vector<std::uint16_t> table_;
};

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
