#pragma once
// Internal to the exact planners (bfs.cpp, exact_search.cpp): a compact store of
// configurations. Every configuration is a fixed number of 64-bit words kept in one flat
// arena (no per-node allocation); an open-addressing table of 32-bit node ids gives
// duplicate detection. Parent id and move are kept beside it so that plans can be
// reconstructed. memory_bytes() accounts everything the store owns, so callers can stop
// before exceeding Limits::max_memory_mb.
#include <cstdint>
#include <cstring>
#include <vector>

#include "tilt/core/direction.hpp"
#include "tilt/plan/huge_pages.hpp"

namespace tilt::plan::detail {

/// Flat arena of fixed-width configurations with hashing, parents and moves.
class ConfigStore {
 public:
  /// Sentinel parent of the root.
  static constexpr std::uint32_t no_node = 0xFFFFFFFFu;

  /// Configurations of `words` 64-bit words each.
  explicit ConfigStore(std::size_t words) : words_(words) {
    table_.assign(1024, 0);
    tag_.assign(1024, 0);
  }

  /// Words per configuration.
  std::size_t words() const { return words_; }
  /// Number of stored configurations.
  std::uint32_t size() const { return static_cast<std::uint32_t>(parent_.size()); }
  /// The words of node id.
  const std::uint64_t* config(std::uint32_t id) const { return arena_.data() + std::size_t{id} * words_; }
  /// Parent of node id (no_node for a root).
  std::uint32_t parent(std::uint32_t id) const { return parent_[id]; }
  /// Move that produced node id from its parent.
  Direction move(std::uint32_t id) const { return static_cast<Direction>(move_[id]); }
  /// Re-parents node id (a shorter path was found).
  void set_parent(std::uint32_t id, std::uint32_t parent, Direction d) {
    parent_[id] = parent;
    move_[id] = static_cast<std::uint8_t>(d);
  }

  /// Id of the stored configuration equal to `w`, or no_node.
  std::uint32_t find(const std::uint64_t* w) const {
    const std::size_t mask = table_.size() - 1;
    const std::size_t h = hash(w);
    for (std::size_t s = h & mask;; s = (s + 1) & mask) {
      const std::uint32_t e = table_[s];
      if (e == 0) return no_node;
      if (tag_[s] == tag(h) && std::memcmp(config(e - 1), w, words_ * 8) == 0) return e - 1;
    }
  }
  /// Inserts `w` unless present. Returns {id, inserted}.
  std::pair<std::uint32_t, bool> insert(const std::uint64_t* w, std::uint32_t parent, Direction d) {
    if ((parent_.size() + 1) * 2 > table_.size()) grow();
    const std::size_t mask = table_.size() - 1;
    const std::size_t h = hash(w);
    std::size_t s = h & mask;
    for (;; s = (s + 1) & mask) {
      const std::uint32_t e = table_[s];
      if (e == 0) break;
      if (tag_[s] == tag(h) && std::memcmp(config(e - 1), w, words_ * 8) == 0) return {e - 1, false};
    }
    const auto id = static_cast<std::uint32_t>(parent_.size());
    arena_.insert(arena_.end(), w, w + words_);
    parent_.push_back(parent);
    move_.push_back(static_cast<std::uint8_t>(d));
    table_[s] = id + 1;
    tag_[s] = tag(h);
    return {id, true};
  }
  /// Moves from the root to node id.
  Plan path(std::uint32_t id) const {
    Plan p;
    for (; parent_[id] != no_node; id = parent_[id]) p.push_back(move(id));
    return Plan(p.rbegin(), p.rend());
  }
  /// Bytes owned (capacity, not size: what the allocator really holds).
  std::uint64_t memory_bytes() const {
    return arena_.capacity() * 8 + parent_.capacity() * 4 + move_.capacity() + table_.capacity() * 5;
  }
  /// Bytes the next insertion could need at most (a table doubling plus arena growth).
  std::uint64_t next_growth_bytes() const {
    std::uint64_t b = 0;
    if ((parent_.size() + 1) * 2 > table_.size()) b += table_.size() * 10;
    if (arena_.size() + words_ > arena_.capacity()) b += arena_.capacity() * 8 + words_ * 8;
    if (parent_.size() == parent_.capacity()) b += parent_.capacity() * 5 + 5;
    return b;
  }
  /// Largest number of nodes ids can address.
  static constexpr std::uint32_t max_nodes() { return 0x7FFFFFFFu; }

 private:
  std::size_t hash(const std::uint64_t* w) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::size_t i = 0; i < words_; ++i) {
      h ^= w[i];
      h *= 0xff51afd7ed558ccdull;
      h ^= h >> 32;
    }
    h *= 0xc4ceb9fe1a85ec53ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
  // Eight hash bits beside each slot: a probe reads a configuration (a likely cache miss)
  // only when they match, 1 in 256 of the other occupied slots.
  static std::uint8_t tag(std::size_t h) { return static_cast<std::uint8_t>(h >> 56); }
  void grow() {
    HugeVector<std::uint32_t> t(table_.size() * 2, 0);
    HugeVector<std::uint8_t> g(t.size(), 0);
    const std::size_t mask = t.size() - 1;
    for (std::uint32_t id = 0; id < parent_.size(); ++id) {
      const std::size_t h = hash(config(id));
      std::size_t s = h & mask;
      while (t[s] != 0) s = (s + 1) & mask;
      t[s] = id + 1;
      g[s] = tag(h);
    }
    table_.swap(t);
    tag_.swap(g);
  }

  std::size_t words_;
  HugeVector<std::uint64_t> arena_;
  HugeVector<std::uint32_t> parent_;
  HugeVector<std::uint8_t> move_;
  HugeVector<std::uint32_t> table_;
  HugeVector<std::uint8_t> tag_;
};

}  // namespace tilt::plan::detail
