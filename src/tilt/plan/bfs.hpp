#pragma once
// Alg. 1 of the paper (Mahadev et al., CASE 2016, "OptimalCollecting"): breadth-first
// search over configurations, kept as the paper describes it so that its node counts can
// be set beside the paper's (../shared/worlds/README.md). It is the reference for
// fidelity, not for speed: use exact_search() for real work.
//
// Exactly as in the paper: a list C of configurations with parent pointers; the pointer p
// walks the list; while |C[p]| is not collected, each command in the paper's order
// u, d, r, l (then f, b in 3D) is applied to C[p] and the result appended when it is not
// already in the list; then p advances. The collected configuration is recognised when
// the pointer reaches it, not when it is generated.
#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/plan/plan_result.hpp"

namespace tilt::plan {

/// Alg. 1 of the paper: breadth-first search over configurations from `start`, pruning
/// configurations already in the tree, stopping at the first collected one (goal:
/// engine.collected()). `nodes_expanded` counts configurations taken from the queue
/// (the paper's pointer p at the end, 1-based: the root and the collected configuration
/// included); `note` also gives the list length e (configurations generated). Found and
/// optimal with the shortest plan; Infeasible when the reachable set is exhausted;
/// LimitReached (lower bound = the last BFS depth completed + 1) when a limit stops it.
PlanResult paper_bfs(const Engine& engine, const Bitset& start, const Limits& limits);

}  // namespace tilt::plan
