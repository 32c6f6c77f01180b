// Pair graph construction: a level-synchronous backward BFS from the diagonal over the
// implicit graph of unordered cell pairs. The graph is implicit (never materialised): the
// predecessors of pair {c, e} under command d are all {a, b} with a in pre_d(c) and b in
// pre_d(e), where pre_d is the inverse of the single-particle move (at most 2 cells per
// target for discrete moves; a whole segment for maximal moves). Every pair is therefore
// touched once per edge (#pairs x #commands in total), with no per-vertex objects.
// A hand-written BFS is used here instead of boost::breadth_first_search because a BGL
// colour map plus queue over 36 M implicit vertices would cost several times the 2-byte
// distance table; the rest of tilt::analysis uses Boost.Graph.
#include "tilt/analysis/pair_graph.hpp"

#include <algorithm>
#include <limits>

#include "tilt/core/components.hpp"

namespace tilt::analysis {
namespace {

struct PairItem {
  std::uint32_t a, b;
};

// Inverse single-particle moves per direction in CSR form over dense indices.
struct Preimages {
  std::vector<std::uint32_t> begin;  // n+1 offsets
  std::vector<std::uint32_t> cells;  // dense sources
};

std::vector<std::int32_t> image_table(const World& world, MoveKind move, Direction d) {
  const auto& free = world.free_cells();
  std::vector<std::int32_t> img(free.size());
  for (std::size_t k = 0; k < free.size(); ++k) {
    std::int32_t c = free[k];
    if (move == MoveKind::Discrete) {
      const auto nb = world.neighbour(c, d);
      if (nb != no_cell) c = nb;
    } else {
      for (auto nb = world.neighbour(c, d); nb != no_cell; nb = world.neighbour(c, d)) c = nb;
    }
    img[k] = world.dense(c);
  }
  return img;
}

Preimages invert(const std::vector<std::int32_t>& img) {
  const std::size_t n = img.size();
  Preimages p;
  p.begin.assign(n + 1, 0);
  for (auto t : img) ++p.begin[static_cast<std::size_t>(t) + 1];
  for (std::size_t i = 0; i < n; ++i) p.begin[i + 1] += p.begin[i];
  p.cells.resize(n);
  std::vector<std::uint32_t> fill(p.begin.begin(), p.begin.end() - 1);
  for (std::size_t s = 0; s < n; ++s) p.cells[fill[static_cast<std::size_t>(img[s])]++] = static_cast<std::uint32_t>(s);
  return p;
}

inline std::uint64_t tri(std::uint32_t i, std::uint32_t j) {
  if (i > j) std::swap(i, j);
  const std::uint64_t jj = j;
  return jj * (jj - 1) / 2 + i;
}

enum class BfsOutcome { Done, Overflow, Limit };

// dist.assign(count, value) in chunks of 8 M entries with a deadline check between them:
// filling a table of hundreds of MiB takes seconds (page faults), which a single assign
// spent past the deadline (analyze --max-seconds 1 on a 150 x 150 room took 3.6 s).
template <class T>
bool fill_checked(std::vector<T>& dist, std::uint64_t count, T value, const Deadline& deadline) {
  constexpr std::uint64_t chunk = std::uint64_t{1} << 23;
  dist.clear();
  dist.reserve(count);
  while (dist.size() < count) {
    const auto add = std::min<std::uint64_t>(chunk, count - dist.size());
    dist.insert(dist.end(), add, value);
    if (deadline.expired()) return false;
  }
  return true;
}

// Runs the BFS into `dist` (entries of type T, `unreached` = max). Returns Overflow when a
// distance does not fit T, Limit when the deadline or memory limit stops it.
template <class T>
BfsOutcome backward_bfs(std::vector<T>& dist, const std::vector<Preimages>& pre, std::uint32_t n,
                        const Deadline& deadline, std::uint64_t frontier_cap, std::int32_t& max_level,
                        std::int32_t& scanned) {
  constexpr T unreached = std::numeric_limits<T>::max();
  std::vector<PairItem> frontier, next;
  bool next_overflow = false;  // next level too large to list: find it by scanning the table
  // The deadline is checked by work done, not by pairs expanded: under maximal moves a
  // pair's preimages can hold a whole row each, so 65,536 pairs were billions of visits
  // (analyze --max-seconds 20 on a 150 x 150 room ended after 32 s).
  constexpr std::uint64_t work_between_checks = std::uint64_t{1} << 22;
  std::uint64_t work = 0, next_check = work_between_checks;
  auto out_of_time = [&] {
    if (work < next_check) return false;
    next_check = work + work_between_checks;
    return deadline.expired();
  };
  auto visit = [&](std::uint32_t a, std::uint32_t b, T level) {
    T& slot = dist[tri(a, b)];
    if (slot != unreached) return;
    slot = level;
    if (!next_overflow) {
      if (next.size() < frontier_cap) {
        next.push_back({a, b});
      } else {
        next_overflow = true;
        next.clear();
        next.shrink_to_fit();
      }
    }
  };
  // Level 1: pairs that one command merges (both in the preimage of one cell).
  for (const auto& p : pre) {
    for (std::uint32_t c = 0; c < n; ++c) {
      const auto b0 = p.begin[c], b1 = p.begin[c + 1];
      for (auto x = b0; x < b1; ++x)
        for (auto y = x + 1; y < b1; ++y) visit(p.cells[x], p.cells[y], 1);
      work += std::uint64_t{b1 - b0} * (b1 - b0) / 2;
      if (out_of_time()) return BfsOutcome::Limit;
    }
    if (deadline.expired()) return BfsOutcome::Limit;
  }
  max_level = 0;
  std::uint64_t level = 1;
  while (!next.empty() || next_overflow) {
    const bool scan = next_overflow;
    scanned += scan ? 1 : 0;
    frontier.swap(next);
    next.clear();
    next_overflow = false;
    max_level = static_cast<std::int32_t>(level);
    if (level + 1 >= unreached) return BfsOutcome::Overflow;
    const T nl = static_cast<T>(level + 1);
    auto expand = [&](std::uint32_t c, std::uint32_t e) {
      for (const auto& p : pre) {
        const auto c0 = p.begin[c], c1 = p.begin[c + 1];
        if (c0 == c1) continue;
        const auto e0 = p.begin[e], e1 = p.begin[e + 1];
        for (auto x = c0; x < c1; ++x)
          for (auto y = e0; y < e1; ++y) visit(p.cells[x], p.cells[y], nl);
        work += (c1 - c0) * (e1 - e0);
      }
    };
    if (!scan) {
      for (std::size_t k = 0; k < frontier.size(); ++k) {
        expand(frontier[k].a, frontier[k].b);
        ++work;
        if (out_of_time()) return BfsOutcome::Limit;
      }
    } else {
      const T cur = static_cast<T>(level);
      std::uint64_t idx = 0;
      for (std::uint32_t j = 1; j < n; ++j) {
        for (std::uint32_t i = 0; i < j; ++i, ++idx)
          if (dist[idx] == cur) expand(i, j);
        work += j;
        if (out_of_time()) return BfsOutcome::Limit;
      }
    }
    ++level;
  }
  return BfsOutcome::Done;
}

}  // namespace

std::optional<PairGraph> build_pair_graph(const World& world, MoveKind move, const Limits& limits) {
  Deadline deadline(limits.max_seconds);
  PairGraph g;
  const auto n = static_cast<std::uint32_t>(world.free_count());
  g.n_ = static_cast<std::int32_t>(n);
  g.move_ = move;
  g.pairs_ = std::uint64_t{n} * (n > 0 ? n - 1 : 0) / 2;
  g.dense_.resize(static_cast<std::size_t>(world.grid_size()));
  for (std::int32_t i = 0; i < world.grid_size(); ++i) g.dense_[static_cast<std::size_t>(i)] = world.dense(i);

  const std::uint64_t budget = limits.max_memory_mb ? limits.max_memory_mb * std::uint64_t{1} << 20 : 0;
  const std::uint64_t fixed = 2 * g.pairs_ + std::uint64_t{n} * 4 * 2 * world.directions().size() +
                              g.dense_.size() * 4;
  if (budget && fixed > budget) return std::nullopt;
  // The frontier lists take what the budget leaves (at least 1 M entries); beyond that a
  // level is found by scanning the table, which needs no extra memory.
  std::uint64_t cap = std::uint64_t{1} << 26;  // 64 M entries = 512 MiB per list at most
  if (budget) cap = std::max<std::uint64_t>(std::uint64_t{1} << 17, (budget - fixed) / (2 * sizeof(PairItem)));
  cap = std::min(cap, std::max<std::uint64_t>(g.pairs_, 1));

  std::vector<Preimages> pre;
  for (auto d : world.directions()) pre.push_back(invert(image_table(world, move, d)));

  std::int32_t max_level = 0;
  BfsOutcome out;
  try {
    if (!fill_checked(g.d16_, g.pairs_, PairGraph::unreached16, deadline)) return std::nullopt;
    out = backward_bfs(g.d16_, pre, n, deadline, cap, max_level, g.scanned_levels_);
    if (out == BfsOutcome::Overflow) {
      g.d16_.clear();
      g.d16_.shrink_to_fit();
      if (budget && 4 * g.pairs_ > budget) return std::nullopt;
      g.wide_ = true;
      g.scanned_levels_ = 0;
      if (!fill_checked(g.d32_, g.pairs_, PairGraph::unreached32, deadline)) return std::nullopt;
      out = backward_bfs(g.d32_, pre, n, deadline, cap, max_level, g.scanned_levels_);
    }
  } catch (const std::bad_alloc&) {
    return std::nullopt;
  }
  if (out != BfsOutcome::Done) return std::nullopt;
  g.max_distance_ = max_level;

  // Statistics: mergeable pairs, unmergeable pairs inside one component, a witness.
  const Components comp = free_components(world);
  std::uint64_t idx = 0, mergeable = 0, bad = 0;
  for (std::uint32_t j = 1; j < n; ++j) {
    const auto cj = comp.dense_component[j];
    for (std::uint32_t i = 0; i < j; ++i, ++idx) {
      const bool reached = g.wide_ ? g.d32_[idx] != PairGraph::unreached32 : g.d16_[idx] != PairGraph::unreached16;
      if (reached) {
        ++mergeable;
      } else if (comp.dense_component[i] == cj) {
        if (!bad) g.witness_ = std::pair{world.free_cells()[i], world.free_cells()[j]};
        ++bad;
      }
    }
    if ((j & 0xFF) == 0 && deadline.expired()) return std::nullopt;
  }
  g.mergeable_pairs_ = mergeable;
  g.unmergeable_same_component_ = bad;
  return g;
}

}  // namespace tilt::analysis
