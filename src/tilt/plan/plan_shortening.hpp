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
  const analysis::PairGraph* pairs = nullptr;  ///< enables the two-cell tail replacement
  Progress* progress = nullptr;  ///< optional live line: pass, position, current length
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

}  // namespace tilt::plan
