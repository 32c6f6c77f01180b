#pragma once
// The thorough planner for small particles, anytime: it starts from the fast heuristic's
// plan (the same call as `tiltlab collect --algorithm greedy`, so it is never longer) and
// keeps improving it until the time budget ends or the caller raises the stop flag, then
// returns the best plan seen. The improving moves, each accepted only when the plan it
// gives is shorter and collects (replayed by the engine):
//   * small worlds: the exact solver on the whole start with the best plan as incumbent —
//     it may prove it optimal, which ends the run — then on the suffixes after the first
//     moments the swarm is down to n/2, n/4, ... cells;
//   * the backward beam (beam.hpp) from the whole start at the thorough width, then
//     restarts from the configurations a few letters into the best plan (the beam's plans
//     vary by several per cent between such starts), each round a little wider; every beam
//     meets the best plan (BeamOptions::incumbent): a kept set holding the configuration
//     after k of its letters gives a plan of k + depth letters, the crossing of the two
//     (beams from the whole start meet the other plans kept for splicing too);
//     optionally (off by default: it did not pay on the leaf) some restarts rank their
//     sets with the look-ahead of BeamOptions or prune by it;
//   * every new plan is spliced with itself and with the plans found before
//     (splice_plans: the longest provable segment deletions and crossings), then
//     post-optimised (shorten_plan) when it comes near the best.
// What each move gained on the leaf and the Moving AI maps: docs/algorithms.md, "The
// thorough planner".
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>

#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/plan/plan_result.hpp"

namespace tilt::plan {

/// The budget of thorough_collect() when Limits::max_seconds is 0: long enough for the
/// leaf (8,493 cells) to get well below the wide beam's plan, short enough to wait for.
inline constexpr double thorough_default_seconds = 30;

/// Options of thorough_collect().
struct ThoroughOptions {
  std::optional<std::int32_t> cell;       ///< collect in this grid cell
  /// The budget when limits.max_seconds is 0 (0: thorough_default_seconds); the fast
  /// heuristic's first plan then runs without a time limit.
  double budget_seconds = 0;
  /// Polled between and inside the searches: once true, the best plan so far is returned.
  const std::atomic<bool>* stop = nullptr;
  /// Live line: best length so far (upper), the lower bound, the current move (note).
  Progress* progress = nullptr;
  /// Called with the elapsed seconds and the new length whenever the best plan improves
  /// (the first time for the fast heuristic's plan): a length-against-time curve.
  std::function<void(double, std::size_t)> on_improve;
  /// Width of the first beam (0: thorough_beam_width); the restarts begin at a third of
  /// it and double each round.
  std::size_t width = 0;
  /// The improving moves, all on by default; switched off only to measure what each gives.
  bool exact = true;     ///< exact solver (whole start and suffixes) on small worlds
  bool restarts = true;  ///< restarts of the backward beam
  bool shorten = true;   ///< splices and the post-optimisation of every new plan
  /// The beams meet the best plan (BeamOptions::incumbent): a set that holds the
  /// configuration after k letters of it gives a plan of k + depth letters.
  bool meet = true;
  /// The beams from the whole start also meet the other plans kept for splicing
  /// (BeamOptions::more_incumbents).
  bool meet_pool = true;
  /// Every lookahead_every-th restart beam (0: none) ranks its sets with the look-ahead of
  /// lookahead_samples far-point samples (BeamOptions::lookahead_samples; 0: the exact
  /// reach levels, capped at 32; thorough_lookahead_* below). Off by default: no variant
  /// beat the plain restarts on the leaf (docs/algorithms.md, "The thorough planner",
  /// fifth session).
  std::size_t lookahead_every = 0;
  std::size_t lookahead_samples = 128;
  /// The first beam from the whole start with the look-ahead, at a third of the width.
  bool lookahead_first = false;
  /// Once the meeting rounds are idle (no shorter plan for 8 rounds), every restart with the
  /// look-ahead at the slowly growing widths instead of doubling them.
  bool lookahead_idle = false;
  /// Every meeting beam prunes with the samples' bound (BeamOptions::lookahead_prune), ranked
  /// by the plain score (lambda 0) unless it is a look-ahead beam.
  bool lookahead_prune = false;
};

/// The look-ahead restarts of thorough_collect (BeamOptions): the distances of this many
/// far-point samples into each of the best 2 x width new sets, from the depth where some
/// set leaves at most thorough_lookahead_outside of the start cells outside, ranked by
/// score - thorough_lookahead_lambda x the sum of those distances (scaled to every start cell).
inline constexpr double thorough_lookahead_outside = 0.6;
inline constexpr double thorough_lookahead_lambda = 0.1;

/// Anytime thorough collection of small particles (discrete or maximal moves); see above.
/// The budget is limits.max_seconds, else options.budget_seconds, else
/// thorough_default_seconds; the fast
/// heuristic's first plan gets the caller's limits unchanged (so that it matches
/// `--algorithm greedy`). Status: Found with the best plan (optimal when the exact solver
/// proved it or it meets the lower bound), also when the budget or the stop flag ended the
/// improvement; Infeasible when proven; LimitReached without a plan when no plan was found.
/// lower_bound: the strongest bound computed (pair merge distances on worlds of up to
/// thorough_pair_cells free cells, the exact solver's on small ones). The note lists the
/// improvements (move, length, time).
PlanResult thorough_collect(const Engine& engine, const Bitset& start, const Limits& limits,
                            const ThoroughOptions& options = {});

/// Worlds up to this many free cells get the pair graph (lower bound, two-cell tails).
inline constexpr std::int32_t thorough_pair_cells = 6000;
/// Worlds up to this many free cells get the exact solver (whole start and suffixes).
inline constexpr std::int32_t thorough_exact_cells = 320;

}  // namespace tilt::plan
