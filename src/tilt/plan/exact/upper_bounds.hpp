#pragma once
// Internal to the exact solver: upper bounds — collecting plans found before or beside
// the search. The shorter the best one, the fewer nodes the search stores (it keeps only
// nodes that could lead to a strictly shorter plan), and when it is optimal the search
// ends as soon as its lower bound reaches it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tilt/core/bitset.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/plan/exact/merge_tables.hpp"
#include "tilt/plan/exact_search.hpp"

namespace tilt::plan::exact {

/// The shortest collecting plan known, and a note of the upper bounds tried.
struct Incumbent {
  Plan plan;
  bool has_plan = false;
  std::uint64_t length = no_bound;
  std::string tried;  ///< "greedy 78, backward beam 39, ..." (for the result's note)
  std::string note;   ///< a remark on the caller's plan, when it was ignored

  /// Takes `p` when it is shorter than the best known.
  bool offer(Plan p) {
    if (p.size() >= length) return false;
    plan = std::move(p);
    has_plan = true;
    length = plan.size();
    return true;
  }
  void record(const std::string& what) { tried += (tried.empty() ? "" : ", ") + what; }
};

/// Whether `plan` collects the swarm from `start` (into `cell` when one is asked for),
/// replayed with the engine: a plan from elsewhere is checked before it is trusted.
bool collects(const Engine& engine, const Bitset& start, const Plan& plan, std::optional<std::int32_t> cell);

/// The caller's plan (ExactOptions::incumbent) when it collects; otherwise a note.
Incumbent caller_incumbent(const Engine& engine, const Bitset& start, const ExactOptions& options,
                           std::optional<std::int32_t> cell);

/// Letters (automaton commands) as a plan.
Plan to_plan(const Automaton& A, const std::vector<int>& letters);

/// Greedy pair merging (Eppstein's rule: merge the pair with the shortest merge word, walk
/// it, repeat), then the walk to the asked cell; until `seconds` (absolute on `clock`).
/// Nothing when impossible or too long.
std::optional<std::vector<int>> greedy_letters(const Automaton& A, const Tables& T, const std::uint64_t* start,
                                               const Deadline& clock, double seconds);

/// Forward beam guided by the search's own bounds: from the start, keep per depth the
/// `width` children with the smallest key, until a collected configuration appears. The
/// key is the lower bound h (ties: fewer particles) or, with particle_weight w > 0, h + w *
/// log2(particles) (ties: smaller h): the bound of a large configuration underestimates
/// more, and neither ranking wins everywhere. Used once the quadruple table exists: the
/// exact bounds steer it far better than the backward beam's set sizes, and on hard
/// instances the last A* bucket (f = the optimum) is mostly spent looking for a plan of
/// that length when the incumbent is one command longer. Returns the letters of a plan
/// shorter than `below`, or nothing.
std::optional<std::vector<int>> forward_beam(const Automaton& A, const Tables& T, const std::uint64_t* start,
                                             std::size_t width, double particle_weight, std::uint64_t below,
                                             const Deadline& clock, double seconds);

}  // namespace tilt::plan::exact
