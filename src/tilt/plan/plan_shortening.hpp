#pragma once
// Post-optimisation of a collecting plan: delete short segments while the plan still
// collects, and (small particles, with a pair graph) replace the tail after the first
// moment only two cells are occupied by a shortest merge word of that pair.
//
// Checking a deletion is cheap for small particles because motion is pointwise: if the
// configuration T reached after the shortened prefix is a subset of the configuration S_j
// the original plan had at the same remaining suffix, then T·w ⊆ S_j·w, so the shortened
// plan still collects — no need to simulate to the end. A deletion is accepted only when
// this is proved (subset within a window of steps, or by simulation to the end), so the
// result always collects when the input did. Large particles: each deletion is checked by
// simulating to the end (engine.collected()).
#include <atomic>
#include <cstddef>

#include "tilt/analysis/pair_graph.hpp"
#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/progress.hpp"

namespace tilt::plan {

/// Options of shorten_plan().
struct ShortenOptions {
  std::size_t max_segment = 6;   ///< longest segment tried for deletion
  std::size_t window = 96;       ///< small particles: steps to look for the subset proof
  std::size_t max_passes = 4;    ///< repeat while a pass improves
  /// Small particles: give up a deletion trial after this much work (cells stepped; a
  /// dense configuration counts its words), so long plans over big swarms do not pay the
  /// whole window at every position (0 = no limit).
  std::size_t max_trial_work = 0;
  /// Small particles: once the configurations of the plan's steps hold more than this many
  /// bytes, those behind the trial position are freed and each pass rebuilds them (same
  /// result; the whole plan's cell lists took ~0.9 GB on vascular(2048), ~100 MB on leafBWbig).
  std::size_t max_prefix_bytes = std::size_t{256} << 20;
  const analysis::PairGraph* pairs = nullptr;  ///< enables the two-cell tail replacement
  Progress* progress = nullptr;  ///< optional live line: pass, position, current length
  /// Polled with the clock: once true, it stops as at a time limit (stopped_by_limit).
  const std::atomic<bool>* stop = nullptr;
};

/// What a shorten_plan() run did.
struct ShortenReport {
  bool stopped_by_limit = false;  ///< limits.max_seconds stopped it before its passes were done
  std::size_t passes = 0;         ///< passes started
  std::size_t deleted = 0;        ///< commands removed
};

/// A plan no longer than `plan` that still reaches engine.collected() from `start`
/// (returns `plan` unchanged if it does not collect). Respects limits.max_seconds: the
/// clock is read inside every loop (the segment trials, the subset-proof window, the prefix
/// rebuild), so it stops within a few milliseconds of the deadline on grids of 10^5 cells
/// and returns the shortest plan proved so far (always collecting).
Plan shorten_plan(const Engine& engine, const Bitset& start, const Plan& plan, const Limits& limits,
                  const ShortenOptions& options = {}, ShortenReport* report = nullptr);

/// Small particles: a plan a[0, i) + b[j, end) (the shortest such jump from a into b),
/// then along b deletes every segment b[m, m') it can while walking from the jump, taking
/// the furthest m' each time. Each step is proved: the configuration reached lies inside the
/// preimage of b's final cell under b[m', end) (motion is pointwise, so the rest of b
/// still collects it). With a == b only the deletions, with no window. Both plans must
/// collect from `start` into one cell; the result is never longer than the shorter of a
/// and b. Returns `a` unchanged when either does not collect, when the configurations
/// (one grid bitset per step of either plan) would take more than max_splice_mb, or when
/// limits.max_seconds or `stop` ends it before the jump is chosen. Cost: |a| + |b| steps of
/// the swarm and of every free cell, and up to |a| x |b| subset tests of grid bitsets.
Plan splice_plans(const Engine& engine, const Bitset& start, const Plan& a, const Plan& b, const Limits& limits,
                  const std::atomic<bool>* stop = nullptr);
/// Memory cap of splice_plans() (MiB of configurations).
inline constexpr std::size_t max_splice_mb = 256;

}  // namespace tilt::plan
