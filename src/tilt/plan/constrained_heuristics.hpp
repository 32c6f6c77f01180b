#pragma once
// The heuristic planners under SPEC.md's exit and sensitive-cell constraints, for small
// particles: every command they take is one the goal allows (analysis::GoalGuard — no more
// lost than --allow-loss, none resting on an avoided sensitive cell), so a plan they return
// meets the goal; where they get stuck they say "limit reached" (died out), never
// infeasible unless it is proven (particles lost before the first move beyond the
// allowance, or — no loss allowed — an occupied pair that cannot merge under the pair
// constraint, analysis::ConstrainedPairs).
// - constrained_greedy: Eppstein's rule on the constrained pair table — the occupied pair
//   with the smallest merge distance whose merge word the whole swarm may follow (the
//   next-closest pairs are tried when a command of the word is refused); with no loss
//   allowed a word that strands an unmergeable pair is not taken. Then, for a requested
//   cell, a shortest allowed walk of the last particle to it.
// - constrained_beam: breadth-first over allowed commands keeping the `width` best states
//   per depth (fewest occupied cells, then the smallest sum of constrained merge
//   distances), duplicates removed; its plan or the greedy one, whichever is shorter.
// CollectAB under the constraints is collect_ab() with a goal (collect_ab.hpp).
#include <cstddef>

#include "tilt/analysis/constrained_search.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/plan/plan_result.hpp"

namespace tilt::plan {

/// Eppstein's pair merging under the goal (see above). Small particles only (LimitReached
/// otherwise). lower_bound: the largest constrained merge distance of the start's pairs
/// when no loss is allowed. nodes_expanded counts merge steps; max_nodes, max_seconds and
/// max_horizon (plan length) are honoured.
PlanResult constrained_greedy(const analysis::GoalGuard& guard, const Limits& limits);

/// Default width of constrained_beam().
inline constexpr std::size_t constrained_beam_width = 256;

/// Forward beam search under the goal, seeded by constrained_greedy (see above). Small
/// particles only. nodes_expanded counts states expanded; width 0 means the default.
PlanResult constrained_beam(const analysis::GoalGuard& guard, const Limits& limits, std::size_t width);

}  // namespace tilt::plan
