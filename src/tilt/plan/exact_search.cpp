// The exact solver (see exact_search.hpp and docs/algorithms.md "Exact solver").
//
// Small particles: the world is the deterministic automaton whose states are the free
// cells (dense indices) and whose letters are the commands. A configuration is a bitset
// over the free cells (not the grid), stored compactly in a ConfigStore. The search is
// A* over configurations with the lower bound h(C) = the largest of
//   - the merge distance of every triple of C (exact maximum via a bitset index), and of
//     some quadruples (the image of the parent's worst one, the worst triple with every
//     fourth particle) once the quadruple table is built;
//   - the axis bound: per axis, the fewest commands of that axis that merge some pair of
//     C, summed over the axes (see axis_bound);
//   - when a cell is asked for, the distance of every particle to it;
//   - the parent's h minus one.
// Each part is admissible and consistent, so the first time the smallest f on the open
// list reaches the best plan length known, that plan is optimal. Bounds are lazy: a new
// node enters the open list with the cheap parts (axis bound, parent's h minus one) and
// the merge-distance scan runs only when it is popped (then it is pushed again if its f
// grew); a child that its cheap bounds (with the images of the parent's two witnesses)
// already cut is not stored at all, and a new child entering the current bucket (it would
// be popped next) is scanned at once. The open list is a bucket queue on f, LIFO inside a
// bucket (the deepest nodes first, which finds plans of length f quickly), taken in
// batches whose scans and children are computed on all cores. Upper bound from the start: the
// caller's incumbent, greedy pair merging and the backward beam (the shortest that
// collects); nodes with f >= upper bound are never stored in the open list, so the
// search only ever looks for strictly shorter plans. A pair that can never merge proves
// infeasibility at once.
//
// Large particles: breadth-first search over reachable configurations (grid bitsets,
// Engine::apply, Engine::collected), Infeasible when the reachable set is exhausted.
//
// Memory: everything the search owns (store, open list, tables) is accounted and the
// search stops with LimitReached before the accounted bytes exceed Limits::max_memory_mb.
#include "tilt/plan/exact_search.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "tilt/plan/beam.hpp"
#include "tilt/plan/exact_store.hpp"
#include "tilt/plan/huge_pages.hpp"
#include "tilt/plan/fast_popcount.hpp"

namespace tilt::plan {
namespace {

constexpr std::uint16_t inf16 = 0xFFFF;
constexpr std::uint64_t no_bound = std::numeric_limits<std::uint64_t>::max();
// Largest quadruple table (entries = bytes): n <= 317 free cells. For 300 cells the build
// took 50 s (one core free); with it two of five 300-cell polyominoes, whose triple-bound
// runs had ended 7 and 15 commands apart, were solved within 300 s (docs/benchmarks.md).
constexpr std::uint64_t max_quadruples = 400'000'000;

std::uint64_t mib(std::uint64_t bytes) { return (bytes + (1u << 20) - 1) >> 20; }

// Runs job(k, lane) for k in [0, count) on the calling thread (lane 0) and persistent
// helper threads (lanes 1..), which claim runs of consecutive items. Results go to
// per-item slots, so what a run computes does not depend on which thread took which item.
// A run is over when its items are done, not when every helper has looked at it: a helper
// woken late (a run of the search takes only 100-200 microseconds) finds nothing to claim,
// and the caller does not wait for it. Between runs the helpers spin for a while before
// they sleep, as the next run usually follows within a fraction of a millisecond.
class Lanes {
 public:
  explicit Lanes(unsigned lanes) {
    for (unsigned t = 1; t < lanes; ++t) helpers_.emplace_back([this, t] { serve(t); });
  }
  Lanes(const Lanes&) = delete;
  Lanes& operator=(const Lanes&) = delete;
  ~Lanes() {
    stop_ = true;
    generation_.fetch_add(1);
    generation_.notify_all();
    for (auto& th : helpers_) th.join();
  }
  unsigned size() const { return static_cast<unsigned>(helpers_.size()) + 1; }
  template <class F>
  void run(std::size_t count, F&& job) {
    if (helpers_.empty() || count < 2) {
      for (std::size_t k = 0; k < count; ++k) job(k, 0u);
      return;
    }
    job_ = [&job](std::size_t k, unsigned lane) { job(k, lane); };
    end_.store(count, std::memory_order_relaxed);
    // Runs of consecutive items: neighbouring result slots are then written by one thread
    // (no cache line bouncing between the cores).
    chunk_.store(std::max<std::size_t>(1, count / (4 * size())), std::memory_order_relaxed);
    done_.store(0, std::memory_order_relaxed);
    const std::uint32_t g = generation_.load(std::memory_order_relaxed) + 1;
    claim_.store(std::uint64_t{g} << 32, std::memory_order_release);  // the run's items, none claimed yet
    generation_.store(g, std::memory_order_release);
    generation_.notify_all();
    work(g, 0);
    // What is left is at most one helper's last run of items.
    while (done_.load(std::memory_order_acquire) < count) pause();
  }

 private:
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  // Claims and does runs of items of generation g until none is left (or a newer run has
  // replaced it: the claim word then carries another generation, and the claim fails).
  void work(std::uint32_t g, unsigned lane) {
    std::uint64_t c = claim_.load(std::memory_order_acquire);
    while (true) {
      if ((c >> 32) != g) return;
      const std::size_t k0 = c & 0xFFFFFFFFu, end = end_.load(std::memory_order_relaxed);
      const std::size_t chunk = chunk_.load(std::memory_order_relaxed);
      if (k0 >= end) return;
      if (!claim_.compare_exchange_weak(c, c + chunk, std::memory_order_acq_rel, std::memory_order_acquire)) continue;
      const std::size_t k1 = std::min(end, k0 + chunk);
      for (std::size_t k = k0; k < k1; ++k) job_(k, lane);
      done_.fetch_add(k1 - k0, std::memory_order_release);
      c = claim_.load(std::memory_order_acquire);
    }
  }
  void serve(unsigned lane) {
    std::uint32_t seen = 0;
    while (true) {
      std::uint32_t g = generation_.load(std::memory_order_acquire);
      if (g == seen) {  // spin up to ~0.5 ms, then sleep until the next run
        const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(500);
        for (int i = 1; (g = generation_.load(std::memory_order_acquire)) == seen; ++i) {
          pause();
          if ((i & 255) == 0 && std::chrono::steady_clock::now() > until) {
            generation_.wait(seen, std::memory_order_acquire);
            i = 0;
          }
        }
      }
      seen = g;
      if (stop_) return;
      work(g, lane);
    }
  }
  std::vector<std::thread> helpers_;
  std::function<void(std::size_t, unsigned)> job_;
  std::atomic<std::size_t> end_{0}, chunk_{1}, done_{0};
  std::atomic<std::uint64_t> claim_{0};  // generation << 32 | items claimed
  std::atomic<std::uint32_t> generation_{0};
  std::atomic<bool> stop_{false};
};

// Triangular indices of sorted tuples: i < j < k (< l).
constexpr std::uint64_t tri2(std::uint64_t j) { return j * (j - (j > 0)) / 2; }
constexpr std::uint64_t tri3(std::uint64_t k) { return k >= 3 ? k * (k - 1) * (k - 2) / 6 : 0; }

// Merge distances of small sub-configurations for one letter cost: the plain distances
// (every letter costs one) or the letter counts of one axis (its letters cost one, the
// others nothing; see axis_bound). D(S) = the least cost of a word that maps S into one
// cell.
struct MergeTables {
  std::uint32_t cost_mask = 0;       // bit a: letter a costs one
  std::size_t n = 0, words = 1;
  std::vector<std::uint16_t> pair;   // n x n (symmetric), inf16 = never
  bool has_pairs = false;
  // Triples (uint8, 254 = "254 or more", 255 = never), index tri3(k) + tri2(j) + i.
  detail::HugeVector<std::uint8_t> triple;
  bool has_triples = false;
  bool saturated = false;
  // Triple index for the exact maximum over all triples: for each pair i < j and level t,
  // the bitset of the cells c with D3(i, j, c) > t (third_row); pmax[i * n + j] = max over
  // c of D3(i, j, c); far_row(i, t) = bitset of the cells j with pmax(i, j) > t. Level-major:
  // the nodes of a search sit at a few levels, and one level of a 150-cell table (268 KB)
  // stays in the cache where the whole table (13 MB) does not.
  detail::HugeVector<std::uint64_t> third;
  std::vector<std::uint8_t> pmax;
  std::vector<std::uint64_t> far;
  int levels = 0;
  // Pair index (axis tables, which keep no triples): pair_far[(t * n + i) * words ...] =
  // bitset of the cells j with D(i, j) > t, for t < pair_levels; pair_hot[t * words ...] =
  // the cells i with such a partner j (the scan tests only those: a few of a configuration).
  std::vector<std::uint64_t> pair_far, pair_hot;
  int pair_levels = 0;

  const std::uint64_t* third_row(std::size_t i, std::size_t j, std::size_t t) const {  // i < j
    return third.data() + (t * (n * (n - 1) / 2) + tri2(j) + i) * words;
  }
  std::uint64_t* third_row(std::size_t i, std::size_t j, std::size_t t) {
    return third.data() + (t * (n * (n - 1) / 2) + tri2(j) + i) * words;
  }
  const std::uint64_t* far_row(std::size_t i, std::size_t t) const { return far.data() + (t * n + i) * words; }
  std::uint16_t d(std::int32_t i, std::int32_t j) const {
    return pair[static_cast<std::size_t>(i) * n + static_cast<std::size_t>(j)];
  }
  std::uint32_t t3(std::int32_t i, std::int32_t j, std::int32_t k) const {  // any order, distinct
    if (i > j) std::swap(i, j);
    if (j > k) std::swap(j, k);
    if (i > j) std::swap(i, j);
    return triple[tri3(static_cast<std::uint64_t>(k)) + tri2(static_cast<std::uint64_t>(j)) + static_cast<std::size_t>(i)];
  }
  std::uint64_t memory_bytes() const {
    return pair.capacity() * 2 + triple.capacity() + third.capacity() * 8 + pmax.capacity() + far.capacity() * 8 +
           pair_far.capacity() * 8 + pair_hot.capacity() * 8;
  }
};

// The small-particle automaton over dense free-cell indices, with merge distances.
struct Automaton {
  int n = 0;                          // free cells
  int letters = 0;                    // commands
  std::size_t words = 1;              // 64-bit words of a configuration
  std::vector<Direction> dirs;        // letter -> command
  std::vector<std::int32_t> next;     // next[a * n + c]
  std::vector<std::int32_t> pre_begin, pre;  // CSR preimages: letter a, cell t
  MergeTables all;                    // plain merge distances
  // Per axis (u/d, l/r, f/b): the fewest letters of that axis in a merging word.
  std::vector<MergeTables> axes;
  // Quadruple merge distances (same encoding as triples), index b4[l] + tri3(k) + tri2(j) + i.
  detail::HugeVector<std::uint8_t> quad;
  std::vector<std::uint64_t> b4;
  bool has_quads = false;
  bool quad_saturated = false;
  // Per triple a < b < c (index tri3(c) + tri2(b) + a): the fourth cells x with the largest
  // D4({a, b, c, x}), largest first, so that the best fourth particle of a configuration
  // is usually found in two cache lines instead of one table access per particle (with 20
  // cells instead of 42, 13 % of the look-ups on a 150-cell polyomino fell back to the
  // table, 1 % with 42).
  struct alignas(128) Fourths {
    static constexpr int size = 42;
    std::uint16_t cell[size];
    std::uint8_t value[size];
    std::uint8_t count;
    std::uint8_t unused[1];
  };
  static_assert(sizeof(Fourths) == 128);
  detail::HugeVector<Fourths> fourths;
  // Images by chunks of chunk_bits cells (worlds of up to max_chunk_words words):
  // chunk_image[((a * chunks + b) * 2^chunk_bits + v) * words ...] = the image under letter
  // a of the cells whose bits are v in chunk b of a configuration. One image is then an OR
  // of `chunks` rows kept in registers, where the loop over particles ORs each target bit
  // into memory, one after the other. Four-bit chunks (18 KB a letter for 150 cells) were
  // as fast as bytes (147 KB a letter) on 150 and 200 cells, and leave the caches to the
  // merge-distance tables.
  static constexpr std::size_t chunk_bits = 4, max_chunk_words = 5;
  std::vector<std::uint64_t> chunk_image;
  std::vector<std::uint16_t> to_cell;  // distance of a lone particle to the asked cell
  std::int32_t cell = -1;              // dense index of the asked cell, or -1

