#pragma once
// Beam search for collecting small particles, run BACKWARDS: a plan w collects the start
// configuration S into one cell g iff S is contained in the preimage of {g} under w. The
// search starts from every single cell, repeatedly replaces each set P by its preimages
// pre(P, d) = {q : q·d ∈ P} for every command d, and keeps the `width` best sets per depth
// (largest preimage, with a bonus for the start cells it covers; duplicates removed). The first set that
// contains S yields the plan (its commands in the reverse order of the preimage steps).
//
// Why backwards: forward, the cardinality of a configuration is a poor guide once few
// particles are left far apart (long plateaus); backwards, the preimage of a cell grows
// steadily as the basin it drains, and its size is an informative, cheap (bit-parallel)
// score. On the 8,493-cell leaf it finds plans of 836 moves with width 100, 764 with
// 1,000 and 731 with 3,000 (6 CPU s; docs/benchmarks.md). Both directions need no pair
// graph. A plan found here is always re-checked forwards with the Engine. Each expansion
// is two passes over the words the set spans (plus the shift; a set grown from one cell
// spans few words for a long time): the preimage, then its size, covered start cells,
// change flag and hash together — compiled for AVX-512 too, chosen at run time.
#include <atomic>
#include <cstddef>
#include <optional>
#include <vector>

#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/plan/plan_result.hpp"

