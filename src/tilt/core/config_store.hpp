#pragma once
// A compact store of configurations (the breadth-first searches of config_bfs.hpp, the
// exact solver's A*). Every configuration is a fixed number of 64-bit words kept in one flat
// arena (no per-node allocation); a hash table of 32-bit node ids in cache-line buckets
// gives duplicate detection. Parent id and move are kept beside it so that plans can be
// reconstructed. memory_bytes() accounts everything the store owns, so callers can stop
// before exceeding Limits::max_memory_mb.
#include <cstdint>
#include <cstring>
#include <vector>

#include "tilt/core/direction.hpp"
#include "tilt/core/huge_pages.hpp"

namespace tilt {

/// Flat arena of fixed-width configurations with hashing, parents and moves.
class ConfigStore {
 public:
  /// Sentinel parent of the root.
  static constexpr std::uint32_t no_node = 0xFFFFFFFFu;

  /// Configurations of `words` 64-bit words each.
  explicit ConfigStore(std::size_t words) : words_(words) { lines_.assign(64, Line{}); }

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

  /// The hash of configuration `w` (what find, insert and prefetch take).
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
  /// Id of the stored configuration equal to `w` (of hash h), or no_node.
  std::uint32_t find(const std::uint64_t* w, std::size_t h) const {
    const std::size_t mask = lines_.size() - 1;
    for (std::size_t l = h & mask;; l = (l + 1) & mask) {
      const Line& line = lines_[l];
      for (int e = 0; e < Line::slots; ++e) {
        if (line.id[e] == 0) return no_node;
        if (line.tag[e] == tag(h) && std::memcmp(config(line.id[e] - 1), w, words_ * 8) == 0) return line.id[e] - 1;
      }
    }
  }
  std::uint32_t find(const std::uint64_t* w) const { return find(w, hash(w)); }
  /// Brings the bucket of hash h towards the cache (before a find or insert of it).
  void prefetch(std::size_t h) const { __builtin_prefetch(&lines_[h & (lines_.size() - 1)]); }
  /// Inserts `w` (of hash h) unless present. Returns {id, inserted}.
  std::pair<std::uint32_t, bool> insert(const std::uint64_t* w, std::size_t h, std::uint32_t parent, Direction d) {
    if ((parent_.size() + 1) * 4 > lines_.size() * Line::slots * 3) grow();
    const std::size_t mask = lines_.size() - 1;
    for (std::size_t l = h & mask;; l = (l + 1) & mask) {
      Line& line = lines_[l];
      for (int e = 0; e < Line::slots; ++e) {
        if (line.id[e] != 0) {
          if (line.tag[e] == tag(h) && std::memcmp(config(line.id[e] - 1), w, words_ * 8) == 0)
            return {line.id[e] - 1, false};
          continue;
        }
        const auto id = static_cast<std::uint32_t>(parent_.size());
        arena_.insert(arena_.end(), w, w + words_);
        parent_.push_back(parent);
        move_.push_back(static_cast<std::uint8_t>(d));
        line.id[e] = id + 1;
        line.tag[e] = tag(h);
        return {id, true};
      }
    }
  }
  std::pair<std::uint32_t, bool> insert(const std::uint64_t* w, std::uint32_t parent, Direction d) {
    return insert(w, hash(w), parent, d);
  }
  /// Moves from the root to node id.
  Plan path(std::uint32_t id) const {
    Plan p;
    for (; parent_[id] != no_node; id = parent_[id]) p.push_back(move(id));
    return Plan(p.rbegin(), p.rend());
  }
  /// Bytes owned (capacity, not size: what the allocator really holds).
  std::uint64_t memory_bytes() const {
    return arena_.capacity() * 8 + parent_.capacity() * 4 + move_.capacity() + lines_.capacity() * sizeof(Line);
  }
  /// Bytes the next insertion could need at most (a table doubling plus arena growth).
  std::uint64_t next_growth_bytes() const {
    std::uint64_t b = 0;
    if ((parent_.size() + 1) * 4 > lines_.size() * Line::slots * 3) b += lines_.size() * 2 * sizeof(Line);
    if (arena_.size() + words_ > arena_.capacity()) b += arena_.capacity() * 8 + words_ * 8;
    if (parent_.size() == parent_.capacity()) b += parent_.capacity() * 5 + 5;
    return b;
  }
  /// Largest number of nodes ids can address.
  static constexpr std::uint32_t max_nodes() { return 0x7FFFFFFFu; }

 private:
  // The hash table: 64-byte buckets of 12 ids (id + 1, 0 = empty, filled in order) with
  // eight hash bits each, so that a look-up reads one cache line of the table and a
  // configuration (a likely miss) only when the bits match; a full bucket overflows into
  // the next. At most 3/4 full.
  struct alignas(64) Line {
    static constexpr int slots = 12;
    std::uint32_t id[slots] = {};
    std::uint8_t tag[slots] = {};
    std::uint32_t unused = 0;
  };
  static_assert(sizeof(Line) == 64);
  static std::uint8_t tag(std::size_t h) { return static_cast<std::uint8_t>(h >> 56); }
  void grow() {
    HugeVector<Line> t(lines_.size() * 2);
    const std::size_t mask = t.size() - 1;
    for (std::uint32_t id = 0; id < parent_.size(); ++id) {
      const std::size_t h = hash(config(id));
      for (std::size_t l = h & mask;; l = (l + 1) & mask) {
        Line& line = t[l];
        int e = 0;
        while (e < Line::slots && line.id[e] != 0) ++e;
        if (e == Line::slots) continue;
        line.id[e] = id + 1;
        line.tag[e] = tag(h);
        break;
      }
    }
    lines_.swap(t);
  }

  std::size_t words_;
  std::vector<std::uint64_t> arena_;
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint8_t> move_;
  HugeVector<Line> lines_;
};

}  // namespace tilt