  std::int32_t step(int a, std::int32_t c) const { return next[static_cast<std::size_t>(a) * n + c]; }
  std::uint64_t memory_bytes() const {
    std::uint64_t b = next.capacity() * 4 + pre.capacity() * 4 + pre_begin.capacity() * 4 + to_cell.capacity() * 2 +
                      chunk_image.capacity() * 8 +
                      quad.capacity() + b4.capacity() * 8 + fourths.capacity() * sizeof(Fourths) + all.memory_bytes();
    for (const auto& t : axes) b += t.memory_bytes();
    return b;
  }
  std::uint32_t q4(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) const {  // distinct
    if (a > b) std::swap(a, b);
    if (c > d) std::swap(c, d);
    if (a > c) std::swap(a, c);
    if (b > d) std::swap(b, d);
    if (b > c) std::swap(b, c);
    return quad[b4[static_cast<std::size_t>(d)] + tri3(static_cast<std::uint64_t>(c)) +
                tri2(static_cast<std::uint64_t>(b)) + static_cast<std::size_t>(a)];
  }
};

Automaton build_automaton(const Engine& engine) {
  const World& w = engine.world();
  Automaton A;
  A.n = w.free_count();
  auto dirs = w.directions();
  A.dirs.assign(dirs.begin(), dirs.end());
  A.letters = static_cast<int>(A.dirs.size());
  const auto n = static_cast<std::size_t>(A.n);
  A.words = n ? (n + 63) / 64 : 1;
  A.next.resize(n * A.letters);
  for (int a = 0; a < A.letters; ++a)
    for (std::size_t c = 0; c < n; ++c) {
      const std::int32_t g = w.free_cells()[c];
      std::int32_t to;
      if (engine.model().maximal()) {
        to = engine.slide(g, A.dirs[a]);
      } else {
        to = w.neighbour(g, A.dirs[a]);
        if (to == no_cell) to = g;
      }
      A.next[a * n + c] = w.dense(to);
    }
  // Preimages in CSR form, indexed by a * n + t.
  A.pre_begin.assign(n * A.letters + 1, 0);
  for (std::size_t k = 0; k < n * A.letters; ++k) {
    const std::size_t a = k / n;
    ++A.pre_begin[a * n + static_cast<std::size_t>(A.next[k]) + 1];
  }
  for (std::size_t k = 1; k < A.pre_begin.size(); ++k) A.pre_begin[k] += A.pre_begin[k - 1];
  A.pre.resize(n * A.letters);
  {
    std::vector<std::int32_t> fill(A.pre_begin.begin(), A.pre_begin.end() - 1);
    for (std::size_t k = 0; k < n * A.letters; ++k) {
      const std::size_t a = k / n, c = k % n;
      A.pre[fill[a * n + static_cast<std::size_t>(A.next[k])]++] = static_cast<std::int32_t>(c);
    }
  }
  if (n > 0 && A.words <= Automaton::max_chunk_words) {
    constexpr std::size_t bits = Automaton::chunk_bits, values = std::size_t{1} << bits;
    const std::size_t W = A.words, chunks = W * 64 / bits;
    A.chunk_image.assign(static_cast<std::size_t>(A.letters) * chunks * values * W, 0);
    for (int a = 0; a < A.letters; ++a)
      for (std::size_t b = 0; b < chunks; ++b)
        for (std::size_t v = 1; v < values; ++v) {
          std::uint64_t* row = A.chunk_image.data() + ((static_cast<std::size_t>(a) * chunks + b) * values + v) * W;
          for (std::size_t bit = 0; bit < bits; ++bit) {
            const std::size_t c = b * bits + bit;
            if (!((v >> bit) & 1u) || c >= n) continue;
            const auto t = static_cast<std::size_t>(A.next[static_cast<std::size_t>(a) * n + c]);
            row[t >> 6] |= std::uint64_t{1} << (t & 63);
          }
        }
  }
  return A;
}

// Pair merge distances under T.cost_mask: a 0-1 breadth-first search backward from the
// merged pairs (a plain BFS when every letter costs one). Only when the table and the
// search's lists fit `budget` bytes (0 = no limit: then n <= 9000, the 8,493-cell leaf's
// table and lists take ~0.4 GiB).
void build_pairs(const Automaton& A, MergeTables& T, std::uint64_t budget) {
  const auto n = static_cast<std::size_t>(A.n);
  T.n = n;
  T.words = A.words;
  const std::uint64_t table = static_cast<std::uint64_t>(n) * n * 2 + static_cast<std::uint64_t>(n) * n * 4;
  const bool fits = budget ? table <= budget && n <= 40000 : n <= 9000;
  if (n < 2 || !fits) return;
  T.pair.assign(n * n, inf16);
  std::vector<std::uint32_t> level_now, level_next;  // pairs x * n + y, x <= y (x == y: merged)
  for (std::size_t c = 0; c < n; ++c) {
    T.pair[c * n + c] = 0;
    level_now.push_back(static_cast<std::uint32_t>(c * n + c));
  }
  std::uint32_t level = 0;
  while (!level_now.empty() || !level_next.empty()) {
    if (level_now.empty()) {
      level_now.swap(level_next);
      ++level;
      if (level + 1 >= inf16) break;
      continue;
    }
    const std::uint32_t code = level_now.back();
    level_now.pop_back();
    const std::size_t x = code / n, y = code % n;
    if (T.pair[code] != level) continue;  // settled lower already
    for (int a = 0; a < A.letters; ++a) {
      const std::uint32_t cost = T.cost_mask >> a & 1u;
      const std::size_t base = static_cast<std::size_t>(a) * n;
      for (auto p = A.pre_begin[base + x]; p < A.pre_begin[base + x + 1]; ++p)
        for (auto q = (x == y ? p + 1 : A.pre_begin[base + y]); q < A.pre_begin[base + y + 1]; ++q) {
          auto u = static_cast<std::size_t>(A.pre[static_cast<std::size_t>(p)]),
               v = static_cast<std::size_t>(A.pre[static_cast<std::size_t>(q)]);
          if (u == v) continue;
          if (u > v) std::swap(u, v);
          const auto nd = static_cast<std::uint16_t>(level + cost);
          auto& slot = T.pair[u * n + v];
          if (nd >= slot) continue;
          slot = nd;
          T.pair[v * n + u] = nd;
          (cost ? level_next : level_now).push_back(static_cast<std::uint32_t>(u * n + v));
        }
    }
  }
  T.has_pairs = true;
}

// Triple merge distances: D3(S) = min over letters a of cost(a) + D(a(S)), where the
// image a(S) is a triple (D3), a pair (pair distance) or a single cell (0). Seeds are the
// triples one command maps onto a pair or a cell; then a bucketed backward search over
// preimage triples (a zero-cost step stays in its bucket). Only built when the table and
// its buckets fit the budget; then the triple index, when it fits too.
void build_triples(const Automaton& A, MergeTables& T, std::uint64_t budget, const Deadline& clock, double seconds) {
  if (!T.has_pairs || A.n < 3) return;
  const auto n = static_cast<std::uint64_t>(A.n);
  const std::uint64_t count = n * (n - 1) * (n - 2) / 6;
  const std::uint64_t bytes = count * (1 + 16);  // table + bucket entries (estimate)
  if (count > 20'000'000 || (budget && bytes > budget)) return;
  T.triple.assign(count, 255);
  std::vector<std::vector<std::uint64_t>> bucket(256);
  auto pack = [](std::uint64_t i, std::uint64_t j, std::uint64_t k) { return i | (j << 21) | (k << 42); };
  for (std::int32_t k = 2; k < A.n; ++k)
    for (std::int32_t j = 1; j < k; ++j)
      for (std::int32_t i = 0; i < j; ++i) {
        std::uint32_t best = inf16;
        for (int a = 0; a < A.letters; ++a) {
          const std::int32_t x = A.step(a, i), y = A.step(a, j), z = A.step(a, k);
          std::uint32_t v;
          if (x == y && y == z) v = 0;
          else if (x == y || x == z) v = T.d(y == x ? x : y, y == x ? z : x);
          else if (y == z) v = T.d(x, y);
          else continue;
          if (v == inf16) continue;  // that pair of the image never merges
          v += T.cost_mask >> a & 1u;
          if (v < best) best = v;
        }
        if (best >= inf16) continue;  // never merges (or only through other triples)
        if (best > 254) best = 254;
        T.triple[tri3(static_cast<std::uint64_t>(k)) + tri2(static_cast<std::uint64_t>(j)) + static_cast<std::size_t>(i)] =
            static_cast<std::uint8_t>(best);
        bucket[best].push_back(pack(i, j, k));
      }
  for (std::uint32_t d = 0; d < 254; ++d) {
    if (seconds > 0 && clock.elapsed() > seconds) {
      // An unfinished table is not a lower bound: drop it.
      decltype(T.triple)().swap(T.triple);
      return;
    }
    for (std::size_t e = 0; e < bucket[d].size(); ++e) {  // zero-cost steps append to bucket[d]
      const std::uint64_t pk = bucket[d][e];
      const auto i = static_cast<std::int32_t>(pk & 0x1FFFFF), j = static_cast<std::int32_t>((pk >> 21) & 0x1FFFFF),
                 k = static_cast<std::int32_t>(pk >> 42);
      if (T.t3(i, j, k) != d) continue;
      for (int a = 0; a < A.letters; ++a) {
        const std::uint32_t nd = d + (T.cost_mask >> a & 1u);
        const std::size_t base = static_cast<std::size_t>(a) * n;
        for (auto p = A.pre_begin[base + i]; p < A.pre_begin[base + i + 1]; ++p)
          for (auto q = A.pre_begin[base + j]; q < A.pre_begin[base + j + 1]; ++q)
            for (auto r = A.pre_begin[base + k]; r < A.pre_begin[base + k + 1]; ++r) {
              std::int32_t u = A.pre[p], v = A.pre[q], w = A.pre[r];
              if (u > v) std::swap(u, v);
              if (v > w) std::swap(v, w);
              if (u > v) std::swap(u, v);
              auto& slot = T.triple[tri3(static_cast<std::uint64_t>(w)) + tri2(static_cast<std::uint64_t>(v)) +
                                    static_cast<std::size_t>(u)];
              if (slot <= nd) continue;
              slot = static_cast<std::uint8_t>(nd);
              bucket[nd].push_back(pack(u, v, w));
            }
      }
    }
    std::vector<std::uint64_t>().swap(bucket[d]);
  }
  // Saturated: triples never reached from below 254 are at least 254 away (or never merge).
  if (!bucket[254].empty()) {
    T.saturated = true;
    for (auto& v : T.triple)
      if (v == 255) v = 254;
  }
  T.has_triples = true;
  // The per-pair threshold bitsets and the far bitsets (when they fit as well).
  const std::size_t W = T.words;
  T.pmax.assign(n * n, 0);
  for (std::int32_t j = 1; j < A.n; ++j)
    for (std::int32_t i = 0; i < j; ++i) {
      std::uint32_t head = 0;
      for (std::int32_t c = 0; c < A.n; ++c)
        if (c != i && c != j) head = std::max(head, T.t3(i, j, c));
      T.pmax[static_cast<std::size_t>(i) * n + j] = static_cast<std::uint8_t>(head);
      T.pmax[static_cast<std::size_t>(j) * n + i] = static_cast<std::uint8_t>(head);
      T.levels = std::max(T.levels, static_cast<int>(head) + 1);
    }
  const auto L = static_cast<std::size_t>(T.levels);
  const std::uint64_t third_bytes = n * (n - 1) / 2 * L * W * 8;
  // Without a memory limit the bitsets are capped at 1 GiB (n ~ 350).
  if ((budget && third_bytes + n * L * W * 8 > budget) ||
      third_bytes > (budget ? std::uint64_t{3} << 30 : std::uint64_t{1} << 30)) {
    std::vector<std::uint8_t>().swap(T.pmax);
    T.levels = 0;
    return;
  }
  T.third.assign(n * (n - 1) / 2 * L * W, 0);
  for (std::int32_t j = 1; j < A.n; ++j) {
    if (seconds > 0 && clock.elapsed() > seconds) {  // unfinished: fall back to the scans
      decltype(T.third)().swap(T.third);
      std::vector<std::uint8_t>().swap(T.pmax);
      T.levels = 0;
      return;
    }
    for (std::int32_t i = 0; i < j; ++i) {
      // Row t = cells c with D3(i, j, c) > t: mark c in row D3 - 1, then suffix unions.
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      for (std::int32_t c = 0; c < A.n; ++c) {
        if (c == i || c == j) continue;
        const std::uint32_t v = T.t3(i, j, c);
        if (v > 0) T.third_row(ui, uj, v - 1)[static_cast<std::size_t>(c) >> 6] |= std::uint64_t{1} << (c & 63);
      }
      for (std::size_t t = L - 1; t-- > 0;) {
        std::uint64_t* row = T.third_row(ui, uj, t);
        const std::uint64_t* up = T.third_row(ui, uj, t + 1);
        for (std::size_t w = 0; w < W; ++w) row[w] |= up[w];
      }
    }
  }
  T.far.assign(n * L * W, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const int head = T.pmax[i * n + j];
      for (int t = 0; t < head; ++t)
        T.far[(static_cast<std::size_t>(t) * n + i) * W + (j >> 6)] |= std::uint64_t{1} << (j & 63);
    }
}

// Axis tables (see axis_bound): for each axis, its pair letter-count table and the pair
// index, when they fit a quarter of the memory budget left. (Triples were tried too: on
// random polyominoes their axis maxima equalled the pairs' at the root and cut the nodes
// by under 0.1 %, for twice the time per node.)
void build_axes(Automaton& A, std::uint64_t memory_limit) {
  if (!A.all.has_pairs || A.n < 3 || A.n > 4000) return;
  std::uint32_t axis_mask[3] = {0, 0, 0};
  for (int a = 0; a < A.letters; ++a)
    axis_mask[static_cast<std::size_t>(A.dirs[static_cast<std::size_t>(a)]) / 2] |= 1u << a;
  int used = 0;
  for (auto m : axis_mask) used += m != 0;
  if (used < 2) return;
  const auto n = static_cast<std::size_t>(A.n);
  const std::size_t W = A.words;
  for (auto m : axis_mask) {
    if (!m) continue;
    const std::uint64_t left = memory_limit ? memory_limit - std::min(memory_limit, A.memory_bytes()) : 0;
    const std::uint64_t budget = memory_limit ? std::max<std::uint64_t>(1, left / 4) : std::uint64_t{1} << 30;
    MergeTables T;
    T.cost_mask = m;
    build_pairs(A, T, budget);
    std::uint32_t top = 0;
    if (T.has_pairs)
      for (std::size_t k = 0; k < n * n; ++k)
        if (T.pair[k] != inf16) top = std::max<std::uint32_t>(top, std::min<std::uint32_t>(T.pair[k], 254));
    const std::size_t L = top + 1;
    if (!T.has_pairs || T.memory_bytes() + (n + 1) * L * W * 8 > budget) {
      A.axes.clear();
      return;
    }
    T.pair_levels = static_cast<int>(L);
    T.pair_far.assign(L * n * W, 0);
    T.pair_hot.assign(L * W, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const std::uint16_t dd = T.pair[i * n + j];
        if (i == j || dd == inf16) continue;  // never merges: the plain bound reports it
        for (std::size_t t = 0; t < std::min<std::size_t>(dd, 254); ++t) {
          T.pair_far[(t * n + i) * W + (j >> 6)] |= std::uint64_t{1} << (j & 63);
          T.pair_hot[t * W + (i >> 6)] |= std::uint64_t{1} << (i & 63);
        }
      }
    A.axes.push_back(std::move(T));
  }
}

// Sorts four values with a five-comparator network (branch-free min/max: the quadruple
// BFS sorts every preimage it generates, hundreds of millions for 150 cells).
inline void sort4(std::int32_t* y) {
  auto cs = [&](int a, int b) {
    const std::int32_t lo = std::min(y[a], y[b]), hi = std::max(y[a], y[b]);
    y[a] = lo;
    y[b] = hi;
  };
  cs(0, 1);
  cs(2, 3);
  cs(0, 2);
  cs(1, 3);
  cs(1, 2);
}

// The table builds' threads: work(t) for t in [0, threads) on up to four threads, this
// one included (the search's Lanes are not used: a build is one long step per thread).
unsigned build_threads() { return std::max(1u, std::min(4u, std::thread::hardware_concurrency())); }
template <class F>
void run_build_threads(unsigned threads, F&& work) {
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0u);
  for (auto& th : pool) th.join();
}

// A build's deadline (`seconds` absolute on `clock`, 0 = none), checked by every thread;
// once passed it stays passed, so that all threads stop and the build is dropped.
class BuildDeadline {
 public:
  BuildDeadline(const Deadline& clock, double seconds) : clock_(clock), seconds_(seconds) {}
  bool past() {
    if (late_.load(std::memory_order_relaxed)) return true;
    if (seconds_ > 0 && clock_.elapsed() > seconds_) late_.store(true, std::memory_order_relaxed);
    return late_.load(std::memory_order_relaxed);
  }
  /// Whether some thread found the deadline passed (without looking at the clock again).
  bool stopped() const { return late_.load(std::memory_order_relaxed); }