namespace tilt::plan {

/// What a beam that ends without a plan leaves behind (BeamOptions::partial): the word of
/// the kept set that covered the most start cells. That set is the preimage of one cell
/// under `word`, so applying `word` forwards gathers those `covered` start cells on one cell.
struct BeamPartial {
  Plan word;
  std::size_t covered = 0;
};

/// Options of beam_collect().
struct BeamOptions {
  std::size_t width = 1000;          ///< sets kept per depth
  std::size_t max_depth = 0;         ///< give up beyond this depth (0: 4 * free cells + 64)
  std::optional<std::int32_t> cell;  ///< collect in this cell (start the search there only)
  /// Score of a set P: |P| + cover_weight * |P & start|. Growing |P| alone always makes
  /// progress (basins grow towards the whole space, which covers any start); weighting the
  /// covered start cells steers towards the start but can stall when it dominates.
  double cover_weight = 1.0;
  /// Optional live line (depth, width, most start cells covered by a kept set, nodes; then
  /// the post-optimisation's pass and position). Drawn only on a terminal.
  Progress* progress = nullptr;
  /// beam_collect_shortened only: use the fast heuristic's settings (light post-optimisation,
  /// no narrow pre-run, named "greedy"). Unset: when width <= greedy_beam_width.
  std::optional<bool> fast;
  /// Polled wherever the clock is read: once true, the search stops as at a time limit.
  const std::atomic<bool>* stop = nullptr;
  /// Stop (LimitReached, DiedOut, "stalled") once no kept set has scored higher
  /// than the best so far for max(stall_depths, depth of that best / 16) depths; 0: never.
  /// The beam can reach a plateau it never leaves (vascular(1024): from depth ~20,000 its
  /// 12 sets all hold 247,468 of the 247,747 cells, each preimage the same size or smaller,
  /// until the depth limit ~10^6 depths and 455 s later).
  std::size_t stall_depths = 0;
  /// When set and the search ends without a plan because it died out, stalled or reached
  /// max_depth: receives the word of the best kept set (BeamPartial).
  BeamPartial* partial = nullptr;
  /// Meet in the middle with a known plan (not with `cell`): a plan that collects `start`.
  /// Besides covering the start, a set kept at depth t also ends well when it contains
  /// the configuration C_k after the first k letters of the incumbent and k + t is shorter
  /// than the best plan so far (the incumbent at first): the plan is incumbent[0, k) + the
  /// set's word (motion is pointwise, so C_k inside the preimage of g collects). The
  /// search then goes on while a shorter one can still appear (depth below the best
  /// length minus one) and returns the shortest; no plan (LimitReached, DiedOut) when none
  /// is shorter than the incumbent. Skipped (noted) when the configurations C_k would take
  /// more than max_incumbent_mb.
  const Plan* incumbent = nullptr;
  /// With an incumbent: the search is not stopped at the best length but runs on to its
  /// own plan (covering the start), stored here whatever its length (cleared first): a
  /// longer plan may still post-optimise below the incumbent. Returned is the shorter of
  /// it and the best crossing.
  Plan* own_plan = nullptr;
  /// With an incumbent: more plans that collect the start, met like it (a kept set at depth t
  /// holding the configuration after k letters of one, with k + t below the best length,
  /// gives that plan's first k letters + the set's word). The incumbent's length stays the
  /// one to beat; all configurations together within max_incumbent_mb (those beyond are
  /// left out); plans that do not collect are skipped.
  const std::vector<Plan>* more_incumbents = nullptr;
  /// Look-ahead (issue 23; 0: off): at a depth, the `lookahead_pool` best sets by the score
  /// above also get an admissible estimate of the letters still needed in front of their
  /// word. A kept set P needs a word u with s·u in P for every start cell s, and motion is
  /// pointwise, so |u| >= dist(s, P), a lone particle's distance from s into P. With the
  /// reach levels R_0 = P, R_{k+1} = R_k | pre(R_k, d) over every command d,
  /// h(P) = min{k : start within R_k} and sum(P) = sum_k |start \ R_k| = sum_s dist(s, P).
  /// Those sets rank first, by (h, sum, score) — or by score - lookahead_lambda * sum when
  /// lookahead_lambda >= 0 — the others after them by the score.
  std::size_t lookahead_pool = 0;
  /// Reach levels computed per set at most (0: until the start is covered); a capped set
  /// counts h = the cap and sum over the levels computed.
  std::size_t lookahead_levels = 0;
  /// Only at depths where some new set leaves at most this many start cells outside (0: at
  /// every depth): the look-ahead for the last depths.
  std::size_t lookahead_missing = 0;
  /// < 0: rank by (h, sum, score); >= 0: by score - lookahead_lambda * sum.
  double lookahead_lambda = -1;
  /// > 0: the estimate from this many start cells only, chosen by farthest-point sampling
  /// (the leaf's tips): h and sum over the samples' distances into P, each found from the
  /// parent's (a child's is at least its parent's minus one) by testing the sample's rings
  /// of lone-particle distance (sparse words) against P — on the leaf a fifth of the reach
  /// levels' work. The sum is scaled by |start| / samples so that lookahead_lambda means
  /// the same.
  std::size_t lookahead_samples = 0;
  /// With an incumbent: drop the pool's sets whose depth + h reaches the best length so far
  /// (no plan through them can be shorter; with samples h is over the samples, still a lower
  /// bound), and the sets outside the pool (not bounded) at those depths. A beam left with
  /// no set ends (LimitReached, DiedOut) — before its own plan.
  bool lookahead_prune = false;
};

/// Memory cap of the incumbent's configurations in beam_collect (MiB).
inline constexpr std::size_t max_incumbent_mb = 256;

/// Backward beam search (see above) for small particles, discrete or maximal moves.
/// Found with the plan (never claimed optimal); LimitReached when a limit (max_seconds,
/// max_memory_mb, max_horizon, max_nodes = sets expanded) or max_depth stops it, or when
/// the beam dies out (every preimage empty or already seen) — a heuristic failure, not a
/// proof. Never returns Infeasible. The clock is read while setting up, before every
/// expansion on grids of 16,384 cells or more (every 64 expansions below) and after the
/// expansions of each depth, so a time limit stops the search within milliseconds
/// (docs/benchmarks.md, "Time limits").
PlanResult beam_collect(const Engine& engine, const Bitset& start, const Limits& limits,
                        const BeamOptions& options = {});

/// The look-ahead's estimate of a set (BeamOptions::lookahead_pool; exposed for tests): h =
/// the largest and sum = the sum of the lone-particle distances from the start cells into
/// `set` (h = lookahead_never when some start cell never reaches it, sum then over the
/// levels computed), over at most `cap` reach levels (0: no cap; capped: h = cap).
struct LookaheadEstimate {
  std::size_t h = 0, sum = 0;
};
inline constexpr std::size_t lookahead_never = std::size_t{1} << 40;
LookaheadEstimate lookahead_estimate(const Engine& engine, const Bitset& start, const Bitset& set, std::size_t cap = 0);

/// Width of the fast heuristic on large grids, and of the narrow run the thorough one makes first.
inline constexpr std::size_t greedy_beam_width = 12;
/// greedy_width() keeps width x grid words per depth near this (width 12 on the leaf's 308 words).
inline constexpr std::size_t greedy_word_budget = 12 * 320;
/// greedy_width() never goes beyond this.
inline constexpr std::size_t greedy_max_width = 1000;
/// Default width of the fast heuristic on `world`: greedy_beam_width on grids of 20,480
/// cells or more; on smaller grids wider, so that a depth costs about as much as on the
/// leaf: greedy_word_budget / (grid cells / 64), at most greedy_max_width.
std::size_t greedy_width(const World& world);
/// Default width of the thorough heuristic (`tiltlab collect --algorithm beam`).
inline constexpr std::size_t thorough_beam_width = 3000;

/// beam_collect followed by shorten_plan (skipped when options.cell is set); the limits
/// cover the whole run. The fast heuristic (BeamOptions::fast): algorithm "greedy",
/// strategy "backward", restarts (a beam that stalls — stall_depths 64 unless set — or dies
/// out leaves its best set's word, which is applied forwards before a new beam starts from
/// the configuration reached; at most 64 cells left under discrete moves: scale_collect's
/// merge and CollectAB steps finish), a light post-optimisation (window 96, 2 passes,
/// segments up to 3).
/// The thorough one ("beam"): first the width-greedy_beam_width beam, whose plan is the
/// fallback (used when a limit stops the wide search, which then gets 90 % of the time
/// left, or when it is shorter), then the wide beam and the full post-optimisation. Under
/// a time limit the wide beam is skipped when the narrow run's time x width ratio x 0.5
/// exceeds the time left; the narrow plan is then post-optimised with all of it. Status:
/// Found when nothing was cut short; LimitReached with `has_plan` (the best verified plan
/// so far; the note says which limit and where) when a limit stopped or skipped the wide
/// search or stopped the post-optimisation; LimitReached without a plan when no beam
/// finished.
PlanResult beam_collect_shortened(const Engine& engine, const Bitset& start, const Limits& limits,
                                  const BeamOptions& options);

}  // namespace tilt::plan
