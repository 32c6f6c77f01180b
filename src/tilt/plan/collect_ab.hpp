#pragma once
// Alg. 2 of the paper (Mahadev et al., CASE 2016): collect a swarm of small particles by
// repeated CollectAB(a, b) — "move a onto b's current position by a shortest control
// sequence, until a and b coincide" — on pairs of occupied cells chosen by one of the
// paper's five rules. Distances are unit-step free-space distances (BFS); the control
// sequence is a shortest path of a (BFS over a's own moves, directions tried in the
// order u d l r f b). Every CollectAB call is recorded with its command count so that the
// Theorem 1 (O(n^3) per pair) and Theorem 3 (O(m n^3) per swarm) bounds can be checked.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "tilt/analysis/constrained_search.hpp"
#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/plan/plan_result.hpp"

namespace tilt::plan {

/// The paper's five pair choices for Alg. 2.
enum class PairStrategy {
  Closest,         ///< a pair at minimum free-space distance (a = lower grid index)
  Furthest,        ///< a pair at maximum free-space distance (a = lower grid index)
  ConnectToFirst,  ///< the first two occupied cells in row-major (grid index) order
  Random,          ///< a uniformly random pair (seeded), a and b in random order
  FirstToLast      ///< the first and the last occupied cell in row-major order
};

/// "closest", "furthest", "connect_to_first", "random", "first_to_last".
std::string_view to_string(PairStrategy s);
/// Parses the names of to_string (also accepts '-' for '_').
std::optional<PairStrategy> parse_pair_strategy(std::string_view s);
/// All five strategies in the paper's order.
inline constexpr PairStrategy all_pair_strategies[] = {PairStrategy::Closest, PairStrategy::Furthest,
                                                       PairStrategy::ConnectToFirst, PairStrategy::Random,
                                                       PairStrategy::FirstToLast};

/// One CollectAB(a, b) call.
struct PairRecord {
  std::int32_t a = 0;                 ///< grid index of a when the call started
  std::int32_t b = 0;                 ///< grid index of b when the call started
  std::uint32_t distance = 0;         ///< free-space distance of a and b at the start
  std::uint64_t commands = 0;         ///< commands the call issued
  std::uint64_t iterations = 0;       ///< shortest-path rounds ("Execute C" steps)
  std::uint64_t occupied_before = 0;  ///< occupied cells before the call
  std::uint64_t occupied_after = 0;   ///< occupied cells after the call
};

/// Alg. 2's answer: a PlanResult plus one record per CollectAB call.
struct CollectAbResult : PlanResult {
  std::vector<PairRecord> pairs;      ///< the calls, in order
  std::uint64_t max_pair_commands = 0;  ///< largest `commands` over the calls
};

/// Alg. 2: repeated CollectAB on pairs chosen by `strategy` (seeded for Random); records
/// per-pair command counts in the result's statistics for the Theorem 1/3 checks.
/// Small particles only (discrete moves as in the paper; maximal moves use shortest
/// sequences of slides and stop with LimitReached if a pair cannot be joined).
/// Status: Found; Infeasible when the occupied cells span several free-space components;
/// LimitReached on limits (max_seconds, max_horizon = plan length, max_nodes = shortest-
/// path searches) or when CollectAB provably cycles. nodes_expanded counts shortest-path
/// searches.
/// With `guard` (exits, sensitive cells; SPEC.md "Exits, sensitive cells, losses") a's
/// shortest sequence keeps a itself (no exit entered, no avoided sensitive cell rested on)
/// and every command must be allowed for the whole swarm (GoalGuard::step): when one is not,
/// the run stops with LimitReached (died out; a heuristic failure, not a proof). A pair
/// whose b is lost (as the allowance permits) ends its call. Infeasible then only when no
/// loss is allowed and the particles lie in different components, or when more start on
/// exits than may be lost. `start` is then the guard's start.
CollectAbResult collect_ab(const Engine& engine, const Bitset& start, PairStrategy strategy, std::uint64_t seed,
                           const Limits& limits, const analysis::GoalGuard* guard = nullptr);

}  // namespace tilt::plan