 private:
  const Deadline& clock_;
  double seconds_;
  std::atomic<bool> late_{false};
};

// Quadruple merge distances, built like the triples (seeds: quadruples that one command
// maps onto at most three cells; then a bucketed backward BFS over preimages). Only for
// worlds where the table and its buckets fit the memory budget. Both the seeding and
// each BFS level are split over the machine's cores (up to four threads): each thread
// seeds its own slice of the table, and the BFS updates are relaxed atomic byte stores
// (two threads lowering the same entry both write d + 1, at worst queueing it twice).
// `seconds`: absolute deadline on `clock` (0 = none), checked by every thread every 64
// entries (a level of a 300-cell table takes seconds); an unfinished table is dropped.
// `held`: raised to the most bytes the build held at once (the table and its buckets),
// so that the caller's peak includes a table that was dropped.
void build_quads(Automaton& A, std::uint64_t memory_limit, const Deadline& clock, double seconds, std::uint64_t& held) {
  if (!A.all.has_triples || A.n < 4) return;
  const auto n = static_cast<std::uint64_t>(A.n);
  const std::uint64_t count = n * (n - 1) * (n - 2) * (n - 3) / 24;
  const std::uint64_t bytes = count * (1 + 10);  // table + bucket entries (estimate)
  if (count > max_quadruples || (memory_limit && A.memory_bytes() + bytes > memory_limit)) return;
  const std::uint64_t base = A.memory_bytes();  // what the automaton held before
  A.b4.resize(n + 1);
  for (std::uint64_t k = 0; k <= n; ++k) A.b4[k] = k >= 4 ? k * (k - 1) * (k - 2) * (k - 3) / 24 : 0;
  A.quad.assign(count, 255);
  const unsigned threads = build_threads();
  BuildDeadline deadline(clock, seconds);
  auto past = [&]() { return deadline.past(); };
  auto drop = [&]() { decltype(A.quad)().swap(A.quad); };
  using Buckets = std::vector<std::vector<std::uint64_t>>;
  auto bytes_of = [](const Buckets& lists) {
    std::uint64_t b = 0;
    for (const auto& v : lists) b += v.capacity() * 8;
    return b;
  };
  auto note_held = [&](std::uint64_t list_bytes) { held = std::max(held, base + A.quad.capacity() + list_bytes); };
  auto pack = [](std::uint64_t i, std::uint64_t j, std::uint64_t k, std::uint64_t l) {
    return i | (j << 16) | (k << 32) | (l << 48);
  };
  const std::uint32_t dead3 = A.all.saturated ? 256 : 255;
  // Seeds: thread t takes the largest cells l with l % threads == t (interleaved, so the
  // slices are about equal).
  std::vector<Buckets> local(threads, Buckets(256));
  run_build_threads(threads, [&](unsigned t) {
    for (std::int32_t l = 3 + static_cast<std::int32_t>(t); l < A.n; l += static_cast<std::int32_t>(threads)) {
      if (past()) return;
      std::size_t idx = A.b4[static_cast<std::size_t>(l)];
      for (std::int32_t k = 2; k < l; ++k)
        for (std::int32_t j = 1; j < k; ++j)
          for (std::int32_t i = 0; i < j; ++i, ++idx) {
            std::uint32_t best = inf16;
            for (int a = 0; a < A.letters; ++a) {
              std::int32_t x[4] = {A.step(a, i), A.step(a, j), A.step(a, k), A.step(a, l)};
              if (x[0] != x[1] && x[0] != x[2] && x[0] != x[3] && x[1] != x[2] && x[1] != x[3] && x[2] != x[3]) continue;
              std::sort(x, x + 4);
              const int u = static_cast<int>(std::unique(x, x + 4) - x);
              std::uint32_t v;
              if (u == 1) v = 1;
              else if (u == 2) v = A.all.d(x[0], x[1]) == inf16 ? inf16 : 1u + A.all.d(x[0], x[1]);
              else if (u == 3) {
                const std::uint32_t tv = A.all.t3(x[0], x[1], x[2]);
                v = tv >= dead3 ? inf16 : 1u + tv;
              } else continue;
              best = std::min(best, v);
            }
            if (best >= inf16) continue;
            if (best > 254) best = 254;
            A.quad[idx] = static_cast<std::uint8_t>(best);
            local[t][best].push_back(pack(i, j, k, l));
          }
    }
  });
  {
    std::uint64_t b = 0;
    for (const auto& lb : local) b += bytes_of(lb);
    note_held(b);
  }
  if (past()) return drop();
  Buckets bucket(256);
  for (auto& lb : local)
    for (std::size_t d = 0; d < 256; ++d) {
      bucket[d].insert(bucket[d].end(), lb[d].begin(), lb[d].end());
      std::vector<std::uint64_t>().swap(lb[d]);
    }
  auto qindex = [&](const std::int32_t* y) {
    return A.b4[static_cast<std::size_t>(y[3])] + tri3(static_cast<std::uint64_t>(y[2])) +
           tri2(static_cast<std::uint64_t>(y[1])) + static_cast<std::size_t>(y[0]);
  };
  std::vector<std::vector<std::uint64_t>> next_local(threads);
  for (std::uint32_t d = 1; d < 254; ++d) {
    if (past()) return drop();
    const auto& cur = bucket[d];
    const std::size_t per = (cur.size() + threads - 1) / threads;
    run_build_threads(threads, [&](unsigned t) {
      // Chunks with software prefetching: the table is far larger than the caches and
      // every step is a random access, so the loads of a chunk are issued together.
      constexpr std::size_t chunk = 64;
      std::vector<std::pair<std::size_t, std::uint64_t>> pending;
      std::size_t own[chunk];
      auto& out = next_local[t];
      const std::size_t lo = std::min(cur.size(), t * per), hi = std::min(cur.size(), lo + per);
      for (std::size_t e0 = lo; e0 < hi; e0 += chunk) {
        if (past()) return;
        const std::size_t e1 = std::min(hi, e0 + chunk);
        for (std::size_t e = e0; e < e1; ++e) {
          const std::uint64_t pk = cur[e];
          const std::int32_t y[4] = {static_cast<std::int32_t>(pk & 0xFFFF), static_cast<std::int32_t>((pk >> 16) & 0xFFFF),
                                     static_cast<std::int32_t>((pk >> 32) & 0xFFFF), static_cast<std::int32_t>(pk >> 48)};
          own[e - e0] = qindex(y);
          __builtin_prefetch(A.quad.data() + own[e - e0]);
        }
        pending.clear();
        for (std::size_t e = e0; e < e1; ++e) {
          if (std::atomic_ref<std::uint8_t>(A.quad[own[e - e0]]).load(std::memory_order_relaxed) != d) continue;
          const std::uint64_t pk = cur[e];
          const auto i = static_cast<std::int32_t>(pk & 0xFFFF), j = static_cast<std::int32_t>((pk >> 16) & 0xFFFF),
                     k = static_cast<std::int32_t>((pk >> 32) & 0xFFFF), l = static_cast<std::int32_t>(pk >> 48);
          for (int a = 0; a < A.letters; ++a) {
            const std::size_t base = static_cast<std::size_t>(a) * n;
            for (auto p = A.pre_begin[base + i]; p < A.pre_begin[base + i + 1]; ++p)
              for (auto q = A.pre_begin[base + j]; q < A.pre_begin[base + j + 1]; ++q)
                for (auto r = A.pre_begin[base + k]; r < A.pre_begin[base + k + 1]; ++r)
                  for (auto s = A.pre_begin[base + l]; s < A.pre_begin[base + l + 1]; ++s) {
                    std::int32_t y[4] = {A.pre[p], A.pre[q], A.pre[r], A.pre[s]};
                    sort4(y);
                    const std::size_t qi = qindex(y);
                    __builtin_prefetch(A.quad.data() + qi, 1);
                    pending.emplace_back(qi, pack(y[0], y[1], y[2], y[3]));
                  }
          }
        }
        for (const auto& [qi, pk] : pending) {
          std::atomic_ref<std::uint8_t> slot(A.quad[qi]);
          if (slot.load(std::memory_order_relaxed) <= d + 1) continue;
          slot.store(static_cast<std::uint8_t>(d + 1), std::memory_order_relaxed);
          out.push_back(pk);
        }
      }
    });
    note_held(bytes_of(bucket) + bytes_of(next_local));
    if (past()) return drop();
    for (auto& v : next_local) {
      bucket[d + 1].insert(bucket[d + 1].end(), v.begin(), v.end());
      v.clear();
    }
    std::vector<std::uint64_t>().swap(bucket[d]);
  }
  if (!bucket[254].empty()) {
    A.quad_saturated = true;
    for (auto& v : A.quad)
      if (v == 255) v = 254;
  }
  A.has_quads = true;
}

// The fourth-cell lists (Automaton::fourths) once the quadruple table exists, when they
// fit `memory_limit` (128 bytes a triple: 70 MB for 150 cells, 570 MB for 300), on up to
// four threads; dropped when the deadline passes before they are complete.
void build_fourths(Automaton& A, std::uint64_t memory_limit, const Deadline& clock, double seconds, int fourth_cells) {
  const auto n = static_cast<std::uint64_t>(A.n);
  const std::uint64_t triples = n * (n - 1) * (n - 2) / 6;
  if (!A.has_quads || n < 8 || fourth_cells <= 0 ||
      (memory_limit && A.memory_bytes() + triples * sizeof(Automaton::Fourths) > memory_limit))
    return;
  const auto list_size = static_cast<std::size_t>(std::min(fourth_cells, Automaton::Fourths::size));
  A.fourths.resize(triples);
  const unsigned threads = build_threads();
  BuildDeadline deadline(clock, seconds);
  run_build_threads(threads, [&](unsigned t) {
    // For each b < c, the values of all a < b and every fourth cell x, read in the table's
    // order (consecutive a are consecutive entries), then the best list_size per a.
    std::vector<std::uint8_t> val;
    for (std::int32_t c = 2 + static_cast<std::int32_t>(t); c < A.n; c += static_cast<std::int32_t>(threads)) {
      if (deadline.past()) return;
      const auto uc = static_cast<std::uint64_t>(c);
      for (std::int32_t b = 1; b < c; ++b) {
        const auto ub = static_cast<std::uint64_t>(b);
        val.assign(ub * n, 0);
        for (std::uint64_t x = 0; x < n; ++x) {
          if (x == ub || x == uc) continue;
          std::uint8_t* out = val.data() + x;
          if (x > uc) {
            const std::uint8_t* q = A.quad.data() + A.b4[x] + tri3(uc) + tri2(ub);
            for (std::uint64_t a = 0; a < ub; ++a) out[a * n] = q[a];
          } else if (x > ub) {
            const std::uint8_t* q = A.quad.data() + A.b4[uc] + tri3(x) + tri2(ub);
            for (std::uint64_t a = 0; a < ub; ++a) out[a * n] = q[a];
          } else {  // x < b: (x, a, b, c) for a > x, (a, x, b, c) for a < x
            const std::uint64_t top = A.b4[uc] + tri3(ub);
            for (std::uint64_t a = 0; a < x; ++a) out[a * n] = A.quad[top + tri2(x) + a];
            for (std::uint64_t a = x + 1; a < ub; ++a) out[a * n] = A.quad[top + tri2(a) + x];
          }
        }
        for (std::uint64_t a = 0; a < ub; ++a) {
          // Counting selection: the k largest values, ties to the larger cell (best_fourth's
          // fall-back breaks ties the same way), in value order.
          const std::uint8_t* v = val.data() + a * n;
          std::uint8_t top = 0;  // the largest value (the three cells' own entries are 0)
          for (std::uint64_t x = 0; x < n; ++x) top = std::max(top, v[x]);
          // Two histograms (alternate cells): consecutive increments of one counter wait
          // on each other. The three cells' own zero entries are counted too; the cut never
          // reaches 0 (every D4 is at least 1 and k <= n - 3), so they are never listed.
          std::uint32_t hist[2][256];
          std::fill(hist[0], hist[0] + top + 1, 0);
          std::fill(hist[1], hist[1] + top + 1, 0);
          std::uint64_t x2 = 0;
          for (; x2 + 1 < n; x2 += 2) {
            ++hist[0][v[x2]];
            ++hist[1][v[x2 + 1]];
          }
          if (x2 < n) ++hist[0][v[x2]];
          const std::size_t k = std::min<std::size_t>(n - 3, list_size);
          std::uint32_t offset[256];
          std::size_t above = 0;
          int cut = top;  // the smallest value listed
          for (; cut > 0 && above + hist[0][cut] + hist[1][cut] < k; --cut) {
            offset[cut] = static_cast<std::uint32_t>(above);
            above += hist[0][cut] + hist[1][cut];
          }
          offset[cut] = static_cast<std::uint32_t>(above);
          offset[0] = static_cast<std::uint32_t>(k);  // values below the cut: slot k, a dummy
          // Without branches: every cell is written, the unlisted ones to the dummy slot.
          std::uint16_t cell[Automaton::Fourths::size + 1];
          std::uint8_t value[Automaton::Fourths::size + 1];
          for (std::uint64_t x = n; x-- > 0;) {
            const std::uint8_t vx = v[x];
            const std::size_t idx = vx >= cut ? vx : 0;
            const std::uint32_t e = offset[idx];
            const std::size_t slot = e < k ? e : k;
            cell[slot] = static_cast<std::uint16_t>(x);
            value[slot] = vx;
            offset[idx] = e + (e < k);
          }
          auto& f = A.fourths[tri3(uc) + tri2(ub) + a];
          f.count = static_cast<std::uint8_t>(k);
          std::copy(cell, cell + k, f.cell);
          std::copy(value, value + k, f.value);
        }
      }
    }
  });
  if (deadline.stopped()) decltype(A.fourths)().swap(A.fourths);  // unfinished: not used
}

// The quadruple table, then the fourth-cell lists, each within the memory budget that
// `budget()` gives when it starts (the lists are checked against what the table left).
template <class Budget>
void build_quadruple_bounds(Automaton& A, Budget&& budget, const Deadline& clock, double seconds, std::uint64_t& held,
                            int fourth_cells) {
  build_quads(A, budget(), clock, seconds, held);
  build_fourths(A, budget(), clock, seconds, fourth_cells);
}

void set_target(Automaton& A, std::int32_t dense_cell) {
  const auto n = static_cast<std::size_t>(A.n);
  A.cell = dense_cell;
  A.to_cell.assign(n, inf16);
  std::vector<std::int32_t> queue = {dense_cell};
  A.to_cell[static_cast<std::size_t>(dense_cell)] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::int32_t t = queue[head];
    for (int a = 0; a < A.letters; ++a) {
      const std::size_t k = static_cast<std::size_t>(a) * n + static_cast<std::size_t>(t);
      for (auto i = A.pre_begin[k]; i < A.pre_begin[k + 1]; ++i) {
        const std::int32_t c = A.pre[static_cast<std::size_t>(i)];
        if (A.to_cell[static_cast<std::size_t>(c)] != inf16) continue;
        A.to_cell[static_cast<std::size_t>(c)] = static_cast<std::uint16_t>(A.to_cell[static_cast<std::size_t>(t)] + 1);
        queue.push_back(c);
      }
    }
  }
}

