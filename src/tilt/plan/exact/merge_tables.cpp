// Pair, triple and axis merge-distance tables (see merge_tables.hpp).
#include <algorithm>

#include "tilt/plan/exact/merge_tables.hpp"

namespace tilt::plan::exact {

// Pair merge distances under T.cost_mask: a 0-1 breadth-first search backward from the
// merged pairs (a plain BFS when every letter costs one). Only when the table and the
// search's lists fit `budget` bytes (0 = no limit: then n <= 9000, the 8,493-cell leaf's
// table and lists take ~0.4 GiB).
void build_pairs(const Automaton& A, MergeTables& T, std::uint64_t budget, const Deadline& clock) {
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
  for (std::uint32_t polled = 0; !level_now.empty() || !level_next.empty();) {
    if ((++polled & 4095) == 0 && clock.expired()) {
      decltype(T.pair)().swap(T.pair);  // unfinished: not a bound
      return;
    }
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

namespace {

using Buckets = std::vector<std::vector<std::uint64_t>>;
std::uint64_t pack3(std::uint64_t i, std::uint64_t j, std::uint64_t k) { return i | (j << 21) | (k << 42); }

// The seeds: every triple one command maps onto a pair or a cell, by its distance; false
// when build_over first.
bool seed_triples(const Automaton& A, MergeTables& T, Buckets& bucket, const Deadline& clock, double seconds) {
  for (std::int32_t k = 2; k < A.n; ++k) {
    if (build_over(clock, seconds)) return false;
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
        bucket[best].push_back(pack3(i, j, k));
      }
  }
  return true;
}

// The bucketed backward search from the seeds; false when build_over first.
bool spread_triples(const Automaton& A, MergeTables& T, Buckets& bucket, const Deadline& clock, double seconds) {
  const auto n = static_cast<std::uint64_t>(A.n);
  for (std::uint32_t d = 0; d < 254; ++d) {
    for (std::size_t e = 0; e < bucket[d].size(); ++e) {  // zero-cost steps append to bucket[d]
      if ((e & 1023) == 0 && build_over(clock, seconds)) return false;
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
              bucket[nd].push_back(pack3(u, v, w));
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
  return true;
}

// The triple index (MergeTables::third, pmax, far), when it fits the budget.
void build_triple_index(const Automaton& A, MergeTables& T, std::uint64_t budget, const Deadline& clock,
                        double seconds) {
  const auto n = static_cast<std::uint64_t>(A.n);
  const std::size_t W = T.words;
  const auto drop = [&] {  // unfinished: the search falls back to the scans
    decltype(T.third)().swap(T.third);
    std::vector<std::uint8_t>().swap(T.pmax);
    T.levels = 0;
  };
  T.pmax.assign(n * n, 0);
  for (std::int32_t j = 1; j < A.n; ++j) {
    if (build_over(clock, seconds)) return drop();
    for (std::int32_t i = 0; i < j; ++i) {
      std::uint32_t head = 0;
      for (std::int32_t c = 0; c < A.n; ++c)
        if (c != i && c != j) head = std::max(head, T.t3(i, j, c));
      T.pmax[static_cast<std::size_t>(i) * n + j] = static_cast<std::uint8_t>(head);
      T.pmax[static_cast<std::size_t>(j) * n + i] = static_cast<std::uint8_t>(head);
      T.levels = std::max(T.levels, static_cast<int>(head) + 1);
    }
  }
  const auto L = static_cast<std::size_t>(T.levels);
  const std::uint64_t third_bytes = n * (n - 1) / 2 * L * W * 8;
  // Without a memory limit the bitsets are capped at 1 GiB (n ~ 350).
  if ((budget && third_bytes + n * L * W * 8 > budget) ||
      third_bytes > (budget ? std::uint64_t{3} << 30 : std::uint64_t{1} << 30))
    return drop();
  T.third.assign(n * (n - 1) / 2 * L * W, 0);
  for (std::int32_t j = 1; j < A.n; ++j) {
    if (build_over(clock, seconds)) return drop();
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

}  // namespace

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
  if (count > 140'000'000 || (budget && bytes > budget)) return;
  T.triple.assign(count, 255);
  Buckets bucket(256);
  if (!seed_triples(A, T, bucket, clock, seconds) || !spread_triples(A, T, bucket, clock, seconds)) {
    decltype(T.triple)().swap(T.triple);  // an unfinished table is not a lower bound
    return;
  }
  T.has_triples = true;
  build_triple_index(A, T, budget, clock, seconds);
}

// Axis tables (see axis_bound): for each axis, its pair letter-count table and the pair
// index, when they fit a quarter of the memory budget left. (Triples were tried too: on
// random polyominoes their axis maxima equalled the pairs' at the root and cut the nodes
// by under 0.1 %, for twice the time per node.)
void build_axes(const Automaton& A, Tables& Tb, std::uint64_t memory_limit, const Deadline& clock) {
  if (!Tb.all.has_pairs || A.n < 3 || A.n > 4000) return;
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
    const std::uint64_t left = memory_limit ? memory_limit - std::min(memory_limit, held_bytes(A, Tb)) : 0;
    const std::uint64_t budget = memory_limit ? std::max<std::uint64_t>(1, left / 4) : std::uint64_t{1} << 30;
    MergeTables T;
    T.cost_mask = m;
    build_pairs(A, T, budget, clock);
    std::uint32_t top = 0;
    if (T.has_pairs)
      for (std::size_t k = 0; k < n * n; ++k)
        if (T.pair[k] != inf16) top = std::max<std::uint32_t>(top, std::min<std::uint32_t>(T.pair[k], 254));
    const std::size_t L = top + 1;
    if (!T.has_pairs || T.memory_bytes() + (n + 1) * L * W * 8 > budget) {
      Tb.axes.clear();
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
    Tb.axes.push_back(std::move(T));
  }
}

}  // namespace tilt::plan::exact
