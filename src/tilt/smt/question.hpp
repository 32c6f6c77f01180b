#pragma once
// `smt` as one library call (issue 17): the request checked against the world and the
// model (the program's messages), Z3's bounded search under the question's Budget, the
// plan replayed by the independent validator, and the answer's JSON (`tiltlab smt --json`,
// schemas/smt.json) built once for the program and the Python package.
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "tilt/core/limits.hpp"
#include "tilt/smt/bounded_planner.hpp"

namespace tilt::smt {

/// What is asked: the goal and its cells, the horizon, the encoding's options.
struct SmtRequest {
  GoalKind goal = GoalKind::Collect;
  std::optional<std::int32_t> cell;      ///< collect (small particles) or occupy: the cell
  std::optional<std::int32_t> particle;  ///< deliver: the designated particle (else the world's `; deliver`)
  const World* target = nullptr;         ///< reach: a world of the same size whose particles are the goal
  std::string target_name;               ///< reach: its name, for messages
  std::uint32_t max_horizon = 30;
  std::size_t allow_loss = 0;            ///< collect in a world with exits: particles that may be lost (any_loss: all but one)
  bool ignore_sensitive = false;         ///< particles may rest on sensitive cells
  bool prune_repeats = true;             ///< maximal moves: no command twice in a row
  bool want_smt2 = false;                ///< keep the last query as SMT-LIB 2 text
};

/// The answer, with what it was asked under.
struct SmtResult {
  SmtAnswer answer;
  GoalKind goal = GoalKind::Collect;
  Model model;
  bool sticky = false;             ///< sticky targets in force (the engine's resolution)
  std::size_t particle_count = 0;
  std::uint32_t max_horizon = 0;
  bool verified = false;           ///< Found: the validator replayed the plan and it meets the goal
  StopReason stop_reason = StopReason::None;
};

/// Checks the request against `world` (InputError naming --cell, --particle, --target-config
/// or `world_name`, as the program says it), solves horizons 0..max_horizon under `budget`
/// (time: the budget's deadline; memory: its max_memory_mb, default_memory_mb when it sets none) and validates a plan found
/// (std::runtime_error if the validator rejects it: a bug).
SmtResult solve(World world, const Model& model, const SmtRequest& request, const Budget& budget,
                const std::string& world_name);

/// The fields of `tiltlab smt --json` except `world` (docs/json.md).
nlohmann::json to_json(const SmtResult& r);

/// "yes" / "no" / "unknown": the word of exit status 10 / 20 / 30.
const char* answer_word(SmtStatus s);

}  // namespace tilt::smt