template <class F>
void for_each_bit(const std::uint64_t* w, std::size_t words, F&& f) {
  for (std::size_t k = 0; k < words; ++k) {
    std::uint64_t cur = w[k];
    while (cur) {
      f(static_cast<std::int32_t>((k << 6) + static_cast<std::size_t>(std::countr_zero(cur))));
      cur &= cur - 1;
    }
  }
}

template <std::size_t W>
void image_by_chunks(const Automaton& A, int a, const std::uint64_t* in, std::uint64_t* out) {
  constexpr std::size_t bits = Automaton::chunk_bits, values = std::size_t{1} << bits, per_word = 64 / bits;
  std::uint64_t acc[W] = {};
  const std::uint64_t* rows = A.chunk_image.data() + static_cast<std::size_t>(a) * W * per_word * values * W;
  for (std::size_t k = 0; k < W; ++k)
    for (std::size_t b = 0; b < per_word; ++b) {
      const std::uint64_t* row = rows + ((k * per_word + b) * values + ((in[k] >> (bits * b)) & (values - 1))) * W;
      for (std::size_t x = 0; x < W; ++x) acc[x] |= row[x];
    }
  std::copy(acc, acc + W, out);
}

// The image of configuration `in` under letter a (words = A.words).
void image(const Automaton& A, int a, const std::uint64_t* in, std::uint64_t* out, std::size_t words) {
  if (!A.chunk_image.empty()) {
    switch (words) {
      case 1: return image_by_chunks<1>(A, a, in, out);
      case 2: return image_by_chunks<2>(A, a, in, out);
      case 3: return image_by_chunks<3>(A, a, in, out);
      case 4: return image_by_chunks<4>(A, a, in, out);
      case 5: return image_by_chunks<5>(A, a, in, out);
      default: break;
    }
  }
  std::fill(out, out + words, 0);
  const std::int32_t* nx = A.next.data() + static_cast<std::size_t>(a) * A.n;
  for_each_bit(in, words, [&](std::int32_t c) {
    const std::int32_t t = nx[c];
    out[t >> 6] |= std::uint64_t{1} << (t & 63);
  });
}

bool is_goal(const Automaton& A, const std::uint64_t* w, std::size_t words) {
  const std::size_t c = detail::popcount_words(w, words);
  if (c == 0) return true;
  if (c > 1) return false;
  if (A.cell < 0) return true;
  return (w[A.cell >> 6] >> (A.cell & 63)) & 1u;
}

// Raises h to the maximum merge distance (under T) over the pairs and triples of the
// configuration (`cells` ascending, `bits` the same set), or returns inf16 when one of
// them never merges. With the triple index the maximum over all triples is exact (for
// each pair whose worst triple beats h, the threshold bitsets say whether a third cell
// of the configuration does); without it: every triple of a small configuration, else
// the worst pair with every third particle; without triples, the worst pair. The pair
// (wi, wj) of the worst triple found is reported when the index raised h (else n).
std::uint32_t triple_scan(const MergeTables& T, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
                          std::uint32_t h, std::size_t& wi, std::size_t& wj, std::uint32_t enough = inf16) {
  const std::size_t n = T.n, m = cells.size();
  wi = wj = n;
  if (!T.has_pairs || m < 2) return h;
  if (m == 2) {
    const std::uint32_t v = T.d(cells[0], cells[1]);
    return v == inf16 ? inf16 : std::max(h, v);
  }
  const std::uint32_t dead = T.saturated ? 256 : 255;
  if (T.has_triples && !T.third.empty()) {
    const std::size_t W = T.words;
    const auto L = static_cast<std::size_t>(T.levels);
    for (std::size_t a = 0; a + 1 < m; ++a) {
      const auto i = static_cast<std::size_t>(cells[a]);
      if (h + 1 >= L) break;  // nothing can beat h
      const std::uint64_t* f = T.far_row(i, h);
      // Candidates j > i in the configuration with pmax(i, j) > h.
      for (std::size_t w = i >> 6; w < W; ++w) {
        std::uint64_t cand = f[w] & bits[w];
        if (w == (i >> 6)) cand &= (i & 63) == 63 ? 0 : (~std::uint64_t{0} << ((i & 63) + 1));
        while (cand) {
          const std::size_t j = (w << 6) + static_cast<std::size_t>(std::countr_zero(cand));
          cand &= cand - 1;
          const std::size_t top = T.pmax[i * n + j];
          // Raise h while some third particle c of the configuration has D3(i, j, c) > h.
          while (h < top) {
            const std::uint64_t* row = T.third_row(i, j, h);
            bool hit = false;
            for (std::size_t k = 0; k < W; ++k)
              if (row[k] & bits[k]) {
                hit = true;
                break;
              }
            if (!hit) break;
            ++h;
            wi = i;
            wj = j;
          }
          if (h >= dead) return inf16;
          if (h >= enough) return h;
        }
      }
    }
    return h;
  }
  if (!T.pair_far.empty()) {  // exact pair maximum from the pair index
    // A cell with no partner above level t has none above any higher level either.
    const std::size_t W = T.words;
    const auto L = static_cast<std::size_t>(T.pair_levels);
    if (h + 1 >= L) return h;
    const std::uint64_t* hot = T.pair_hot.data() + h * W;
    for (std::size_t w = 0; w < W; ++w)
      for (std::uint64_t cand = hot[w] & bits[w]; cand; cand &= cand - 1) {
        const std::size_t c = (w << 6) + static_cast<std::size_t>(std::countr_zero(cand));
        while (h + 1 < L) {
          const std::uint64_t* row = T.pair_far.data() + (h * n + c) * W;
          std::uint64_t any = 0;
          for (std::size_t k = 0; k < W; ++k) any |= row[k] & bits[k];
          if (!any) break;
          ++h;
        }
      }
    return h;
  }
  std::int32_t wa = -1, wb = -1;
  std::uint32_t hp = 0;
  for (std::size_t i = 0; i + 1 < m; ++i) {
    const std::uint16_t* row = T.pair.data() + static_cast<std::size_t>(cells[i]) * n;
    for (std::size_t j = i + 1; j < m; ++j) {
      const std::uint32_t v = row[cells[j]];
      if (v > hp) {
        if (v == inf16) return inf16;
        hp = v;
        wa = cells[i];
        wb = cells[j];
      }
    }
  }
  h = std::max(h, hp);
  if (!T.has_triples) return h;
  if (m <= 14) {
    for (std::size_t i = 0; i + 2 < m; ++i)
      for (std::size_t j = i + 1; j + 1 < m; ++j)
        for (std::size_t k = j + 1; k < m; ++k) {
          const std::uint32_t v = T.t3(cells[i], cells[j], cells[k]);
          if (v > h) {
            if (v >= dead) return inf16;
            h = v;
          }
        }
    return h;
  }
  if (wa >= 0)
    for (auto c : cells) {
      if (c == wa || c == wb) continue;
      const std::uint32_t v = T.t3(wa, wb, c);
      if (v > h) {
        if (v >= dead) return inf16;
        h = v;
      }
    }
  return h;
}

std::uint32_t quad_bound(const Automaton& A, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
                         std::uint32_t h, std::int32_t ti, std::int32_t tj, std::int32_t tk,
                         const std::int32_t* witness_in, int witnesses, std::int32_t* witness_out, std::uint32_t enough);

// Lower bound for the configuration whose cells are `cells` (ascending dense indices,
// `bits` the same set as a bitset); `known` is a bound already known to hold (e.g. the
// parent's bound minus one), `triple_floor` one for the triple maximum alone; the triple
// maximum (or the floor, when the triples were not scanned) goes to `triple_out`. inf16
// when some pair (or triple) can never merge. `witness_in` holds `witnesses` quadruples
// (4 cells each, the first -1 when absent) to start the quadruple part from.
// The plain merge distances: the triple maximum (triple_scan), then the quadruples
// (quad_bound) when their table exists; and, when a cell is asked for, the distance of
// every particle to it. Any maximum over merge distances of sub-configurations is
// admissible; the maximum over all triples is also consistent.
std::uint32_t lower_bound(const Automaton& A, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
                          std::uint32_t triple_floor, std::uint32_t known, const std::int32_t* witness_in,
                          int witnesses, std::int32_t* witness_out, std::uint32_t* triple_out,
                          std::uint32_t enough = inf16) {
  if (witness_out) witness_out[0] = -1;
  bool climb = !A.fourths.empty() && cells.size() > 8;
  if (climb) {
    climb = false;
    for (int x = 0; x < witnesses; ++x) climb = climb || witness_in[4 * x] >= 0;
  }
  // With the fourth-cell lists and a witness to climb from, the triple scan is skipped: it
  // raised the bound above `known` on under 8 % of the nodes (150-cell polyominoes) and was
  // there to find a triple to start the quadruples from. Otherwise it starts from its own
  // floor (the parent's triple maximum minus one), not from `known`: started higher it
  // would often raise nothing and so find no worst triple to seed the quadruple bound
  // (measured: 2-3 times more nodes).
  std::size_t wi = A.all.n, wj = A.all.n;
  const std::uint32_t t = climb ? triple_floor : triple_scan(A.all, cells, bits, triple_floor, wi, wj, enough);
  if (triple_out) *triple_out = t;
  if (t == inf16) return inf16;
  std::uint32_t h = std::max(known, t);
  if (h >= enough) return h;
  if (A.cell >= 0)
    for (auto c : cells) h = std::max<std::uint32_t>(h, A.to_cell[static_cast<std::size_t>(c)]);
  if (!A.has_quads || cells.size() < 4) return h;
  std::int32_t wk = -1;
  if (wi < A.all.n && t > 0) {  // the third particle: a cell of the configuration above level t - 1
    const std::size_t W = A.words;
    const std::uint64_t* row = A.all.third_row(wi, wj, t - 1);
    for (std::size_t k = 0; k < W && wk < 0; ++k)
      if (row[k] & bits[k])
        wk = static_cast<std::int32_t>((k << 6) + static_cast<std::size_t>(std::countr_zero(row[k] & bits[k])));
  }
  return quad_bound(A, cells, bits, h, wk >= 0 ? static_cast<std::int32_t>(wi) : -1, static_cast<std::int32_t>(wj), wk,
                    witness_in, witnesses, witness_out, enough);
}

