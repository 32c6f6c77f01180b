#pragma once
// Internal to the exact solver (small particles): lower bounds from the exact distance of
// a sub-swarm of a few particles. A collecting word collects every part of the swarm, so
// the distance of any sub-swarm of a configuration is a lower bound on the configuration's
// own. The table bounds see at most four particles at a time; a sub-swarm of 6-12
// particles, solved by a small A* over its own configurations (the merge tables as its
// heuristic), sees their interplay. Each sub-search is limited in nodes and stops once
// its bound reaches the level asked for; what it proves is cached by sub-swarm, with the
// exact distance of every configuration on an optimal path it found.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

#include "tilt/plan/exact/merge_tables.hpp"

namespace tilt::plan::exact {

/// Sub-swarm -> V, open addressing with linear probing; a slot is in use when its stamp is
/// the table's, so clear() costs nothing (one sub-search's index is cleared per search).
template <class K, class V, class Hash>
class StampedMap {
 public:
  explicit StampedMap(std::size_t capacity = 1024) { slots_.resize(std::bit_ceil(std::max<std::size_t>(capacity, 16))); }
  void clear() {
    size_ = 0;
    if (++stamp_ == 0) {  // wrapped: every slot's stamp is stale except possibly 0
      for (auto& s : slots_) s.stamp = 0;
      stamp_ = 1;
    }
  }
  std::size_t size() const { return size_; }
  const V* find(const K& key) const {
    for (std::size_t i = Hash{}(key) & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1)) {
      const Slot& s = slots_[i];
      if (s.stamp != stamp_) return nullptr;
      if (s.key == key) return &s.value;
    }
  }
  /// The value of `key`, inserted as `fresh` when absent; whether it was inserted.
  std::pair<V*, bool> try_emplace(const K& key, const V& fresh) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    for (std::size_t i = Hash{}(key) & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1)) {
      Slot& s = slots_[i];
      if (s.stamp != stamp_) {
        s = {key, fresh, stamp_};
        ++size_;
        return {&s.value, true};
      }
      if (s.key == key) return {&s.value, false};
    }
  }
  std::uint64_t memory_bytes() const { return slots_.capacity() * sizeof(Slot); }

 private:
  struct Slot {
    K key;
    V value;
    std::uint32_t stamp = 0;
  };
  void grow() {
    std::vector<Slot> old(slots_.size() * 2);
    old.swap(slots_);
    size_ = 0;
    const std::uint32_t was = stamp_;
    for (const Slot& s : old)
      if (s.stamp == was) try_emplace(s.key, s.value);
  }
  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  std::uint32_t stamp_ = 1;
};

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
    StampedMap<Key, std::uint32_t, KeyHash> index;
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
  StampedMap<Key, Entry, KeyHash> cache_{1 << 16};
  std::vector<Lane> lanes_;
};

/// A node's sub-swarm of k of its `cells` (ascending), into `out`, ascending: the
/// `preferred` cells first (in their order; -1 = none: its witness quadruples), else its
/// worst pair, then each time the particle with the largest sum of pair distances to those
/// chosen. (The pairs that give the node's axis maxima in place of the farthest particles:
/// more nodes, see docs/algorithms.md.)
void pick_sub_swarm(const MergeTables& P, const std::vector<std::int32_t>& cells, const std::int32_t* preferred,
                    int preferred_count, std::size_t k, std::vector<std::int32_t>& out);

}  // namespace tilt::plan::exact
