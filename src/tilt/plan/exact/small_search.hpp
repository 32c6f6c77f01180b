#pragma once
// Internal to the exact solver: the small-particle search. A* over configurations of the
// automaton (automaton.hpp) with the lower bounds of bounds.hpp and the upper bounds of
// upper_bounds.hpp; see small_search.cpp for the method.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tilt/plan/exact/bounds.hpp"
#include "tilt/plan/exact/lanes.hpp"
#include "tilt/plan/exact/sub_swarms.hpp"
#include "tilt/plan/exact/upper_bounds.hpp"
#include "tilt/plan/exact_search.hpp"
#include "tilt/core/config_store.hpp"

namespace tilt::plan::exact {

/// What the search keeps per node (index = the node's id in the ConfigStore) beside its
/// configuration.
struct NodeTable {
  std::size_t axes = 0;   // axis maxima per node
  bool witnesses = false; // two witness quadruples per node (only with the quadruple table)
  std::vector<std::uint16_t> g;       // path length
  std::vector<std::uint16_t> h;       // lower bound (kept for re-opened nodes)
  // Lazy bounds: a node enters with its cheap bound (the parent's minus one, the axis
  // bound); the merge-distance scan runs when it is popped (pending = 1), from the path
  // bound `known`, and the node goes back to the open list if its f grew.
  std::vector<std::uint16_t> known;
  std::vector<std::uint16_t> triple;  // triple maximum (pending: its floor, the parent's minus one)
  std::vector<std::uint8_t> pending;
  std::vector<std::uint8_t> axis;     // `axes` per node
  // The worst quadruple its scan found and the better inherited one (before its scan:
  // the images of the parent's two), 4 x 16 bits each.
  std::vector<std::uint64_t> wit;

  void clear();
  void add(std::uint32_t g0, std::uint32_t h0, std::uint32_t known0, std::uint32_t triple0, bool pending0,
           const std::uint8_t* axis0, std::uint64_t w0, std::uint64_t w1);
  std::uint64_t witness(std::uint32_t id, int x) const { return witnesses ? wit[2 * std::size_t{id} + x] : no_witness; }
  std::uint64_t memory_bytes() const;
  /// The bytes the next add() may allocate (vectors at capacity grow).
  std::uint64_t next_growth_bytes() const;
};

/// The open list: buckets by f, last in first out inside a bucket (the deepest nodes
/// first, which finds plans of length f quickly).
class OpenList {
 public:
  void push(std::uint32_t id, std::uint64_t f) {
    if (buckets_.size() <= f) buckets_.resize(f + 1);
    buckets_[f].push_back(id);
    ++entries_;
  }
  /// The smallest f >= `from` with an entry, or the bucket count when there is none.
  std::uint64_t first_at_or_after(std::uint64_t from) const {
    while (from < buckets_.size() && buckets_[from].empty()) ++from;
    return from;
  }
  std::uint64_t buckets() const { return buckets_.size(); }
  /// Takes up to k entries off the top of bucket f into `out`, topmost first.
  void take(std::uint64_t f, std::size_t k, std::vector<std::uint32_t>& out);
  void clear() {
    buckets_.clear();
    entries_ = 0;
  }
  std::uint64_t memory_bytes() const { return entries_ * 4 + buckets_.capacity() * sizeof(std::vector<std::uint32_t>); }

 private:
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::uint64_t entries_ = 0;
};

/// The children of one batch (index: expanded node * letters + letter), computed on all
/// lanes into per-child slots: configuration, kind, cheap bound, axis maxima, witnesses.
struct ChildBatch {
  enum Kind : std::uint8_t { cut, dead, goal, fresh, stored };
  std::vector<std::uint64_t> bits;
  std::vector<std::uint8_t> kind, axes;
  std::vector<std::uint32_t> hl;
  std::vector<std::uint32_t> triple;  // a child scanned at once: its triple maximum (inf16: not scanned)
  std::vector<std::size_t> hash;
  std::vector<std::int32_t> win;      // 8 per child: its two witnesses
  void reset(std::size_t kids, std::size_t words);
};

/// The small-particle search: one run from construction to run().
class SmallSearch {
 public:
  /// `sub_swarm_anywhere`: the sub-swarm bound also where the quadruple table fits (for
  /// the tests, whose worlds are all small). `shared`: the merge tables of another search
  /// of the same world (they do not depend on the start), read and never built or changed.
  SmallSearch(const Engine& engine, const Bitset& start, const Limits& limits, const ExactOptions& options,
              Deadline& clock, bool sub_swarm_anywhere = false, const Tables* shared = nullptr);
  PlanResult run();

