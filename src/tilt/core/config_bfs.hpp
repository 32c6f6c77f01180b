#pragma once
// Breadth-first search over the configurations reachable from a start: the store is the
// queue (configurations are taken in the order they were stored), with depth layers and,
// per configuration, the parent and command that reached it first. The caller drives each
// step — which commands in which order, when a configuration counts as the goal (when it
// is stored or when it is taken), what is pruned, which limits stop it — so one walk
// serves Alg. 1 of the paper (plan/bfs.cpp), the exact large-particle search and any
// other exhaustive search over configurations.
#include <cstdint>
#include <utility>
#include <vector>

#include "tilt/core/bitset.hpp"
#include "tilt/core/config_store.hpp"
#include "tilt/core/engine.hpp"

namespace tilt {

/// One breadth-first walk from `start` with `engine`.
class ConfigBfs {
 public:
  ConfigBfs(const Engine& engine, const Bitset& start)
      : engine_(engine), store_(start.word_count() ? start.word_count() : 1), current_(start.size()),
        child_(start.size()), zero_(store_.words(), 0) {
    store_.insert(key(start), ConfigStore::no_node, Direction::Up);
  }

  /// Whether every stored configuration has been taken.
  bool exhausted() const { return next_ == store_.size(); }
  /// Takes the next stored configuration (current()); returns its depth (commands from
  /// the start). Not when exhausted().
  std::uint32_t take() {
    if (next_ == layer_end_) {
      ++depth_;
      layer_end_ = store_.size();
    }
    const std::size_t words = std::min(store_.words(), current_.word_count());
    std::copy(store_.config(next_), store_.config(next_) + words, current_.words());
    current_id_ = next_++;
    return depth_;
  }
  /// The configuration taken last, its id and its depth.
  const Bitset& current() const { return current_; }
  std::uint32_t current_id() const { return current_id_; }
  std::uint32_t depth() const { return depth_; }
  /// Configurations taken so far.
  std::uint32_t taken() const { return next_; }

  /// The current configuration after command d (also child()).
  const Bitset& move(Direction d) {
    child_ = current_;
    engine_.apply(child_, d);
    move_ = d;
    return child_;
  }
  const Bitset& child() const { return child_; }
  /// Whether child() is stored already.
  bool known() const { return store_.find(key(child_)) != ConfigStore::no_node; }
  /// Stores child() (reached from current() by the last move) unless it is there: {id, inserted}.
  std::pair<std::uint32_t, bool> keep() { return store_.insert(key(child_), current_id_, move_); }

  /// The commands from the start to stored configuration `id`.
  Plan path(std::uint32_t id) const { return store_.path(id); }
  /// Configurations stored (taken or waiting).
  std::uint32_t size() const { return store_.size(); }
  const ConfigStore& store() const { return store_; }

 private:
  // The store's key of a configuration (a world without cells has no words: one zero word).
  const std::uint64_t* key(const Bitset& b) const { return b.word_count() ? b.words() : zero_.data(); }

  const Engine& engine_;
  ConfigStore store_;
  Bitset current_, child_;
  std::vector<std::uint64_t> zero_;
  std::uint32_t next_ = 0, layer_end_ = 1, depth_ = 0, current_id_ = 0;
  Direction move_ = Direction::Up;
};

}  // namespace tilt
