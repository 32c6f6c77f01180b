#pragma once
// Can this swarm be collected, and if not, why? The verdict logic of docs/theory.md:
// cheap sound criteria first (disconnected free space, particles trapped in different
// closed classes), then the pair graph (small particles: a necessary and a sufficient
// condition), then an exact search over reachable configurations within the limits, else
// `unknown`. Large particles: disconnected free space, then the exhaustive search (whose
// exhausted reachable set is the impossibility certificate). Results are values.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tilt/core/direction.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::analysis {

/// The answer to "can the world's particles be collected?".
enum class Verdict { Collectable, NotCollectable, Unknown };

/// Why: the criterion that decided (machine-readable names in to_string).
enum class Reason {
  AlreadyCollected,   ///< the initial configuration is collected
  Disconnected,       ///< particles in different free-space components (Fig. 3a)
  NoTarget,           ///< sticky target: a particle's component has no target cell
  Trapped,            ///< small: particles in two different closed classes (Fig. 3b)
  UnmergeablePair,    ///< small: two initial particles can never merge (necessary condition)
  AllPairsMergeable,  ///< small: every pair reachable from the particles is mergeable (sufficient)
  DiscreteConnected,  ///< small, discrete: all particles in one component (paper Theorem 1, CollectAB)
  StickyDelivery,     ///< large, discrete, sticky: every particle's component has a target (Theorem 4)
  Found,              ///< the configuration search found a collecting plan
  Exhausted,          ///< the configuration search exhausted the reachable set without one (Fig. 3d)
  LimitReached        ///< a limit stopped the analysis before a criterion decided
};

/// "collectable" / "not_collectable" / "unknown".
std::string_view to_string(Verdict v);
/// "already_collected", "disconnected", "no_target", "trapped", "unmergeable_pair",
/// "all_pairs_mergeable", "discrete_connected", "sticky_delivery", "found", "exhausted",
/// "limit_reached".
std::string_view to_string(Reason r);
/// Where the criterion's proof comes from, in words: "paper Theorem 1 (CollectAB)",
/// "paper Fig. 3a", "pair graph (docs/theory.md step 4)", "exact search", ...
std::string_view source(Reason r);

/// The facts the analysis established on the way (absent = not computed).
struct Facts {
  std::int32_t free_cells = 0;               ///< free cells in the world
  std::int32_t particles = 0;                ///< particles considered (after sticky delivery)
  std::int32_t components = 0;               ///< free-space components
  std::int32_t particle_components = 0;      ///< components holding a particle
  std::optional<std::int32_t> sccs;          ///< small: SCCs of the single-particle graph
  std::optional<std::int32_t> closed_classes;  ///< small: closed classes of that graph
  std::optional<std::int32_t> occupied_closed_classes;  ///< small: closed classes holding a particle
  bool pair_graph_built = false;             ///< small: whether the pair graph fit the limits
  std::optional<std::uint64_t> pair_graph_bytes_needed;  ///< small: table size it needs
  std::optional<std::uint64_t> pairs;        ///< small: pairs of free cells
  std::optional<std::uint64_t> mergeable_pairs;  ///< small: mergeable pairs
  std::optional<std::uint64_t> unmergeable_pairs;  ///< small: unmergeable pairs within a component
  std::optional<std::int32_t> max_merge_distance;  ///< small: largest finite merge distance
  std::optional<std::uint64_t> reachable_pairs;  ///< small: pairs reachable from the particle pairs
  std::optional<bool> initial_pairs_mergeable;   ///< small: necessary condition
  std::optional<bool> reachable_pairs_mergeable;  ///< small: sufficient condition
  std::optional<bool> every_configuration_collectable;  ///< small: every pair of cells in the
                                                        ///< particles' components mergeable
  std::optional<std::uint64_t> configurations;  ///< configurations the search stored
  std::optional<std::int32_t> merge_lower_bound;  ///< small: max distance over initial pairs
  double seconds = 0;                        ///< wall-clock time of the analysis
};

/// The analysis result.
struct Analysis {
  Verdict verdict = Verdict::Unknown;  ///< the answer
  Reason reason = Reason::LimitReached;  ///< the deciding criterion
  std::string explanation;             ///< one or two sentences in words
  std::vector<std::int32_t> witness_cells;  ///< grid cells involved (e.g. the two particles)
  /// Regions involved (grid cells, sorted): the two components, the trapped closed classes.
  std::vector<std::vector<std::int32_t>> witness_regions;
  std::optional<Plan> plan;            ///< a collecting plan when the search found one
  Facts facts;                         ///< what was established on the way
};

/// Options of analyze().
struct AnalyzeOptions {
  /// Decide from the paper's theorems (Theorem 1, Theorem 4) as soon as the components are
  /// known, before any pair table or search; false runs only the pair-graph and search
  /// criteria (the differential tests compare the two).
  bool theory_first = true;
};

/// Worlds up to this many free cells get the pair-graph facts even when a cheaper
/// criterion decided (the table then costs at most ~4 MiB); larger ones only when needed.
inline constexpr std::int32_t pair_facts_max_cells = 2048;

/// Analyses whether the world's particles can be collected under `model` (SPEC.md goals:
/// small — one cell; large — one connected set; sticky — all delivered), within `limits`
/// (max_nodes bounds the configurations stored by the search; max_memory_mb bounds the
/// pair graph and the search; max_seconds the whole analysis). With theory_first a world
/// decided by a theorem costs one pass over its cells (components), whatever its size.
Analysis analyze(const World& world, const Model& model, const Limits& limits, const AnalyzeOptions& options = {});

}  // namespace tilt::analysis