 private:
  // A node popped for expansion, with what its children inherit.
  struct Expand {
    std::uint32_t id, g, hp, t;
    std::uint64_t pw[2];
  };
  enum class Step { expand, restart, stop };

  // Before the search: tables, start, root bound, upper bounds (false: answered).
  bool prepare();
  void build_tables();
  void start_bits();
  void name_strategy();
  bool root_bound();
  bool sub_swarm_bound();
  PlanResult solve_sub_swarm(const std::vector<std::int32_t>& chosen, double seconds);
  void upper_bounds();
  void backward_beam();
  void forward_beams();
  bool meets_root();
  void init_search(std::uint32_t h_root, const std::int32_t* w_root);
  // The loop's steps.
  bool conclude();
  void pop_batch();
  void bound_batch();
  Step settle_batch();
  bool settle_scan(std::uint32_t id, std::uint32_t g, const Scan& b);
  void ask_sub_swarm(std::size_t k, unsigned lane, const std::vector<std::int32_t>& cells, std::uint64_t ub_batch);
  bool settle_sub_swarm(std::uint32_t id, std::uint32_t g, std::uint32_t lb);
  bool restart_with_quadruples();
  bool count_expansion(std::uint32_t g);
  void expand_batch();
  void make_child(std::size_t k, std::vector<std::int32_t>& cs, std::uint64_t ub_now, std::uint64_t f_now);
  void scan_child_now(std::size_t k, const Expand& e, std::vector<std::int32_t>& cs, std::uint64_t ub_now);
  bool store_batch();
  bool store_child(std::size_t x, std::size_t a);
  // Results.
  std::uint64_t memory_now() const;
  void materialize_goal();
  bool stop(Status st, const std::string& remark);

  const Engine& engine_;
  const Bitset& start_;
  const Limits& limits_;
  const ExactOptions& options_;
  Deadline& clock_;
  const std::uint64_t memory_limit_;
  const bool sub_swarm_anywhere_;
  PlanResult r_;
  std::optional<PlanResult> done_;
  Automaton A_;
  Tables own_tables_;
  const bool shared_tables_;
  Tables& T_;  // own_tables_, or a caller's (see the constructor)
  std::size_t words_ = 1, nb_ = 0, letters_ = 0;
  std::vector<std::uint64_t> s_;        // the start over dense indices
  std::vector<std::int32_t> cells0_;    // its cells
  std::vector<std::uint8_t> b0_;        // its axis maxima
  std::uint32_t hl0_ = 0, t0_ = 0, h0_ = 0;
  std::int32_t w0_[4] = {-1, -1, -1, -1};
  std::optional<std::vector<int>> greedy_;  // greedy pair merging's letters (see build_tables)
  Incumbent inc_;
  std::string sub_note_;  // what the sub-swarm bound found, for the result's note
  std::uint64_t ub_ = no_bound;  // the search looks for plans shorter than ub_
  // Whether a node was cut only because of the horizon / 16-bit cap (then an exhausted
  // open list proves nothing about longer plans).
  bool cut_by_cap_ = false;
  std::uint64_t peak_ = 0;  // the most bytes held at once (a dropped quadruple build included)
  std::uint64_t phase_budget_ = 0, phase_nodes_ = 0;
  ConfigStore store_{1};
  NodeTable nodes_;
  OpenList open_;
  std::uint64_t fmin_ = 0;
  std::uint32_t goal_parent_ = ConfigStore::no_node;  // a plan found by the search, kept as its last node
  int goal_letter_ = -1;
  unsigned lanes_wanted_ = 1;
  std::unique_ptr<Lanes> lanes_;
  std::size_t batch_ = 1;
  std::vector<std::vector<std::int32_t>> lane_cells_;
  std::vector<std::uint32_t> popped_;
  std::vector<Scan> bound_of_;
  std::vector<Expand> expand_;
  ChildBatch kids_;
  std::vector<std::uint32_t> to_store_;  // the children to insert, in insertion order
  std::size_t fetched_ = 0;              // how many of them have been prefetched
  // The sub-swarm bound of expanded nodes (ExactOptions::node_sub_swarm), on this thread.
  std::unique_ptr<SubSwarms> subs_;
  static constexpr std::uint32_t no_sub_bound = ~std::uint32_t{0};
  std::vector<std::uint8_t> scan_, ask_;           // per popped item: to scan, to query
  std::vector<std::uint32_t> sub_lb_;              // per popped item: its sub-swarm bound
  std::vector<SubSwarms::Log> sub_log_;            // per popped item: what its query proved
  std::vector<std::vector<std::int32_t>> lane_sub_;
  std::uint64_t sub_raised_ = 0, sub_cut_ = 0;
};

}  // namespace tilt::plan::exact
