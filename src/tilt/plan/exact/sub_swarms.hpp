#pragma once
// Internal to the exact solver (small particles): lower bounds from the exact distance of
// a sub-swarm of a few particles. A collecting word collects every part of the swarm, so
// the distance of any sub-swarm of a configuration is a lower bound on the configuration's
// own. The table bounds see at most four particles at a time; a sub-swarm of 6-12
// particles, solved by a small A* over its own configurations (the merge tables as its
// heuristic), sees their interplay. Each sub-search is limited in nodes and stops once
// its bound reaches the level asked for; what it proves is cached by sub-swarm, with the
// exact distance of every configuration on an optimal path it found.
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "tilt/plan/exact/merge_tables.hpp"

namespace tilt::plan::exact {

class SubSwarms {
 public:
  static constexpr int max_size = 12;
  using Key = std::array<std::uint16_t, max_size>;  // ascending cells, then 0xFFFF
  struct Entry {
    std::uint16_t lb = 0;
    bool exact = false;
    bool spent = false;  // a search of it ran out of nodes: searching again would prove no more
  };
  /// What one query proved, to be added to the cache by commit().
  using Log = std::vector<std::pair<Key, Entry>>;

  /// `node_budget`: the most configurations one sub-search expands; `lanes`: how many
  /// threads may query at once (each with its own lane); `max_entries`: the cache is
  /// emptied when it passes this size.
  SubSwarms(const Automaton& A, const Tables& T, std::uint64_t node_budget, unsigned lanes,
            std::size_t max_entries = 2'000'000);

  /// A lower bound on the commands that collect the `k` cells (ascending, distinct, k <=
  /// max_size); the search may stop once the bound reaches `target`. inf16 when they can
  /// never be collected. Reads the cache only: what it proves goes to `log`. Queries on
  /// distinct lanes may run at once (no commit() meanwhile).
  std::uint32_t bound(unsigned lane, const std::int32_t* cells, int k, std::uint32_t target, Log& log);
  /// Adds a query's log to the cache (one thread, between queries).
  void commit(const Log& log);

  /// The merge-table bound of a sub-swarm (the sub-searches' heuristic): the worst
  /// quadruple (else triple, else pair) and the axis sum over its pairs; inf16 when some
  /// part never merges.
  std::uint32_t table_bound(const Key& s, int k) const;

  std::uint64_t memory_bytes() const;
  struct Stats {
    std::uint64_t queries = 0, cached = 0, searches = 0, spent = 0, nodes = 0;
  };
  Stats stats() const;

 private:
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  // One lane's sub-search (its nodes are reused from one search to the next).
  struct Lane {
    std::vector<Key> node;
    std::vector<std::uint8_t> size;
    std::vector<std::uint16_t> g, h;
    std::vector<std::uint32_t> parent;
    std::unordered_map<Key, std::uint32_t, KeyHash> index;
    std::vector<std::vector<std::uint32_t>> open;
    Stats stats;
    std::uint64_t memory_bytes() const;
  };
  std::uint32_t search(Lane& L, const Key& root, int k, std::uint32_t target, Entry& out, Log& log) const;
  const Entry* cached(const Key& s) const;
  Key image(const Key& s, int k, int a, int& kout) const;

  const Automaton& A_;
  const Tables& T_;
  const std::uint64_t budget_;
  const std::size_t max_entries_;
  std::unordered_map<Key, Entry, KeyHash> cache_;
  std::vector<Lane> lanes_;
};

/// A node's sub-swarm of k of its `cells` (ascending), into `out`, ascending: the cells of
/// its witness quadruples `witnesses` (8 cells, -1 = none), else its worst pair, then each
/// time the particle with the largest sum of pair distances to those chosen.
void pick_sub_swarm(const MergeTables& P, const std::vector<std::int32_t>& cells, const std::int32_t* witnesses,
                    std::size_t k, std::vector<std::int32_t>& out);

}  // namespace tilt::plan::exact
