// The exact solver (see exact_search.hpp and docs/algorithms.md "Exact solver"); its parts
// are in exact/: the automaton, the merge tables, the bounds, the upper bounds and the
// small- and large-particle searches.
#include "tilt/plan/exact_search.hpp"

#include "tilt/plan/exact/large_search.hpp"
#include "tilt/plan/exact/small_search.hpp"
#include "tilt/plan/exact/test_hooks.hpp"

namespace tilt::plan {

PlanResult exact_search(const Engine& engine, const Bitset& start, const Limits& limits, const ExactOptions& options) {
  Deadline clock(limits.max_seconds);
  if (engine.model().large()) return exact::search_large(engine, start, limits, options, clock);
  return exact::SmallSearch(engine, start, limits, options, clock).run();
}

namespace detail {

PlanResult exact_search_sub_swarm_anywhere(const Engine& engine, const Bitset& start, const Limits& limits,
                                          const ExactOptions& options) {
  Deadline clock(limits.max_seconds);
  return exact::SmallSearch(engine, start, limits, options, clock, true).run();
}

}  // namespace detail
}  // namespace tilt::plan
