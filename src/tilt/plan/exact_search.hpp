#pragma once
// The exact collection solver: shortest collecting plans (shortest synchronizing words
// when the start is "every cell full") for every motion model, from any start
// configuration, within limits. See docs/algorithms.md "Exact solver" for the method,
// its guarantees and measurements.
#include <cstdint>
#include <optional>

#include "tilt/core/bitset.hpp"
#include "tilt/core/direction.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/plan/plan_result.hpp"

namespace tilt::plan {

/// Options of exact_search().
struct ExactOptions {
  /// A known collecting plan: an upper bound. It is checked with the engine first and
  /// ignored (with a note) when it does not collect from the start.
  std::optional<Plan> incumbent;
  /// Small particles only: collect in this grid cell (SPEC.md "a command may ask for a
  /// given cell"). Ignored for large particles.
  std::optional<std::int32_t> cell;
  /// Compute quick upper bounds: greedy pair merging and (small particles, beam_width >
  /// 0) the backward beam of that width; the shortest plan known is the incumbent.
  bool greedy_incumbent = true;
  std::size_t beam_width = 1000;
  /// Small particles, once the quadruple table exists: also the forward beam of this
  /// width guided by the search's bounds (0 = none).
  std::size_t forward_beam_width = 1000;
  /// Small particles: also tabulate quadruple merge distances (a stronger lower bound)
  /// when the table fits half the memory limit (n <= 404 free cells).
  bool quadruples = true;
  /// Nodes expanded with the triple bound before the quadruple table is built and the
  /// search restarts with it; 0 builds it first. Unset: max(10000, C(n,4)/2000) (a
  /// fraction of the table's build time), so easy instances never pay for it.
  std::optional<std::uint64_t> quadruples_after;
  /// With the quadruple table: for each triple, the `fourth_cells` fourth cells that raise
  /// its distance most (at most 42; 0 = none), for a local search over the quadruples of
  /// a configuration in place of the triple scan. Fewer only to test the fall-back.
  int fourth_cells = 42;
  /// Small particles: also bound by the axis letter counts (the fewest u/d, l/r (f/b)
  /// commands that merge each pair and triple, summed over the axes).
  bool axis_bounds = true;
  /// Small particles, on worlds too large for the quadruple table (more than 404 free
  /// cells) and with a time limit: the start's bound is raised to the exact
  /// distance of a sub-swarm of the start (a collecting plan collects every part of the
  /// swarm) — 4, 5, ... up to `sub_swarm` particles far apart by pair distance, each solved
  /// by a nested exact search within an eighth of the time left, while they are proven.
  /// Every node's bound then starts from its parent's minus one. 0 = none.
  std::size_t sub_swarm = 6;
  /// Small particles: the bound of each node about to be expanded is also raised to what
  /// a small A* proves about a sub-swarm of `node_sub_swarm` of its particles (4..12; 0 =
  /// none): its two witness quadruples, then the particles farthest from those by pair
  /// distance. Each sub-search expands at most `node_sub_swarm_nodes` configurations and
  /// stops once the node would leave the current bucket; what it proves is cached by sub-swarm. Only nodes
  /// at depth <= `node_sub_swarm_depth` (0 = any), and not while the quadruple table is
  /// still to come. On by default: it pays on the hard seeds in time and memory, and the
  /// open ones end with higher bounds (docs/benchmarks.md, ninth session).
  std::size_t node_sub_swarm = 8;
  std::uint64_t node_sub_swarm_nodes = 2000;
  std::size_t node_sub_swarm_depth = 0;
  /// Small particles: after `parallel_after` nodes expanded one at a time, the search
  /// takes `batch` nodes off the top of the open list at a time and computes their
  /// bounds and children on `threads` threads (0 = one per core, at most 8). Results and
  /// node counts do not depend on `threads`.
  unsigned threads = 0;
  std::size_t batch = 128;
  std::uint64_t parallel_after = 4096;
  /// Live progress line (nodes, depth, bounds); may be null.
  Progress* progress = nullptr;
};

/// Shortest collecting plan for any model (engine.model()), from any start configuration.
/// status Found + optimal=true when proven; Infeasible when proven impossible;
/// LimitReached with the best plan known (if any) and the proven lower bound otherwise.
PlanResult exact_search(const Engine& engine, const Bitset& start, const Limits& limits,
                        const ExactOptions& options = {});

}  // namespace tilt::plan
