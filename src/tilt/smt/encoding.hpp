#pragma once
// The k-step propositional encodings of the four motion models (plus sticky targets) and
// of the four goals, written as CNF through CnfBuilder. One Boolean occupancy variable per
// free cell and step, a one-hot command choice per step, optional position variables of a
// tracked particle (deliver). See docs/smt.md for each encoding and its size per step.
#include <cstdint>
#include <optional>
#include <vector>

#include "tilt/core/direction.hpp"
#include "tilt/core/goal.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"
#include "tilt/smt/cnf_builder.hpp"

namespace tilt::smt::detail {

/// Incrementally extended k-step encoding; add_step() appends one command step.
class Encoding {
 public:
  /// Encodes step 0 (the engine's start configuration). `designated` is the tracked
  /// particle's cell (required for GoalKind::Deliver). `prune_repeats` forbids the same
  /// command twice in a row under maximal moves (idempotent there, so no shortest plan
  /// repeats a command). Throws std::invalid_argument for an inconsistent goal.
  Encoding(const World& world, const Model& model, const Goal& goal,
           std::optional<std::int32_t> designated, bool prune_repeats, CnfBuilder& cnf);

  /// Steps encoded so far (the horizon).
  int horizon() const { return static_cast<int>(occ_.size()) - 1; }
  /// Appends step horizon() -> horizon()+1.
  void add_step();
  /// A literal that, when true, forces the goal at the current horizon (adds its clauses).
  Lit goal_literal();
  /// The command variable of step t (0-based) and direction index (into directions()).
  Lit command(int t, std::size_t dir) const { return cmd_[static_cast<std::size_t>(t)][dir]; }
  /// The available commands, in the order of command().
  const std::vector<Direction>& directions() const { return dirs_; }
  /// Bytes of the per-step literal tables and move tables (not the CnfBuilder's).
  std::size_t memory_bytes() const;
  /// The model in force (sticky resolved as by Engine).
  const Model& model() const { return model_; }
  /// Occupancy literal of dense free cell c at step t.
  Lit occupied(int t, std::int32_t c) const { return occ_[static_cast<std::size_t>(t)][static_cast<std::size_t>(c)]; }

 private:
  Lit define_cases(const std::vector<Lit>& cmds, std::vector<std::vector<Lit>> sets, const std::string& name);
  std::string cell_name(char kind, int t, std::int32_t dense) const;
  Lit collect_large_connected(const std::vector<Lit>& occ);
  /// Collect's plain goal at the current horizon (no loss condition).
  Lit collected();
  /// Worlds with exits, collect: no more initial particles lost than allowed.
  Lit kept_enough();
  /// "at least m of `lits` are true" (a sequential counter).
  Lit at_least(const std::vector<Lit>& lits, std::size_t m);

  const World& world_;
  Model model_;
  Goal goal_;
  bool prune_;
  CnfBuilder& cnf_;
  std::vector<Direction> dirs_;
  std::vector<bool> target_;                                // per dense cell (sticky only)
  std::vector<bool> absorb_;                                // per dense cell: exit, or sticky target
  std::vector<std::vector<std::int32_t>> lose_;             // small: [dir] cells whose particle is lost
  bool has_exits_ = false;
  bool avoid_ = false;                                      // sensitive cells forbidden as rests
  std::size_t initial_ = 0;                                 // the world's initial particles
  std::size_t allowance_ = 0;                               // collect: initial particles that may be lost
  bool count_losses_ = false;                               // small, 0 < allowance < initial - 1: per particle
  std::vector<std::vector<std::vector<Lit>>> part_;         // count_losses_: [particle][step][cell]
  std::vector<std::vector<std::vector<std::int32_t>>> pre_;  // small: [dir][cell] preimage
  std::vector<std::vector<std::vector<std::int32_t>>> seg_;  // large: [dir] segments, front first
  std::size_t particles_ = 0;                                // at step 0
  bool track_ = false;
  std::vector<std::vector<Lit>> occ_, pos_, cmd_;
  std::vector<Lit> del_;
};

}  // namespace tilt::smt::detail