// Axis bound. For an axis (u/d, l/r or f/b), D_X(S) is the fewest letters of that axis
// in any word that maps S into one cell (tables built with those letters costing one and
// the others nothing). A collecting word maps every sub-configuration into one cell, so
// it holds at least max over triples T of the configuration of D_X(T) letters of axis X,
// and its length is at least the sum of these maxima over the axes. Example (discrete
// moves): one pair needing 20 vertical moves and another needing 15 horizontal ones force
// 35 commands, while each pair alone merges in about 25. (Every other partition of the
// letters was tried on random polyominoes; the axis partition gave the maximum in all
// but a handful of configurations.) Consistent: a command lowers its own axis's maximum
// by at most one and the others' not at all. `floor` holds per-axis values known to hold
// (the parent's, minus one for the command's axis; null: none); the maxima go to `out`.
std::uint32_t axis_bound(const Automaton& A, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
                         const std::uint8_t* floor, std::uint8_t* out) {
  std::uint32_t sum = 0;
  for (std::size_t x = 0; x < A.axes.size(); ++x) {
    std::size_t wi, wj;
    std::uint32_t v = triple_scan(A.axes[x], cells, bits, floor ? floor[x] : 0, wi, wj);
    if (v == inf16) v = 0;  // never merges: the plain bound reports it
    v = std::min<std::uint32_t>(v, 254);
    out[x] = static_cast<std::uint8_t>(v);
    sum += v;
  }
  return sum;
}

// The best fourth particle for the triple a < b < c of a configuration: the largest
// D4({a, b, c, x}) over its other particles x, when it is above `floor`; {0, -1} otherwise.
// From the triple's fourth-cell list (two cache lines) unless every listed cell is outside
// the configuration and could still beat `floor`; then one table access per particle.
std::pair<std::uint32_t, std::int32_t> best_fourth(const Automaton& A, const std::vector<std::int32_t>& cells,
                                                   const std::uint64_t* bits, const std::int32_t* t,
                                                   std::uint32_t floor) {
  const auto& f = A.fourths[tri3(static_cast<std::uint64_t>(t[2])) + tri2(static_cast<std::uint64_t>(t[1])) +
                            static_cast<std::size_t>(t[0])];
  for (int e = 0; e < f.count; ++e) {
    if (f.value[e] <= floor) return {0, -1};
    const std::int32_t x = f.cell[e];
    if ((bits[x >> 6] >> (x & 63)) & 1u) return {f.value[e], x};
  }
  if (f.count + 3 == A.n) return {0, -1};  // the list holds every other cell
  std::pair<std::uint32_t, std::int32_t> best{0, -1};
  for (auto x : cells) {  // ties to the larger cell, as in the lists
    if (x == t[0] || x == t[1] || x == t[2]) continue;
    const std::uint32_t v = A.q4(t[0], t[1], t[2], x);
    if (v > floor && v >= best.first) best = {v, x};
  }
  return best;
}

// The quadruple part of the bound: all quadruples of a small configuration. Otherwise,
// with the fourth-cell lists, a local search from each witness quadruple and from the
// worst triple (ti, tj, tk; ti < 0 when unknown) with its best fourth particle: replace
// one cell of the quadruple by the best fourth particle of the other three while that
// raises its distance. Without the lists: the witnesses, and the worst triple with every
// fourth particle. The worst quadruple found goes to witness_out.
std::uint32_t quad_bound(const Automaton& A, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
                         std::uint32_t h, std::int32_t ti, std::int32_t tj, std::int32_t tk,
                         const std::int32_t* witness_in, int witnesses, std::int32_t* witness_out, std::uint32_t enough) {
  const std::uint32_t dead = A.quad_saturated ? 256 : 255;
  const std::size_t m = cells.size();
  std::uint32_t worst = 0;  // the distance of the worst quadruple found
  auto take = [&](std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d, std::uint32_t v) {
    h = std::max(h, v);
    if (witness_out && (v > worst || witness_out[0] < 0)) {
      worst = v;
      witness_out[0] = a;
      witness_out[1] = b;
      witness_out[2] = c;
      witness_out[3] = d;
    }
  };
  if (m <= 8) {
    for (std::size_t a = 0; a + 3 < m; ++a)
      for (std::size_t b = a + 1; b + 2 < m; ++b)
        for (std::size_t c = b + 1; c + 1 < m; ++c)
          for (std::size_t d = c + 1; d < m; ++d)
            take(cells[a], cells[b], cells[c], cells[d], A.q4(cells[a], cells[b], cells[c], cells[d]));
    return h >= dead ? inf16 : h;
  }
  if (!A.fourths.empty()) {
    auto climb = [&](std::int32_t* q, std::uint32_t v) {
      take(q[0], q[1], q[2], q[3], v);
      for (int round = 0; round < 8 && h < enough && v < dead; ++round) {
        std::uint32_t best = v;
        std::int32_t next[4];
        // The four sub-triples' lists are random accesses: fetch them all first.
        std::int32_t sub[4][3];
        for (int drop = 0; drop < 4; ++drop) {
          for (int y = 0, z = 0; y < 4; ++y)
            if (y != drop) sub[drop][z++] = q[y];
          std::sort(sub[drop], sub[drop] + 3);
          const auto* f = &A.fourths[tri3(static_cast<std::uint64_t>(sub[drop][2])) +
                                     tri2(static_cast<std::uint64_t>(sub[drop][1])) + static_cast<std::size_t>(sub[drop][0])];
          __builtin_prefetch(f);
          __builtin_prefetch(reinterpret_cast<const char*>(f) + 64);
        }
        for (int drop = 0; drop < 4; ++drop) {
          const std::int32_t* t = sub[drop];
          const auto [u, x] = best_fourth(A, cells, bits, t, best);
          if (x < 0) continue;
          best = u;
          std::copy(t, t + 3, next);
          next[3] = x;
        }
        if (best == v) break;
        std::copy(next, next + 4, q);
        v = best;
        take(q[0], q[1], q[2], q[3], v);
      }
    };
    for (int w = 0; w < witnesses && h < enough; ++w) {
      if (witness_in[4 * w] < 0) continue;
      std::int32_t q[4];
      std::copy(witness_in + 4 * w, witness_in + 4 * w + 4, q);
      climb(q, A.q4(q[0], q[1], q[2], q[3]));
    }
    if (ti >= 0 && h < enough) {
      std::int32_t q[4] = {ti, tj, tk, -1};
      std::sort(q, q + 3);
      const auto [u, x] = best_fourth(A, cells, bits, q, 0);
      if (x >= 0) {
        q[3] = x;
        climb(q, u);
      }
    }
    return h >= dead ? inf16 : h;
  }
  for (int w = 0; w < witnesses; ++w) {
    const std::int32_t* q = witness_in + 4 * w;
    if (q[0] >= 0) take(q[0], q[1], q[2], q[3], A.q4(q[0], q[1], q[2], q[3]));
  }
  if (ti >= 0)
    for (auto x : cells) {
      if (h >= enough) break;
      if (x != ti && x != tj && x != tk) take(ti, tj, tk, x, A.q4(ti, tj, tk, x));
    }
  return h >= dead ? inf16 : h;
}

// Greedy pair merging (Eppstein's rule: merge the pair with the shortest merge word, walk
// it, repeat), then walk to the asked cell. Empty optional when impossible or too long.
std::optional<std::vector<int>> greedy_letters(const Automaton& A, const std::uint64_t* start, std::size_t words,
                                               const Deadline& clock, double seconds_budget) {
  if (!A.all.has_pairs) return std::nullopt;
  std::vector<std::uint64_t> cur(start, start + words), tmp(words);
  std::vector<int> out;
  std::vector<std::int32_t> cells;
  const std::size_t cap = 50'000'000;
  while (true) {
    cells.clear();
    for_each_bit(cur.data(), words, [&](std::int32_t c) { cells.push_back(c); });
    if (cells.size() <= 1) break;
    std::uint32_t best = inf16;
    std::int32_t bx = -1, by = -1;
    for (std::size_t i = 0; i + 1 < cells.size() && best > 1; ++i)
      for (std::size_t j = i + 1; j < cells.size(); ++j) {
        const std::uint32_t v = A.all.d(cells[i], cells[j]);
        if (v < best) {
          best = v;
          bx = cells[i];
          by = cells[j];
          if (best == 1) break;
        }
      }
    if (best == inf16) return std::nullopt;
    while (bx != by) {
      const std::uint32_t dxy = A.all.d(bx, by);
      int chosen = -1;
      for (int a = 0; a < A.letters && chosen < 0; ++a)
        if (std::uint32_t{A.all.d(A.step(a, bx), A.step(a, by))} + 1 == dxy) chosen = a;
      if (chosen < 0) return std::nullopt;  // cannot happen with a correct table
      out.push_back(chosen);
      bx = A.step(chosen, bx);
      by = A.step(chosen, by);
      image(A, chosen, cur.data(), tmp.data(), words);
      cur.swap(tmp);
    }
    if (out.size() > cap || (seconds_budget > 0 && clock.elapsed() > seconds_budget)) return std::nullopt;
  }
  if (A.cell >= 0 && !cells.empty()) {
    std::int32_t c = cells[0];
    if (A.to_cell[static_cast<std::size_t>(c)] == inf16) return std::nullopt;
    while (c != A.cell) {
      int chosen = -1;
      for (int a = 0; a < A.letters && chosen < 0; ++a)
        if (A.to_cell[static_cast<std::size_t>(A.step(a, c))] + 1 == A.to_cell[static_cast<std::size_t>(c)]) chosen = a;
      out.push_back(chosen);
      c = A.step(chosen, c);
    }
  }
  return out;
}

// A witness quadruple travels packed in 64 bits (4 x 16; all ones = none).
std::uint64_t pack_witness(const std::int32_t* w) {
  if (w[0] < 0) return ~std::uint64_t{0};
  return static_cast<std::uint64_t>(w[0]) | static_cast<std::uint64_t>(w[1]) << 16 |
         static_cast<std::uint64_t>(w[2]) << 32 | static_cast<std::uint64_t>(w[3]) << 48;
}

void unpack_witness(std::uint64_t packed, std::int32_t* out) {
  for (int k = 0; k < 4; ++k)
    out[k] = packed == ~std::uint64_t{0} ? -1 : static_cast<std::int32_t>((packed >> (16 * k)) & 0xFFFF);
}

// Whether two quadruples (cells in any order; -1 = none) are the same set.
bool same_quadruple(const std::int32_t* p, const std::int32_t* q) {
  if (p[0] < 0 || q[0] < 0) return false;
  for (int x = 0; x < 4; ++x)
    if (std::find(q, q + 4, p[x]) == q + 4) return false;
  return true;
}

// The second witness of a scanned node: of the two inherited ones (`in`, 8 cells: the
// images of the parent's two), the one with the larger quadruple distance that is not the
// worst quadruple the scan found (`worst`); kept[0] = -1 when there is none.
void second_witness(const Automaton& A, const std::int32_t* in, const std::int32_t* worst, std::int32_t* kept) {
  std::uint32_t best = 0;
  kept[0] = -1;
  for (int x = 0; x < 2; ++x) {
    const std::int32_t* q = in + 4 * x;
    if (q[0] < 0 || same_quadruple(q, worst)) continue;
    const std::uint32_t v = A.q4(q[0], q[1], q[2], q[3]);
    if (kept[0] < 0 || v > best) {
      best = v;
      std::copy(q, q + 4, kept);
    }
  }
}

// A node's full scan: lower_bound (stopping at `enough`, the level that cuts the node)
// from the triple floor and the known bound, seeded by the first of the two inherited
// witnesses `win` (8 cells), and the node's new witness pair (worst, second_witness).
struct Scan {
  bool done = false;
  std::uint32_t h = 0, t = 0;
  std::int32_t worst[4] = {-1, -1, -1, -1};
  std::int32_t kept[4] = {-1, -1, -1, -1};
};
Scan full_scan(const Automaton& A, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
               std::uint32_t triple_floor, std::uint32_t known, const std::int32_t* win, std::uint32_t enough) {
  Scan sc;
  sc.done = true;
  sc.h = lower_bound(A, cells, bits, triple_floor, known, win, 2, sc.worst, &sc.t, enough);
  second_witness(A, win, sc.worst, sc.kept);
  return sc;
}

// The image under letter a of a packed witness, unpacked; out[0] = -1 when there is none
// or two of its cells merged (then it is no longer a quadruple).
void witness_image(const Automaton& A, int a, std::uint64_t packed, std::int32_t* out) {
  out[0] = out[1] = out[2] = out[3] = -1;
  if (packed == ~std::uint64_t{0}) return;
  for (int k = 0; k < 4; ++k) out[k] = A.step(a, static_cast<std::int32_t>((packed >> (16 * k)) & 0xFFFF));
  for (int x = 0; x < 4; ++x)
    for (int y = x + 1; y < 4; ++y)
      if (out[x] == out[y]) out[0] = -1;
}

