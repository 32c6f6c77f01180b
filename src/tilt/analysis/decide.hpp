#pragma once
// The front door of the collectability question (`tiltlab analyze`, Python's
// `tiltlab.analyze`): the verdict of analyze() under one budget, with the command's
// default memory limit, the independent validator's replay of any plan it found, and the
// answer in the JSON vocabulary of docs/json.md.
#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include "tilt/analysis/verdict.hpp"
#include "tilt/core/goal.hpp"
#include "tilt/core/limit_ranges.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/outcome.hpp"

namespace tilt::analysis {

/// An analysis with how it was obtained.
struct Decision : Outcome {
  Analysis analysis;
  Model model;                   ///< the model analysed
  bool sticky = false;           ///< whether sticky targets were in force
  Limits limits;                 ///< the limits it ran under (defaults filled in)
  std::optional<bool> verified;  ///< the validator's answer on analysis.plan (absent without one)
};

/// "yes" / "no" / "unknown": the decision commands' shared answer word (exit 10/20/30).
const char* answer_word(Verdict v);

/// Decides whether the world's particles can be collected under `model` within `budget`
/// (a budget without a memory limit gets tilt::default_memory_mb). The memory limit covers the
/// world too: a world whose own tables exceed it is not analysed (unknown, stop_reason
/// memory). `goal` carries the loss allowance and whether sensitive cells are ignored: in a
/// world with exits or sensitive cells (constrained_search.hpp) the answer is "collectable
/// under them", decided by an unmergeable pair (small particles, no loss allowed) or the
/// constrained search. Throws std::runtime_error if a plan found fails the independent
/// validator (a bug).
Decision decide(const World& world, const Model& model, const Budget& budget, const Goal& goal = {});

/// The decision in the JSON vocabulary (without `world`).
nlohmann::json to_json(const Decision& d, const World& world);

}  // namespace tilt::analysis
