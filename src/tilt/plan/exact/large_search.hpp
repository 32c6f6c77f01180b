#pragma once
// Internal to the exact solver: the large-particle search.
#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/plan/exact_search.hpp"

namespace tilt::plan::exact {

/// Breadth-first search over reachable configurations (grid bitsets, Engine::apply,
/// Engine::collected): optimal when found, Infeasible when the reachable set is exhausted,
/// and optimal at once when the caller's incumbent meets the breadth-first depth.
PlanResult search_large(const Engine& engine, const Bitset& start, const Limits& limits, const ExactOptions& options,
                        Deadline& clock);

}  // namespace tilt::plan::exact