// A child's per-axis floors (axis_bound): the parent's maxima, minus one on the axis of
// the command a.
constexpr std::size_t max_axes = 3;  // u/d, l/r, f/b

void axis_floors(const Automaton& A, const std::uint8_t* parent, int a, std::uint8_t (&floor)[max_axes]) {
  for (std::size_t x = 0; x < max_axes && x < A.axes.size(); ++x)
    floor[x] = static_cast<std::uint8_t>(parent[x] - ((A.axes[x].cost_mask >> a & 1u) && parent[x] > 0 ? 1 : 0));
}

// Forward beam guided by the search's own bounds: from the start, keep per depth the
// `width` children with the smallest key, until a collected configuration appears. The
// key is the lower bound h (ties: fewer particles) or, with particle_weight w > 0, h + w *
// log2(particles) (ties: smaller h): the bound of a large configuration underestimates
// more, and neither ranking wins everywhere (random polyominoes: the second finds the
// optimum of 150/1 and 150/3, the first a shorter plan of 200/2). Used for the upper
// bound once the quadruple table exists: the exact bounds steer it far better than the
// backward beam's set sizes, and on the hard instances the last A* bucket (f = the
// optimum) is mostly spent looking for a plan of that length when the incumbent is one
// command longer. Returns the letters of a plan shorter than `below`, or nothing.
std::optional<std::vector<int>> forward_beam(const Automaton& A, const std::uint64_t* start, std::size_t width,
                                             double particle_weight, std::uint64_t below, const Deadline& clock,
                                             double seconds) {
  const std::size_t W = A.words, nb = A.axes.size();
  struct Node {
    std::uint32_t parent;
    int letter;
    std::uint32_t h, t;
    std::size_t particles;
    std::uint64_t witness;
  };
  std::vector<std::vector<Node>> levels(1);
  std::vector<std::vector<std::uint64_t>> configs(1, std::vector<std::uint64_t>(start, start + W));
  std::vector<std::vector<std::uint8_t>> axes(1, std::vector<std::uint8_t>(nb));
  std::vector<std::int32_t> cells;
  auto cells_of = [&](const std::uint64_t* w) {
    cells.clear();
    for_each_bit(w, W, [&](std::int32_t c) { cells.push_back(c); });
  };
  cells_of(start);
  std::int32_t w0[4] = {-1, -1, -1, -1};
  std::uint32_t t0 = 0;
  const std::uint32_t h0 = std::max(lower_bound(A, cells, start, 0, 0, nullptr, 0, w0, &t0),
                                    nb ? axis_bound(A, cells, start, nullptr, axes[0].data()) : 0u);
  levels[0].push_back({0, -1, h0, t0, cells.size(), pack_witness(w0)});
  std::vector<std::uint64_t> child(W);
  for (std::uint64_t depth = 0; depth + 1 < below; ++depth) {
    if (seconds > 0 && clock.elapsed() > seconds) return std::nullopt;
    const auto& cur = levels[depth];
    const auto& cur_cfg = configs[depth];
    const auto& cur_ax = axes[depth];
    std::vector<Node> next;
    std::vector<std::uint64_t> next_cfg;
    std::vector<std::uint8_t> next_ax;
    detail::ConfigStore seen(W);  // duplicates within the level
    for (std::uint32_t b = 0; b < cur.size(); ++b) {
      const std::uint64_t* pc = cur_cfg.data() + std::size_t{b} * W;
      for (int a = 0; a < A.letters; ++a) {
        image(A, a, pc, child.data(), W);
        if (std::equal(child.begin(), child.end(), pc)) continue;
        if (is_goal(A, child.data(), W)) {  // walk the parents back
          std::vector<int> out = {a};
          std::uint32_t p = b;
          for (std::uint64_t d = depth; d > 0; --d) {
            out.push_back(levels[d][p].letter);
            p = levels[d][p].parent;
          }
          return std::vector<int>(out.rbegin(), out.rend());
        }
        if (!seen.insert(child.data(), 0, Direction::Up).second) continue;
        cells_of(child.data());
        std::int32_t win[4], wout[4] = {-1, -1, -1, -1};
        witness_image(A, a, cur[b].witness, win);
        std::uint32_t t = 0;
        std::uint32_t h = lower_bound(A, cells, child.data(), cur[b].t > 0 ? cur[b].t - 1 : 0, cur[b].h > 0 ? cur[b].h - 1 : 0,
                                      win, 1, wout, &t);
        if (h == inf16) continue;
        std::uint8_t floor[max_axes], out[max_axes];
        axis_floors(A, cur_ax.data() + std::size_t{b} * nb, a, floor);
        if (nb) h = std::max(h, axis_bound(A, cells, child.data(), floor, out));
        if (depth + 1 + h >= below) continue;
        next.push_back({b, a, h, t, cells.size(), pack_witness(wout)});
        next_cfg.insert(next_cfg.end(), child.begin(), child.end());
        next_ax.insert(next_ax.end(), out, out + nb);
      }
    }
    if (next.empty()) return std::nullopt;
    // Keep the `width` best: smallest bound, then fewest particles.
    std::vector<std::uint32_t> order(next.size());
    for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
    std::vector<double> key(particle_weight > 0 ? next.size() : 0);  // once per node, not per comparison
    for (std::size_t k = 0; k < key.size(); ++k)
      key[k] = next[k].h + particle_weight * std::log2(static_cast<double>(next[k].particles));
    auto better = [&](std::uint32_t x, std::uint32_t y) {
      if (!key.empty() && key[x] != key[y]) return key[x] < key[y];
      return next[x].h != next[y].h ? next[x].h < next[y].h : next[x].particles < next[y].particles;
    };
    if (order.size() > width) {
      std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(width), order.end(), better);
      order.resize(width);
    }
    std::vector<Node> keep;
    std::vector<std::uint64_t> keep_cfg;
    std::vector<std::uint8_t> keep_ax;
    for (auto k : order) {
      keep.push_back(next[k]);
      keep_cfg.insert(keep_cfg.end(), next_cfg.begin() + static_cast<std::ptrdiff_t>(std::size_t{k} * W),
                      next_cfg.begin() + static_cast<std::ptrdiff_t>(std::size_t{k} * W + W));
      keep_ax.insert(keep_ax.end(), next_ax.begin() + static_cast<std::ptrdiff_t>(std::size_t{k} * nb),
                     next_ax.begin() + static_cast<std::ptrdiff_t>(std::size_t{k} * nb + nb));
    }
    levels.push_back(std::move(keep));
    configs.push_back(std::move(keep_cfg));
    axes.push_back(std::move(keep_ax));
  }
  return std::nullopt;
}

// Whether `plan` collects the swarm from `start` (into `cell` when one is asked for),
// replayed with the engine: a plan from elsewhere is checked before it is trusted.
bool collects(const Engine& engine, const Bitset& start, const Plan& plan, std::optional<std::int32_t> cell) {
  Bitset check = start;
  engine.apply(check, plan);
  if (!engine.collected(check)) return false;
  return !cell || check.count() == 0 || (check.count() == 1 && check.test(static_cast<std::size_t>(*cell)));
}

