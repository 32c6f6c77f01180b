#pragma once
// The part of every answer that says how it was obtained — shared by plans, analyses, SMT
// queries and reductions: why the search stopped, the bounds it proved or found (each upper
// bound with the algorithm that found it), what it counted, its peak memory and its time.
// `note` is for people only: no code reads it (branch on `stop_reason` instead).
#include <cstdint>
#include <string>
#include <vector>

#include "tilt/core/limits.hpp"

namespace tilt {

/// A plan length some algorithm achieved.
struct UpperBound {
  std::uint64_t length = 0;  ///< commands
  std::string algorithm;     ///< who found it ("greedy", "beam", "exact", …)
};

/// How an answer was obtained.
struct Outcome {
  StopReason stop_reason = StopReason::None;  ///< why the search stopped early (None: it did not)
  std::uint64_t lower_bound = 0;              ///< proven lower bound on the optimum (plan length)
  std::string lower_bound_method;             ///< which argument proved it (empty when 0 or trivial)
  std::vector<UpperBound> upper_bounds;       ///< plan lengths found, with who found each
  std::uint64_t nodes_expanded = 0;           ///< configurations expanded
  std::uint64_t nodes_generated = 0;          ///< configurations generated (0 when not counted)
  std::uint64_t peak_memory_mb = 0;           ///< the search's own storage at its peak (estimate)
  double seconds = 0;                         ///< wall-clock seconds
  std::string note;                           ///< a short remark for people

  /// Records an upper bound (keeps the list sorted shortest first, one entry per algorithm).
  void add_upper_bound(std::uint64_t length, const std::string& algorithm);
  /// Raises the lower bound to `bound` (proven by `method`) when that is stronger.
  void raise_lower_bound(std::uint64_t bound, const std::string& method);
  /// Appends a remark to `note` ("; " between remarks).
  void remark(const std::string& text);
};

}  // namespace tilt
