#pragma once
// The pair graph of small particles (paper Sec. "collecting two particles"): its states are
// the unordered pairs {a, b} of free cells, each command maps a pair to the pair of the two
// particles' images (a merged pair when they land on the same cell). Pair {a, b} is
// mergeable iff a merged state is reachable; one backward BFS from the diagonal gives every
// pair's shortest merge distance at once. This is the lower bound and the merge oracle the
// planners use (they walk distances forward with the Engine: a command d with
// distance(d(a), d(b)) == distance(a, b) - 1 always exists for a mergeable pair).
//
// Storage is memory-lean: one 16-bit distance per pair in a triangular table over the dense
// free-cell indices (2 bytes per pair; the 8,493-cell leaf has 36 M pairs = 72 MB); a world
// whose distances do not fit 16 bits is rebuilt with a 32-bit table.
#include <cstdint>
#include <optional>
#include <vector>

#include "tilt/core/limits.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::analysis {

/// Pair graph of small particles: states = unordered pairs of free cells, one edge per
/// command; distances by one backward BFS from the diagonal.
class PairGraph {
 public:
  /// Shortest merge distance of the particles at grid cells a and b: 0 when a == b,
  /// -1 when they can never be merged (in particular when they lie in different
  /// components of the free space). Both must be free cells.
  std::int32_t distance(std::int32_t a, std::int32_t b) const {
    return distance_dense(world_dense(a), world_dense(b));
  }
  /// Same as distance() for dense free-cell indices (World::dense) i and j.
  std::int32_t distance_dense(std::int32_t i, std::int32_t j) const {
    if (i == j) return 0;
    const std::uint64_t k = index(i, j);
    if (wide_) {
      const std::uint32_t v = d32_[k];
      return v == unreached32 ? -1 : static_cast<std::int32_t>(v);
    }
    const std::uint16_t v = d16_[k];
    return v == unreached16 ? -1 : static_cast<std::int32_t>(v);
  }
  /// Whether the particles at grid cells a and b can be merged.
  bool mergeable(std::int32_t a, std::int32_t b) const { return distance(a, b) >= 0; }

  /// Largest finite merge distance (0 when there is no mergeable pair of distinct cells).
  std::int32_t max_distance() const { return max_distance_; }
  /// Whether every pair of free cells in one component is mergeable: true iff
  /// distance(a, b) >= 0 for all free cells a, b that lie in the same edge-connected
  /// (face-connected in 3D) component of the free space. Pairs in different components
  /// are never mergeable and do not count here.
  bool all_mergeable() const { return unmergeable_same_component_ == 0; }
  /// Number of unordered pairs of distinct free cells in the same component that cannot
  /// be merged.
  std::uint64_t unmergeable_pairs() const { return unmergeable_same_component_; }
  /// One unmergeable pair of grid cells in the same component (the witness), if any.
  std::optional<std::pair<std::int32_t, std::int32_t>> unmergeable_witness() const { return witness_; }
  /// Number of pairs stored: n(n-1)/2 for n free cells.
  std::uint64_t pairs() const { return pairs_; }
  /// Number of mergeable pairs of distinct cells.
  std::uint64_t mergeable_pairs() const { return mergeable_pairs_; }
  /// Bytes used by the distance table.
  std::uint64_t memory_bytes() const {
    return wide_ ? d32_.size() * sizeof(std::uint32_t) : d16_.size() * sizeof(std::uint16_t);
  }
  /// Number of free cells (dense indices 0 .. free_count()-1).
  std::int32_t free_count() const { return n_; }
  /// The move kind the graph was built for.
  MoveKind move() const { return move_; }
  /// Whether the 32-bit table was needed (some distance >= 65535).
  bool wide() const { return wide_; }
  /// BFS levels whose frontier exceeded the memory budget and were found by scanning the
  /// table instead of a frontier list (a statistic; distances are the same either way).
  std::int32_t scanned_levels() const { return scanned_levels_; }

  /// Bytes a table for a world with n free cells needs (16-bit entries).
  static std::uint64_t table_bytes(std::int64_t n) {
    return static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(n > 0 ? n - 1 : 0);
  }

 private:
  friend std::optional<PairGraph> build_pair_graph(const World&, MoveKind, const Limits&);
  static constexpr std::uint16_t unreached16 = 0xFFFF;
  static constexpr std::uint32_t unreached32 = 0xFFFFFFFFu;

  std::int32_t world_dense(std::int32_t a) const { return dense_[static_cast<std::size_t>(a)]; }
  /// Triangular index of the unordered pair {i, j}, i != j.
  static std::uint64_t index(std::int32_t i, std::int32_t j) {
    if (i > j) std::swap(i, j);
    const auto jj = static_cast<std::uint64_t>(j);
    return jj * (jj - 1) / 2 + static_cast<std::uint64_t>(i);
  }

  std::int32_t n_ = 0;
  MoveKind move_ = MoveKind::Discrete;
  bool wide_ = false;
  std::vector<std::int32_t> dense_;  // grid index -> dense index (copy of World::dense)
  std::vector<std::uint16_t> d16_;
  std::vector<std::uint32_t> d32_;
  std::uint64_t pairs_ = 0, mergeable_pairs_ = 0, unmergeable_same_component_ = 0;
  std::int32_t max_distance_ = 0;
  std::int32_t scanned_levels_ = 0;
  std::optional<std::pair<std::int32_t, std::int32_t>> witness_;
};

/// Builds the pair graph for small particles under `move` (discrete or maximal) in the
/// world; nullopt when a limit (memory, seconds) stops it. `limits.max_memory_mb` bounds
/// the table plus the BFS frontiers (checked before allocating); `limits.max_seconds` is
/// checked during the BFS.
std::optional<PairGraph> build_pair_graph(const World& world, MoveKind move, const Limits& limits);

}  // namespace tilt::analysis