PlanResult search_small(const Engine& engine, const Bitset& start, const Limits& limits,
                        const ExactOptions& options, Deadline& clock) {
  PlanResult r;
  r.algorithm = "exact";
  r.strategy = "astar-pairs";
  const World& world = engine.world();
  const std::uint64_t memory_limit = limits.max_memory_mb * 1024 * 1024;
  Automaton A = build_automaton(engine);
  const std::size_t words = A.words;
  // What the tables may still take (0 = no limit; at least one byte when the limit is spent).
  auto budget_left = [&]() -> std::uint64_t {
    return memory_limit ? std::max<std::uint64_t>(1, memory_limit - std::min(memory_limit, A.memory_bytes())) : 0;
  };
  A.all.cost_mask = (1u << A.letters) - 1;
  build_pairs(A, A.all, budget_left());
  if (options.cell) {
    const std::int32_t dc = world.dense(*options.cell);
    if (dc == no_cell) {
      r.status = Status::Infeasible;
      r.note = "the asked cell is not free";
      return r;
    }
    set_target(A, dc);
  }
  build_triples(A, A.all, budget_left(), clock, limits.max_seconds > 0 ? limits.max_seconds / 4 : 0);
  if (options.axis_bounds) build_axes(A, memory_limit);
  const std::size_t nb = A.axes.size();
  auto name_strategy = [&]() {
    if (!A.all.has_pairs) r.strategy = "astar-no-pair-table";
    else if (A.has_quads) r.strategy = "astar-quadruples";
    else if (A.all.has_triples) r.strategy = "astar-triples";
    else r.strategy = "astar-pairs";
    if (nb) r.strategy += "+axes";
  };
  std::uint64_t peak = 0;  // the most bytes held at once (a dropped quadruple build included)
  if (options.quadruples && options.quadruples_after && *options.quadruples_after == 0) {
    build_quadruple_bounds(
        A, [&] { return memory_limit ? (memory_limit - std::min(memory_limit, A.memory_bytes())) / 2 : 0; }, clock,
        limits.max_seconds > 0 ? limits.max_seconds / 2 : 0, peak, options.fourth_cells);
  }
  name_strategy();
  peak = std::max(peak, A.memory_bytes());

  // Start configuration over dense indices.
  std::vector<std::uint64_t> s(words, 0);
  std::vector<std::int32_t> cells;
  start.for_each([&](std::size_t g) {
    const std::int32_t c = world.dense(static_cast<std::int32_t>(g));
    if (c != no_cell) s[static_cast<std::size_t>(c) >> 6] |= std::uint64_t{1} << (c & 63);
  });
  for_each_bit(s.data(), words, [&](std::int32_t c) { cells.push_back(c); });
  const std::vector<std::int32_t> cells0 = cells;
  auto letters_to_plan = [&](const std::vector<int>& ls) {
    Plan p;
    p.reserve(ls.size());
    for (int a : ls) p.push_back(A.dirs[static_cast<std::size_t>(a)]);
    return p;
  };
  std::string bounds;  // the upper bounds computed, for the note
  auto finish = [&](Status st, const std::string& remark) {
    r.note = bounds.empty() ? "" : "upper bounds: " + bounds;
    r.peak_memory_mb = mib(peak);
    return finished(r, st, remark, clock.elapsed());
  };
  if (is_goal(A, s.data(), words)) {
    r.has_plan = true;
    r.optimal = true;
    return finish(Status::Found, "start is already collected");
  }
  std::int32_t w0[4] = {-1, -1, -1, -1};
  std::vector<std::uint8_t> b0(nb);
  const std::uint32_t hl0 = nb ? axis_bound(A, cells, s.data(), nullptr, b0.data()) : 0;
  std::uint32_t t0 = 0;
  std::uint32_t h0 = lower_bound(A, cells, s.data(), 0, 0, nullptr, 0, w0, &t0);
  if (h0 != inf16) h0 = std::max(h0, hl0);
  if (h0 == inf16) return finish(Status::Infeasible, "two particles can never be merged (pair graph)");
  r.lower_bound = h0;

  // Upper bound: the caller's incumbent (checked) or a greedy plan.
  std::uint64_t best_len = no_bound;
  std::string note;
  if (options.incumbent) {
    if (collects(engine, start, *options.incumbent, options.cell)) {
      r.plan = *options.incumbent;
      r.has_plan = true;
      best_len = r.plan.size();
    } else {
      note = "incumbent ignored: it does not collect; ";
    }
  }
  if (options.greedy_incumbent && A.all.has_pairs) {
    // Until the overall deadline (absolute on `clock`): the tables may have used time.
    auto g = greedy_letters(A, s.data(), words, clock, limits.max_seconds);
    if (g) bounds += std::string(bounds.empty() ? "" : ", ") + "greedy " + std::to_string(g->size());
    if (g && g->size() < best_len) {
      r.plan = letters_to_plan(*g);
      r.has_plan = true;
      best_len = g->size();
    }
  }
  if (options.greedy_incumbent && options.beam_width > 0) {
    // The backward beam is near-optimal on these worlds (within a few commands) and far
    // cheaper than the search; a tight upper bound keeps nodes with f >= ub out of the
    // open list and, when it is optimal, ends the search as soon as the lower bound
    // reaches it. A tenth of the time left at most.
    Limits bl;
    bl.max_memory_mb = limits.max_memory_mb;
    bl.max_seconds = limits.max_seconds > 0 ? std::max(0.01, (limits.max_seconds - clock.elapsed()) / 10) : 0;
    BeamOptions bo;
    bo.width = options.beam_width;
    bo.cell = options.cell;
    const PlanResult b = beam_collect_shortened(engine, start, bl, bo);
    if (b.has_plan) bounds += std::string(bounds.empty() ? "" : ", ") + "backward beam " + std::to_string(b.plan.size());
    if (b.has_plan && b.plan.size() < best_len) {
      if (collects(engine, start, b.plan, options.cell)) {
        r.plan = b.plan;
        r.has_plan = true;
        best_len = r.plan.size();
      }
    }
  }
  // The search looks for plans shorter than `ub` (also capped by the horizon).
  std::uint64_t ub = best_len;
  if (limits.max_horizon && ub > limits.max_horizon + std::uint64_t{1}) ub = limits.max_horizon + std::uint64_t{1};
  if (ub > inf16 - 1) ub = inf16 - 1;  // depths are stored in 16 bits
  // Whether a node was cut only because of the horizon / 16-bit cap (then an exhausted
  // open list proves nothing about longer plans).
  bool cut_by_cap = false;
  if (h0 >= ub) {
    if (best_len != no_bound && h0 >= best_len) {
      r.optimal = true;
      r.lower_bound = best_len;
      return finish(Status::Found, note + "upper bound meets the lower bound of the start");
    }
    return finish(Status::LimitReached, note + "no plan within the horizon");
  }

  detail::ConfigStore store(words);
  std::vector<std::uint16_t> gval;
  std::vector<std::uint16_t> hval;  // the node's lower bound (kept for re-opened nodes)
  std::vector<std::uint8_t> bval;   // the node's axis maxima (nb per node)
  // Lazy bounds: a new node is pushed with its cheap bound (the parent's minus one, the
  // axis bound); the merge-distance scan runs when it is popped (pending = 1), from the
  // path bound kval, and the node is pushed again if its f grew. Most generated nodes are
  // never popped before the search ends, so most scans are saved.
  std::vector<std::uint16_t> kval;
  std::vector<std::uint16_t> tval;  // triple maximum (pending: its floor, the parent's minus one)
  std::vector<std::uint8_t> pending;
  // Two witness quadruples per node (4 x 16 bits each; all ones = none), carried to its
  // children: the worst one its scan found and the better inherited one (full_scan;
  // before its scan, a node holds the images of its parent's two).
  std::vector<std::uint64_t> wit;
  std::vector<std::vector<std::uint32_t>> open;  // buckets by f; LIFO inside
  std::uint64_t open_entries = 0;
  auto push = [&](std::uint32_t id, std::uint64_t f) {
    if (open.size() <= f) open.resize(f + 1);
    open[f].push_back(id);
    ++open_entries;
  };
  // Phases: A* with the triple (and axis) bounds first; when it has not finished after
  // max(10,000, C(n,4)/2,000) nodes, build the quadruple table and restart with it. The
  // table costs ~140 ns of CPU per quadruple (2.8 s for 150 cells; on two threads about
  // half of that in wall time), a node of the first phase 5-10 us, so the first phase
  // costs a few percent of the build, and instances that finish within it (many 100-cell
  // ones, some 150-cell ones) never pay for the table. On random 150-cell polyominoes the
  // quadruples cut the nodes of the harder instances 5-25 times.
  std::uint64_t phase_budget = 0, phase_nodes = 0;
  if (options.quadruples && A.all.has_triples && !A.has_quads && A.n >= 4) {
    const auto n = static_cast<std::uint64_t>(A.n);
    const std::uint64_t quads = n * (n - 1) * (n - 2) * (n - 3) / 24;
    if (quads <= max_quadruples)
      phase_budget = options.quadruples_after ? *options.quadruples_after : std::max<std::uint64_t>(10'000, quads / 2000);
  }
  auto init_search = [&](std::uint32_t h_root, const std::int32_t* w_root) {
    store = detail::ConfigStore(words);
    gval.clear();
    hval.clear();
    bval.clear();
    kval.clear();
    tval.clear();
    pending.clear();
    wit.clear();
    open.clear();
    open_entries = 0;
    store.insert(s.data(), detail::ConfigStore::no_node, Direction::Up);
    gval.push_back(0);
    hval.push_back(static_cast<std::uint16_t>(h_root));
    bval.insert(bval.end(), b0.begin(), b0.end());
    kval.push_back(static_cast<std::uint16_t>(h_root));
    tval.push_back(static_cast<std::uint16_t>(t0));
    pending.push_back(0);
    if (A.has_quads) wit.insert(wit.end(), {pack_witness(w_root), ~std::uint64_t{0}});
    push(0, h_root);
  };
  init_search(h0, w0);
  std::uint64_t fmin = h0;
  std::uint32_t goal_parent = detail::ConfigStore::no_node;
  int goal_letter = -1;
  auto memory_now = [&]() {
    std::uint64_t b = A.memory_bytes() + store.memory_bytes() + gval.capacity() * 2 + hval.capacity() * 2 +
                      bval.capacity() + kval.capacity() * 2 + tval.capacity() * 2 + pending.capacity() + wit.capacity() * 8 + open_entries * 4 +
                      open.capacity() * sizeof(std::vector<std::uint32_t>);
    return b;
  };
  auto best_plan_into_result = [&]() {
    if (goal_parent != detail::ConfigStore::no_node) {
      r.plan = store.path(goal_parent);
      r.plan.push_back(A.dirs[static_cast<std::size_t>(goal_letter)]);
      r.has_plan = true;
      goal_parent = detail::ConfigStore::no_node;
    }
  };
  // The forward beams' plans as tighter upper bounds (see forward_beam: both rankings),
  // with the quadruple table in force; together at most a tenth of the time left.
  auto run_forward_beam = [&]() {
    if (!options.greedy_incumbent || options.forward_beam_width == 0 || !A.has_quads) return;
    const double left = limits.max_seconds > 0 ? limits.max_seconds - clock.elapsed() : 0;
    if (limits.max_seconds > 0 && left <= 0) return;
    std::string found;
    const std::uint64_t below = best_len;  // each beam on its own (a tighter cut changes what a beam keeps)
    for (const double weight : {0.0, 3.0}) {
      auto f = forward_beam(A, s.data(), options.forward_beam_width, weight, below, clock,
                            limits.max_seconds > 0 ? clock.elapsed() + left / 20 : 0);
      found += std::string(found.empty() ? "" : "/") + (f ? std::to_string(f->size()) : std::string("none"));
      if (f && f->size() < best_len) {
        r.plan = letters_to_plan(*f);
        r.has_plan = true;
        best_len = f->size();
        goal_parent = detail::ConfigStore::no_node;
        if (best_len < ub) ub = best_len;
      }
    }
    bounds += std::string(bounds.empty() ? "" : ", ") + "forward beams " + found;
  };
  if (A.has_quads) run_forward_beam();

  // Nodes are taken off the top of the smallest bucket in batches; the two costly steps,
  // the full bound of popped nodes and the children's images with their axis bounds,
  // run on all lanes (threads) and the rest (store, open list, limits) on this thread,
  // in a fixed order, so results and node counts do not depend on the thread count.
  // Children are pushed so that the first node of a batch has its children on top: the
  // search stays depth-first inside a bucket (plans of length f are found at once).
  // Small searches (most of them) go one node at a time on this thread: batches change
  // the order inside a bucket, and a thread costs more than such a search.
  const unsigned lanes_wanted =
      std::min(options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency()), 8u);
  auto lanes = std::make_unique<Lanes>(1u);
  std::size_t batch = 1;
  std::vector<std::vector<std::int32_t>> lane_cells(lanes_wanted);
  std::vector<std::uint32_t> popped, work;
  std::vector<Scan> bound_of;
  struct Expand {
    std::uint32_t id, g, hp, t;
    std::uint64_t pw[2];
  };
  std::vector<std::uint32_t> kid_t;  // a scanned child's triple maximum (inf16: not scanned)
  std::vector<Expand> expand;
  // Per child (expand index * letters + letter): its configuration, kind, cheap bound,
  // axis maxima and witness images.
  enum : std::uint8_t { kid_cut, kid_dead, kid_goal, kid_new, kid_stored };
  std::vector<std::uint64_t> kid_bits;
  std::vector<std::uint8_t> kid_kind, kid_axes;
  std::vector<std::uint32_t> kid_hl;
  std::vector<std::size_t> kid_hash;
  std::vector<std::uint32_t> to_store;  // the children to insert, in insertion order
  std::vector<std::int32_t> kid_win;
  const auto letters = static_cast<std::size_t>(A.letters);
  while (true) {
    while (fmin < open.size() && open[fmin].empty()) ++fmin;
    if (fmin >= ub || fmin >= open.size()) {
      // Every open node has f >= ub (or the open list is empty).
      best_plan_into_result();
      if (best_len != no_bound && best_len <= ub) {
        r.optimal = true;
        r.lower_bound = best_len;
        return finish(Status::Found, note + "optimal (A* lower bound met the best plan)");
      }
      if (best_len == no_bound && !cut_by_cap)
        return finish(Status::Infeasible, note + "reachable configurations exhausted, none collected");
      r.lower_bound = std::max<std::uint64_t>(r.lower_bound, ub);
      return finish(Status::LimitReached, note + "no plan within the horizon");
    }
    r.lower_bound = std::max<std::uint64_t>(r.lower_bound, fmin);
    if (batch == 1 && r.nodes_expanded >= options.parallel_after) {
      batch = std::max<std::size_t>(1, options.batch);
      if (lanes_wanted > 1) lanes = std::make_unique<Lanes>(lanes_wanted);
    }
    // A batch from the top of the bucket, topmost first.
    {
      auto& top = open[fmin];
      const std::size_t k = std::min(batch, top.size());
      popped.assign(top.rbegin(), top.rbegin() + static_cast<std::ptrdiff_t>(k));
      top.resize(top.size() - k);
      open_entries -= k;
    }
    // Full bounds of the popped nodes that still have only their cheap bound (a node
    // popped twice in one batch is scanned once). wit holds the images of the parent's
    // two witness quadruples.
    work.clear();
    for (std::size_t k = 0; k < popped.size(); ++k)
      if (pending[popped[k]]) {
        pending[popped[k]] = 0;
        work.push_back(static_cast<std::uint32_t>(k));
      }
    bound_of.assign(popped.size(), Scan{});
    const std::uint64_t ub_batch = ub;
    lanes->run(work.size(), [&](std::size_t w, unsigned lane) {
      const std::uint32_t id = popped[work[w]];
      auto& cs = lane_cells[lane];
      cs.clear();
      for_each_bit(store.config(id), words, [&](std::int32_t c) { cs.push_back(c); });
      std::int32_t win[8];  // the two inherited witnesses
      for (int x = 0; x < 2; ++x) unpack_witness(A.has_quads ? wit[2 * std::size_t{id} + x] : ~std::uint64_t{0}, win + 4 * x);
      // A node whose bound reaches ub - g is cut: the scans stop there.
      const std::uint64_t g = gval[id];
      const auto enough = static_cast<std::uint32_t>(std::min<std::uint64_t>(inf16, ub_batch > g ? ub_batch - g : 0));
      bound_of[work[w]] = full_scan(A, cs, store.config(id), tval[id], kval[id], win, enough);
    });
    // In batch order: raised bounds go back to the open list, the rest is expanded.
    expand.clear();
    bool restarted = false;
    for (std::size_t k = 0; k < popped.size(); ++k) {
      const std::uint32_t id = popped[k];
      const std::uint32_t g = gval[id];
      if (bound_of[k].done) {
        const Scan& b = bound_of[k];
        tval[id] = static_cast<std::uint16_t>(std::min<std::uint32_t>(b.t, inf16 - 1));
        if (A.has_quads) {
          wit[2 * std::size_t{id}] = pack_witness(b.worst);
          wit[2 * std::size_t{id} + 1] = pack_witness(b.kept);
        }
        if (b.h == inf16) continue;  // some pair or triple never merges: a dead end
        const std::uint32_t hf = std::max<std::uint32_t>(b.h, hval[id]);
        hval[id] = static_cast<std::uint16_t>(hf);
        if (g + hf >= ub) {
          if (best_len == no_bound) cut_by_cap = true;
          pending[id] = 1;  // the scan may have stopped early: again if a shorter path re-opens it
          continue;
        }
        if (g + hf > fmin) {
          push(id, g + hf);
          continue;
        }
      }
      if (phase_budget && ++phase_nodes > phase_budget) {
        phase_budget = 0;
        // The build may use the rest of the time limit (the deadline is absolute).
        {
          std::uint64_t held = 0;  // the build's bytes on top of the search's
          const std::uint64_t before = memory_now() - A.memory_bytes();
          // The lists before the forward beams: with their bounds the beams find better
          // plans (200/3: 47 instead of 48, and the search 868 k nodes instead of 5.0 M).
          build_quadruple_bounds(
              A, [&] { return memory_limit ? (memory_limit - std::min(memory_limit, memory_now())) / 2 : 0; }, clock,
              limits.max_seconds, held, options.fourth_cells);
          peak = std::max({peak, before + held, memory_now()});
        }
        if (A.has_quads) {
          name_strategy();
          r.strategy += " (after " + std::to_string(r.nodes_expanded) + " nodes with triples)";
          std::int32_t w1[4] = {-1, -1, -1, -1};
          const std::uint32_t h1 = std::max<std::uint32_t>(
              std::max(lower_bound(A, cells0, s.data(), 0, 0, nullptr, 0, w1, &t0), hl0), static_cast<std::uint32_t>(r.lower_bound));
          best_plan_into_result();
          cut_by_cap = false;  // a fresh, complete search starts
          restarted = true;
          if (h1 >= ub) {  // the loop head concludes
            open.clear();
            if (best_len == no_bound) cut_by_cap = true;
            break;
          }
          run_forward_beam();
          init_search(h1, w1);
          fmin = h1;
          peak = std::max(peak, A.memory_bytes());
          break;
        }
      }
      ++r.nodes_expanded;
      if (limits.max_nodes && r.nodes_expanded > limits.max_nodes) {
        best_plan_into_result();
        return finish(Status::LimitReached, note + "node limit reached");
      }
      if ((r.nodes_expanded & 255) == 0) {
        if (clock.expired()) {
          best_plan_into_result();
          return finish(Status::LimitReached, note + "time limit reached");
        }
        if (options.progress)
          options.progress->update(r.nodes_expanded, g, fmin,
                                   best_len == no_bound ? std::nullopt : std::optional<std::uint64_t>(best_len));
      }
      // A node re-pushed after a shorter path was found may be expanded twice; harmless.
      expand.push_back({id, g, hval[id], tval[id],
                        {A.has_quads ? wit[2 * std::size_t{id}] : ~std::uint64_t{0},
                         A.has_quads ? wit[2 * std::size_t{id} + 1] : ~std::uint64_t{0}}});
    }
    if (restarted) continue;
    // The children: images (one table lookup per particle), their cheap bounds and, for
    // those not cut, the store lookup and (current bucket) the full scan (read-only work:
    // results go to the kid_ slots).
    const std::size_t kids = expand.size() * letters;
    kid_bits.assign(kids * words, 0);
    kid_kind.assign(kids, kid_cut);
    kid_hl.assign(kids, 0);
    kid_hash.resize(kids);
    kid_axes.assign(kids * max_axes, 0);
    kid_win.assign(kids * 8, -1);
    const std::uint64_t ub_now = ub, f_now = fmin;
    kid_t.assign(kids, inf16);
    lanes->run(kids, [&](std::size_t k, unsigned lane) {
      const Expand& e = expand[k / letters];
      const int a = static_cast<int>(k % letters);
      std::uint64_t* child = kid_bits.data() + k * words;
      auto& cs = lane_cells[lane];
      cs.clear();
      image(A, a, store.config(e.id), child, words);
      if (is_goal(A, child, words)) {
        kid_kind[k] = kid_goal;
        return;
      }
      const std::uint64_t gc = std::uint64_t{e.g} + 1;
      if (gc + 1 >= ub_now) return;  // a non-goal child needs one more command
      // Cheap bounds first: the parent's minus one, the images of its witness quadruples,
      // the axis bound. A child they cut is never stored.
      std::uint32_t h = e.hp > 0 ? e.hp - 1 : 0;
      for (int x = 0; x < 2; ++x) {
        std::int32_t* win = kid_win.data() + k * 8 + 4 * x;
        witness_image(A, a, e.pw[x], win);
        if (win[0] < 0) continue;
        const std::uint32_t v = A.q4(win[0], win[1], win[2], win[3]);
        if (v >= (A.quad_saturated ? 256u : 255u)) {  // never merges: a dead end
          kid_kind[k] = kid_dead;
          return;
        }
        h = std::max(h, v);
      }
      if (gc + h >= ub_now) return;
      if (nb) {
        for_each_bit(child, words, [&](std::int32_t c) { cs.push_back(c); });
        std::uint8_t floor[max_axes];
        axis_floors(A, bval.data() + static_cast<std::size_t>(e.id) * nb, a, floor);
        h = std::max(h, axis_bound(A, cs, child, floor, kid_axes.data() + k * max_axes));
      }
      kid_hl[k] = h;
      if (gc + h >= ub_now) return;
      kid_hash[k] = store.hash(child);
      kid_kind[k] = store.find(child, kid_hash[k]) != detail::ConfigStore::no_node ? kid_stored : kid_new;
      // A new child that enters the current bucket would be popped next: its full scan
      // now, on this lane (one it cuts is never stored). Children of higher buckets keep
      // the lazy scan: many of them are never popped.
      if (kid_kind[k] != kid_new || gc + h != f_now) return;
      if (!nb) for_each_bit(child, words, [&](std::int32_t c) { cs.push_back(c); });
      std::int32_t* win = kid_win.data() + k * 8;
      const Scan sc = full_scan(A, cs, child, e.t > 0 ? e.t - 1 : 0, e.hp > 0 ? e.hp - 1 : 0, win,
                                static_cast<std::uint32_t>(std::min<std::uint64_t>(inf16, ub_now - gc)));
      if (sc.h == inf16) {
        kid_kind[k] = kid_dead;
        return;
      }
      std::copy(sc.worst, sc.worst + 4, win);
      std::copy(sc.kept, sc.kept + 4, win + 4);
      kid_t[k] = std::min<std::uint32_t>(sc.t, inf16 - 1);
      kid_hl[k] = h = std::max(h, sc.h);
      if (gc + h >= ub_now) kid_kind[k] = kid_cut;
    });
    // Store and open list, last node of the batch first. The store's buckets of the next
    // few children are fetched ahead (they are cache misses, one after the other here).
    to_store.clear();
    for (std::size_t x = expand.size(); x-- > 0;)
      for (std::size_t a = 0; a < letters; ++a)
        if (kid_kind[x * letters + a] == kid_new || kid_kind[x * letters + a] == kid_stored) to_store.push_back(x * letters + a);
    constexpr std::size_t fetch_ahead = 8;
    std::size_t fetched = 0;
    for (; fetched < std::min(fetch_ahead, to_store.size()); ++fetched) store.prefetch(kid_hash[to_store[fetched]]);
    for (std::size_t x = expand.size(); x-- > 0;) {
      const Expand& e = expand[x];
      for (std::size_t a = 0; a < letters; ++a) {
        const std::size_t k = x * letters + a;
        const std::uint64_t* child = kid_bits.data() + k * words;
        const std::uint64_t gc = std::uint64_t{e.g} + 1;
        if (kid_kind[k] == kid_goal) {
          if (gc < best_len) {
            best_len = gc;
            goal_parent = e.id;
            goal_letter = static_cast<int>(a);
            if (gc < ub) ub = gc;
          }
          continue;
        }
        if (kid_kind[k] == kid_dead) continue;
        if (kid_kind[k] == kid_cut || gc + 1 >= ub) {  // by its bound, or it needs one more command
          if (best_len == no_bound) cut_by_cap = true;
          continue;
        }
        if (memory_limit) {
          const std::uint64_t need = memory_now() + store.next_growth_bytes() + 64;
          if (need > memory_limit) {
            best_plan_into_result();
            return finish(Status::LimitReached, note + "memory limit reached");
          }
        }
        if (fetched < to_store.size()) store.prefetch(kid_hash[to_store[fetched++]]);
        auto [cid, inserted] = store.insert(child, kid_hash[k], e.id, A.dirs[a]);
        std::uint32_t h;
        if (!inserted) {
          if (gval[cid] <= gc) continue;
          store.set_parent(cid, e.id, A.dirs[a]);
          gval[cid] = static_cast<std::uint16_t>(gc);
          h = hval[cid];
        } else {  // a new configuration: kid_new (one found in the store before stays there)
          gval.push_back(static_cast<std::uint16_t>(gc));
          // One command lowers the true distance by at most one: hp - 1 is a valid start.
          const std::uint32_t known = e.hp > 0 ? e.hp - 1 : 0;
          if (nb) bval.insert(bval.end(), kid_axes.data() + k * max_axes, kid_axes.data() + k * max_axes + nb);
          // The scan (when popped) starts from the path bound, not from the axis bound:
          // the worst triple it finds seeds the quadruple bound.
          h = kid_hl[k];
          hval.push_back(static_cast<std::uint16_t>(h));
          kval.push_back(static_cast<std::uint16_t>(known));
          const bool scanned_now = kid_t[k] != inf16;
          tval.push_back(static_cast<std::uint16_t>(scanned_now ? kid_t[k] : tval[e.id] > 0 ? tval[e.id] - 1 : 0));
          pending.push_back(scanned_now ? 0 : 1);
          if (A.has_quads)
            wit.insert(wit.end(), {pack_witness(kid_win.data() + k * 8), pack_witness(kid_win.data() + k * 8 + 4)});
        }
        if (h == inf16) continue;  // some pair or triple never merges: a dead end
        if (gc + h >= ub) {
          if (best_len == no_bound) cut_by_cap = true;
          continue;
        }
        push(cid, std::max<std::uint64_t>(gc + h, fmin));
      }
      peak = std::max(peak, memory_now());
      if (store.size() >= detail::ConfigStore::max_nodes() - 8) {
        best_plan_into_result();
        return finish(Status::LimitReached, note + "node store full");
      }
    }
  }
}

PlanResult search_large(const Engine& engine, const Bitset& start, const Limits& limits,
                        const ExactOptions& options, Deadline& clock) {
  PlanResult r;
  r.algorithm = "exact";
  r.strategy = "bfs-large";
  const std::uint64_t memory_limit = limits.max_memory_mb * 1024 * 1024;
  std::uint64_t best_len = no_bound;
  std::string note;
  if (options.incumbent) {
    if (collects(engine, start, *options.incumbent, std::nullopt)) {
      r.plan = *options.incumbent;
      r.has_plan = true;
      best_len = r.plan.size();
    } else {
      note = "incumbent ignored: it does not collect; ";
    }
  }
  auto finish = [&](Status st, const std::string& remark, std::uint64_t mem) {
    r.peak_memory_mb = mib(mem);
    return finished(r, st, note + remark, clock.elapsed());
  };
  if (engine.collected(start)) {
    r.plan.clear();
    r.has_plan = true;
    r.optimal = true;
    return finish(Status::Found, "start is already collected", 0);
  }
  const auto dirs = engine.world().directions();
  detail::ConfigStore store(start.word_count() ? start.word_count() : 1);
  store.insert(start.words(), detail::ConfigStore::no_node, Direction::Up);
  std::uint32_t p = 0, depth = 0, layer_end = 1;
  Bitset cur(start.size());
  while (true) {
    if (p == store.size()) {
      if (best_len != no_bound) {
        r.optimal = true;
        r.lower_bound = best_len;
        return finish(Status::Found, "optimal (incumbent; reachable set exhausted)", store.memory_bytes());
      }
      return finish(Status::Infeasible, "reachable configurations exhausted, none collected", store.memory_bytes());
    }
    if (p == layer_end) {
      ++depth;
      layer_end = store.size();
    }
    // Every configuration of depth < depth + 1 has been generated and is not collected.
    r.lower_bound = std::max<std::uint64_t>(r.lower_bound, depth + std::uint64_t{1});
    if (depth + std::uint64_t{1} >= best_len) {
      r.optimal = true;
      r.lower_bound = best_len;
      return finish(Status::Found, "optimal (the incumbent meets the breadth-first bound)", store.memory_bytes());
    }
    if (limits.max_horizon && depth + std::uint64_t{1} > limits.max_horizon)
      return finish(Status::LimitReached, "no plan within the horizon", store.memory_bytes());
    std::copy(store.config(p), store.config(p) + store.words(), cur.words());
    ++r.nodes_expanded;
    if (limits.max_nodes && r.nodes_expanded > limits.max_nodes)
      return finish(Status::LimitReached, "node limit reached", store.memory_bytes());
    if ((r.nodes_expanded & 255) == 0 && clock.expired())
      return finish(Status::LimitReached, "time limit reached", store.memory_bytes());
    if (options.progress && (r.nodes_expanded & 255) == 0) options.progress->update(r.nodes_expanded, depth);
    for (auto d : dirs) {
      Bitset next = cur;
      engine.apply(next, d);
      if (next == cur) continue;
      if (memory_limit && store.memory_bytes() + store.next_growth_bytes() > memory_limit)
        return finish(Status::LimitReached, "memory limit reached", store.memory_bytes());
      auto [id, inserted] = store.insert(next.words(), p, d);
      if (!inserted) continue;
      if (engine.collected(next)) {
        // Breadth-first: the first collected configuration generated is a shortest plan.
        r.plan = store.path(id);
        r.has_plan = true;
        r.optimal = true;
        r.lower_bound = r.plan.size();
        return finish(Status::Found, "optimal (breadth-first)", store.memory_bytes());
      }
    }
    ++p;
  }
}

}  // namespace

long detail::fourth_list_errors(const Engine& engine, int fourth_cells) {
  if (engine.model().size != ParticleSize::Small) return -1;
  Automaton A = build_automaton(engine);
  A.all.cost_mask = (1u << A.letters) - 1;
  build_pairs(A, A.all, 0);
  const Deadline clock(0);
  build_triples(A, A.all, 0, clock, 0);
  std::uint64_t held = 0;
  build_quadruple_bounds(A, [] { return std::uint64_t{0}; }, clock, 0, held, fourth_cells);
  if (A.fourths.empty()) return -1;
  long errors = 0;
  for (std::int32_t c = 2; c < A.n; ++c)
    for (std::int32_t b = 1; b < c; ++b)
      for (std::int32_t a = 0; a < b; ++a) {
        const auto& f = A.fourths[tri3(static_cast<std::uint64_t>(c)) + tri2(static_cast<std::uint64_t>(b)) +
                                  static_cast<std::size_t>(a)];
        const int want = std::min(std::min(fourth_cells, Automaton::Fourths::size), A.n - 3);
        if (f.count != want) ++errors;
        std::vector<bool> listed(static_cast<std::size_t>(A.n), false);
        for (int e = 0; e < f.count; ++e) {
          const std::int32_t x = f.cell[e];
          if (x == a || x == b || x == c || x >= A.n || listed[static_cast<std::size_t>(x)]) {
            ++errors;
            continue;
          }
          listed[static_cast<std::size_t>(x)] = true;
          if (f.value[e] != A.q4(a, b, c, x)) ++errors;
          if (e > 0 && (f.value[e] > f.value[e - 1] || (f.value[e] == f.value[e - 1] && x > f.cell[e - 1]))) ++errors;
        }
        // No unlisted cell beats the list, nor ties with its last value from a larger cell.
        const std::uint32_t last = f.count ? f.value[f.count - 1] : 0;
        const std::int32_t last_cell = f.count ? f.cell[f.count - 1] : -1;
        for (std::int32_t x = 0; x < A.n; ++x) {
          if (x == a || x == b || x == c || listed[static_cast<std::size_t>(x)]) continue;
          const std::uint32_t v = A.q4(a, b, c, x);
          if (v > last || (v == last && x > last_cell)) ++errors;
        }
      }
  return errors;
}

PlanResult exact_search(const Engine& engine, const Bitset& start, const Limits& limits, const ExactOptions& options) {
  Deadline clock(limits.max_seconds);
  if (engine.model().large()) return search_large(engine, start, limits, options, clock);
  return search_small(engine, start, limits, options, clock);
}

}  // namespace tilt::plan
