#include "tilt/plan/beam.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>

#include "tilt/plan/fast_popcount.hpp"
#include "tilt/plan/merge_words.hpp"
#include "tilt/plan/plan_shortening.hpp"
#include "tilt/plan/scale_planner.hpp"

namespace tilt::plan {
namespace {

// The words [lo, hi) of a set that may be non-zero: every word outside is zero. A set
// grown from one cell spans few words for a long time, and the kernels below touch only
// its span (plus the shift) instead of the whole grid.
struct Span {
  std::size_t lo = 0, hi = 0;
  bool operator==(const Span&) const = default;
};

// out[j] = pre(t, d)[j] for j in [a, b) under discrete moves: out[q] = (t[q + s] & movable[q]) |
// (t[q] & still[q]) (bits shifted in from outside the grid are zero). The loops are
// branch-free in their bulk, so the compiler vectorises them (the earlier shift-then-mask
// version, two branchy passes, was a third of the beam's time); the few words at the
// grid's ends, where t[j +- qw (+1)] would leave it, are done one by one.
inline __attribute__((always_inline)) void preimage_discrete_body(const std::uint64_t* t, const std::uint64_t* m,
                                                                   const std::uint64_t* st, std::uint64_t* out,
                                                                   std::size_t n, std::int64_t s, std::size_t a,
                                                                   std::size_t b) {
  const std::size_t qw = static_cast<std::size_t>(s >= 0 ? s : -s) >> 6;
  const unsigned r = static_cast<unsigned>((s >= 0 ? s : -s) & 63);
  const auto word = [&](std::size_t k) { return k < n ? t[k] : std::uint64_t{0}; };  // k wraps below 0
  if (s >= 0) {  // out[j] takes bits from t[j + qw] and t[j + qw + 1]
    const std::size_t bulk = std::max(a, std::min(b, n > qw + 1 ? n - qw - 1 : 0));
    if (r == 0) {
      for (std::size_t j = a; j < bulk; ++j) out[j] = (t[j + qw] & m[j]) | (t[j] & st[j]);
    } else {
      for (std::size_t j = a; j < bulk; ++j) out[j] = ((t[j + qw] >> r | t[j + qw + 1] << (64 - r)) & m[j]) | (t[j] & st[j]);
    }
    for (std::size_t j = bulk; j < b; ++j) {
      const std::uint64_t in = r == 0 ? word(j + qw) : (word(j + qw) >> r | word(j + qw + 1) << (64 - r));
      out[j] = (in & m[j]) | (t[j] & st[j]);
    }
  } else {  // out[j] takes bits from t[j - qw] and t[j - qw - 1]
    const std::size_t bulk = std::min(b, std::max(a, qw + 1));
    for (std::size_t j = a; j < bulk; ++j) {
      const std::uint64_t in = r == 0 ? word(j - qw) : (word(j - qw) << r | word(j - qw - 1) >> (64 - r));
      out[j] = (in & m[j]) | (t[j] & st[j]);
    }
    if (r == 0) {
      for (std::size_t j = bulk; j < b; ++j) out[j] = (t[j - qw] & m[j]) | (t[j] & st[j]);
    } else {
      for (std::size_t j = bulk; j < b; ++j) out[j] = ((t[j - qw] << r | t[j - qw - 1] >> (64 - r)) & m[j]) | (t[j] & st[j]);
    }
  }
}

// x86-64 CPUs with AVX-512 (and its 64-bit popcount): the same kernels compiled for them,
// chosen once at run time (the project builds for generic x86-64). 8 words per operation
// instead of 2; the same sets, hashes and plans.
#if defined(__x86_64__) && defined(__GNUC__)
#define TILT_BEAM_AVX512 1
#define TILT_AVX512_TARGET __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl,avx512vpopcntdq,popcnt")))
inline bool has_avx512() {
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("avx512vpopcntdq") && __builtin_cpu_supports("popcnt");
  return yes;
}
TILT_AVX512_TARGET void preimage_discrete_avx512(const std::uint64_t* t, const std::uint64_t* m, const std::uint64_t* st,
                                                 std::uint64_t* out, std::size_t n, std::int64_t s, std::size_t a,
                                                 std::size_t b) {
  preimage_discrete_body(t, m, st, out, n, s, a, b);
}
#endif

void preimage_discrete(const std::uint64_t* t, const std::uint64_t* m, const std::uint64_t* st, std::uint64_t* out,
                       std::size_t n, std::int64_t s, std::size_t a, std::size_t b) {
#ifdef TILT_BEAM_AVX512
  if (has_avx512()) return preimage_discrete_avx512(t, m, st, out, n, s, a, b);
#endif
  preimage_discrete_body(t, m, st, out, n, s, a, b);
}

// A word buffer that grows without zero-filling (std::vector would write every word of a
// 400 MB child buffer before the first expansion, unchecked by the deadline; the kernels
// write each word before reading it).
class WordBuffer {
 public:
  std::uint64_t* data() { return data_.get(); }
  const std::uint64_t* data() const { return data_.get(); }
  std::size_t capacity() const { return capacity_; }
  /// Makes room for n words; old contents are lost when it grows.
  void reserve_words(std::size_t n) {
    if (n <= capacity_) return;
    data_.reset(new std::uint64_t[n]);
    capacity_ = n;
  }

 private:
  std::unique_ptr<std::uint64_t[]> data_;
  std::size_t capacity_ = 0;
};

// Preimages of cell sets under one command, for small particles.
class Preimage {
 public:
  explicit Preimage(const Engine& engine) : engine_(engine), world_(engine.world()) {
    const auto n = static_cast<std::size_t>(world_.grid_size());
    words_ = (n + 63) / 64;
    maximal_ = engine.model().maximal();
    const std::int64_t w = world_.width(), plane = std::int64_t{world_.width()} * world_.height();
    const std::int64_t shift[6] = {-w, w, -1, 1, -plane, plane};
    for (auto d : world_.directions()) {
      const auto k = static_cast<std::size_t>(d);
      shift_[k] = shift[k];
      movable_[k] = Bitset(n);
      still_[k] = Bitset(n);
      for (auto c : world_.free_cells()) {
        if (world_.neighbour(c, d) != no_cell)
          movable_[k].set(static_cast<std::size_t>(c));
        else
          still_[k].set(static_cast<std::size_t>(c));
      }
      if (maximal_) {
        // Cells grouped by where they slide to: pre(T) = union of the groups of T's cells.
        std::vector<std::vector<std::int32_t>> groups(n);
        for (auto c : world_.free_cells()) groups[static_cast<std::size_t>(engine.slide(c, d))].push_back(c);
        for (auto c : world_.free_cells()) {
          auto& g = groups[static_cast<std::size_t>(c)];
          if (g.empty()) continue;
          front_[k].push_back(c);
          group_begin_[k].push_back(static_cast<std::int32_t>(group_cells_[k].size()));
          group_cells_[k].insert(group_cells_[k].end(), g.begin(), g.end());
          const auto [lo, hi] = std::minmax_element(g.begin(), g.end());
          group_span_[k].push_back({static_cast<std::size_t>(*lo) >> 6, (static_cast<std::size_t>(*hi) >> 6) + 1});
        }
        group_begin_[k].push_back(static_cast<std::int32_t>(group_cells_[k].size()));
      }
    }
  }
  std::size_t words() const { return words_; }
  auto directions() const { return world_.directions(); }
  /// out = pre(t, d) on the words of the returned span (the words of out outside it are
  /// not written; pre(t, d) is zero there); t is zero outside `span`, both arrays have
  /// words() words. Discrete: the span widened by the shift. Maximal: the words of the
  /// groups whose front cell is in t.
  Span apply(const std::uint64_t* t, Span span, Direction d, std::uint64_t* out) const {
    const auto k = static_cast<std::size_t>(d);
    if (!maximal_) {
      const std::size_t reach = (static_cast<std::size_t>(shift_[k] >= 0 ? shift_[k] : -shift_[k]) >> 6) + 1;
      const Span to{span.lo > reach ? span.lo - reach : 0, std::min(words_, span.hi + reach)};
      preimage_discrete(t, movable_[k].words(), still_[k].words(), out, words_, shift_[k], to.lo, to.hi);
      return to;
    }
    const auto& fronts = front_[k];
    const auto first = static_cast<std::size_t>(
        std::lower_bound(fronts.begin(), fronts.end(), static_cast<std::int32_t>(span.lo * 64)) - fronts.begin());
    const auto lit = [&](std::size_t g) {
      const auto f = static_cast<std::size_t>(fronts[g]);
      return (t[f >> 6] >> (f & 63)) & 1u;
    };
    Span to{words_, 0};
    std::size_t g = first;
    for (; g < fronts.size() && static_cast<std::size_t>(fronts[g]) < span.hi * 64; ++g) {
      if (!lit(g)) continue;
      to.lo = std::min(to.lo, group_span_[k][g].lo);
      to.hi = std::max(to.hi, group_span_[k][g].hi);
    }
    if (to.lo >= to.hi) return {0, 0};
    std::memset(out + to.lo, 0, (to.hi - to.lo) * 8);
    for (std::size_t h = first; h < g; ++h) {
      if (!lit(h)) continue;
      for (auto i = group_begin_[k][h]; i < group_begin_[k][h + 1]; ++i) {
        const auto c = static_cast<std::size_t>(group_cells_[k][static_cast<std::size_t>(i)]);
        out[c >> 6] |= std::uint64_t{1} << (c & 63);
      }
    }
    return to;
  }

 private:
  const Engine& engine_;
  const World& world_;
  std::size_t words_ = 0;
  bool maximal_ = false;
  std::int64_t shift_[6] = {};
  Bitset movable_[6], still_[6];
  std::vector<std::int32_t> front_[6], group_begin_[6], group_cells_[6];
  std::vector<Span> group_span_[6];  // the words a group's cells lie in
};

// What the beam needs of a new preimage, in one pass over the words [a, b) of its span:
// whether it differs from its parent (which is zero outside its own span, inside this one),
// its size, how many start cells it covers, and a hash for the duplicate table. The hash
// is a sum over the non-zero words of a mix of (word, index), so it depends on the set
// only, not on the span it was computed over; both kernels compute the same sum.
struct ChildStats {
  bool changed = false;
  std::size_t size = 0, covered = 0;
  std::uint64_t hash = 0;
};

constexpr std::uint64_t hash_key = 0xff51afd7ed558ccdull, hash_mul = 0x9e3779b97f4a7c15ull;

inline std::uint64_t word_hash(std::uint64_t v, std::size_t j) {
  std::uint64_t x = (v ^ (static_cast<std::uint64_t>(j) * hash_key)) * hash_mul;
  return x ^ (x >> 32);
}

inline std::uint64_t finish_hash(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  return h ^ (h >> 33);
}

template <class Popcount>
inline __attribute__((always_inline)) ChildStats child_stats_body(const std::uint64_t* c, const std::uint64_t* p,
                                                                  const std::uint64_t* s, std::size_t a,
                                                                  std::size_t b, Popcount pc) {
  std::uint64_t diff = 0, h = 0;
  std::size_t cnt = 0, cov = 0;
  for (std::size_t j = a; j < b; ++j) {
    const std::uint64_t v = c[j];
    diff |= v ^ p[j];
    cnt += pc(v);
    cov += pc(v & s[j]);
    if (v) h += word_hash(v, j);
  }
  return {diff != 0, cnt, cov, finish_hash(h)};
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("popcnt"))) ChildStats child_stats_hw(const std::uint64_t* c, const std::uint64_t* p,
                                                            const std::uint64_t* s, std::size_t a, std::size_t b) {
  return child_stats_body(c, p, s, a, b, [](std::uint64_t v) { return static_cast<std::size_t>(__builtin_popcountll(v)); });
}
#endif

#ifdef TILT_BEAM_AVX512
struct Avx512Sums {
  __m512i diff, cnt, cov, h, key;
};
TILT_AVX512_TARGET inline __attribute__((always_inline)) void avx512_lane(Avx512Sums& a, __m512i v, __m512i pv,
                                                                          __m512i sv) {
  a.diff = _mm512_or_si512(a.diff, _mm512_xor_si512(v, pv));
  a.cnt = _mm512_add_epi64(a.cnt, _mm512_popcnt_epi64(v));
  a.cov = _mm512_add_epi64(a.cov, _mm512_popcnt_epi64(_mm512_and_si512(v, sv)));
  __m512i x = _mm512_mullo_epi64(_mm512_xor_si512(v, a.key), _mm512_set1_epi64(static_cast<long long>(hash_mul)));
  x = _mm512_xor_si512(x, _mm512_maskz_srli_epi64(0xff, x, 32));  // maskz: no GCC 12 false warning
  a.h = _mm512_mask_add_epi64(a.h, _mm512_test_epi64_mask(v, v), a.h, x);
  a.key = _mm512_add_epi64(a.key, _mm512_set1_epi64(static_cast<long long>(8 * hash_key)));
}
TILT_AVX512_TARGET ChildStats child_stats_avx512(const std::uint64_t* c, const std::uint64_t* p, const std::uint64_t* s,
                                                 std::size_t a, std::size_t b) {
  Avx512Sums sums;
  sums.diff = sums.cnt = sums.cov = sums.h = _mm512_setzero_si512();
  // key = j * hash_key for the 8 lanes j, j + 1, ..., j + 7 (wrapping, as in word_hash)
  sums.key = _mm512_mullo_epi64(_mm512_add_epi64(_mm512_set1_epi64(static_cast<long long>(a)),
                                                 _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0)),
                                _mm512_set1_epi64(static_cast<long long>(hash_key)));
  std::size_t j = a;
  for (; j + 8 <= b; j += 8)
    avx512_lane(sums, _mm512_loadu_si512(c + j), _mm512_loadu_si512(p + j), _mm512_loadu_si512(s + j));
  if (j < b) {
    const auto m = static_cast<__mmask8>((1u << (b - j)) - 1);
    avx512_lane(sums, _mm512_maskz_loadu_epi64(m, c + j), _mm512_maskz_loadu_epi64(m, p + j),
                _mm512_maskz_loadu_epi64(m, s + j));
  }
  // The lanes added up through memory (GCC 12's _mm512_reduce_* draw false uninitialised warnings).
  alignas(64) std::uint64_t lanes[4][8];
  _mm512_store_si512(lanes[0], sums.diff);
  _mm512_store_si512(lanes[1], sums.cnt);
  _mm512_store_si512(lanes[2], sums.cov);
  _mm512_store_si512(lanes[3], sums.h);
  std::uint64_t diff = 0, cnt = 0, cov = 0, h = 0;
  for (int k = 0; k < 8; ++k) diff |= lanes[0][k], cnt += lanes[1][k], cov += lanes[2][k], h += lanes[3][k];
  return {diff != 0, static_cast<std::size_t>(cnt), static_cast<std::size_t>(cov), finish_hash(h)};
}
#endif

ChildStats child_stats(const std::uint64_t* c, const std::uint64_t* p, const std::uint64_t* s, std::size_t a,
                       std::size_t b) {
#ifdef TILT_BEAM_AVX512
  if (has_avx512()) return child_stats_avx512(c, p, s, a, b);
#endif
#if defined(__x86_64__) && defined(__GNUC__)
  if (detail::has_popcnt()) return child_stats_hw(c, p, s, a, b);
#endif
  return child_stats_body(c, p, s, a, b, [](std::uint64_t v) { return static_cast<std::size_t>(std::popcount(v)); });
}

// The span [a, b) narrowed to the words that are non-zero.
Span trimmed(const std::uint64_t* c, std::size_t a, std::size_t b) {
  while (a < b && c[a] == 0) ++a;
  while (b > a && c[b - 1] == 0) --b;
  return {a, b};
}


// BeamOptions::lookahead: the reach levels R_0 = P, R_{k+1} = R_k | pre(R_k, d) over every
// command d of a set P, with the same preimage kernel as the beam, until they hold the
// start. h = the number of levels needed (a lone particle at a start cell s needs
// dist(s, P) <= h letters to enter P, and the plan in front of P's word needs at least the
// largest of them), sum = sum over the levels of the start cells still outside = the sum
// of those distances. Three grid buffers, each kept zero outside its span.
class Reach {
 public:
  struct Estimate {
    std::size_t h = 0, sum = 0;
  };
  /// h when the levels stop growing before they hold the start (no plan through P).
  static constexpr std::size_t never = lookahead_never;
  Reach(const Preimage& pre, const std::uint64_t* start, std::size_t need)
      : pre_(pre), start_(start), need_(need), w_(pre.words()), r_(w_, 0), n_(w_, 0), t_(w_, 0) {}
  /// The estimate of `set` (zero outside `span`, `covered` start cells inside); at most
  /// `cap` levels (0: no cap; a capped set gets h = cap and the sum over those levels).
  Estimate operator()(const std::uint64_t* set, Span span, std::size_t covered, std::size_t cap) {
    std::fill(r_.begin(), r_.end(), 0);
    std::memcpy(r_.data() + span.lo, set + span.lo, (span.hi - span.lo) * 8);
    Span rs = span;
    Estimate e;
    std::size_t missing = need_ - covered;
    while (missing > 0 && !(cap && e.h >= cap)) {
      e.sum += missing;
      std::memcpy(n_.data(), r_.data(), w_ * 8);
      Span ns = rs;
      for (auto d : pre_.directions()) {
        const Span sp = pre_.apply(r_.data(), rs, d, t_.data());
        for (std::size_t j = sp.lo; j < sp.hi; ++j) n_[j] |= t_[j];
        if (sp.lo < sp.hi) ns = {std::min(ns.lo, sp.lo), std::max(ns.hi, sp.hi)};
      }
      const auto st = child_stats(n_.data(), r_.data(), start_, ns.lo, ns.hi);
      ++e.h;
      if (!st.changed) return {never, e.sum};
      missing = need_ - st.covered;
      std::swap(r_, n_);
      rs = ns;
    }
    return e;
  }

 private:
  const Preimage& pre_;
  const std::uint64_t* start_;
  std::size_t need_, w_;
  std::vector<std::uint64_t> r_, n_, t_;
};

// BeamOptions::lookahead_samples: start cells chosen by farthest-point sampling (each the
// start cell farthest from those chosen before, by lone-particle distance), each with its
// rings R_k = the cells a lone particle reaches from it in exactly k letters and no fewer
// (k up to its radius), stored sparsely as (word index, word) pairs. dist(sample, P) =
// min{k : R_k meets P}, searched upwards from a lower bound (the rings below it miss P).
// Each cell is in one ring per sample: at most |free cells| pairs per sample; sampling
// stops early when they would exceed `max_bytes`.
class SampleBalls {
 public:
  static constexpr std::uint16_t never = 0xffff;
  SampleBalls(const Engine& engine, const Bitset& start, std::size_t count, double max_bytes) {
    const World& world = engine.world();
    const auto n = static_cast<std::size_t>(world.grid_size());
    std::vector<std::int32_t> dist(n), queue;
    queue.reserve(n);
    const auto bfs = [&](std::int32_t from) {
      std::fill(dist.begin(), dist.end(), -1);
      queue.clear();
      dist[static_cast<std::size_t>(from)] = 0;
      queue.push_back(from);
      for (std::size_t i = 0; i < queue.size(); ++i)
        for (auto d : world.directions()) {
          const auto q = engine.lone_move(queue[i], d);
          if (q == no_cell || dist[static_cast<std::size_t>(q)] >= 0) continue;
          dist[static_cast<std::size_t>(q)] = dist[static_cast<std::size_t>(queue[i])] + 1;
          queue.push_back(q);
        }
    };
    std::vector<std::int32_t> cells;
    for (auto c : world.free_cells())
      if (start.test(static_cast<std::size_t>(c))) cells.push_back(c);
    if (cells.empty()) return;
    std::vector<std::int64_t> nearest(cells.size(), std::int64_t{1} << 40);  // to the samples chosen
    bfs(cells.front());
    std::int32_t next = cells.front();
    for (auto c : cells)
      if (dist[static_cast<std::size_t>(c)] > dist[static_cast<std::size_t>(next)]) next = c;
    std::vector<std::int32_t> level;
    while (radius_.size() < count) {
      bfs(next);
      const auto radius = static_cast<std::size_t>(dist[static_cast<std::size_t>(queue.back())]);
      if (radius >= never || static_cast<double>(entries_.size() + queue.size()) * sizeof(Entry) > max_bytes) break;
      offset_.push_back(ring_begin_.size());
      radius_.push_back(static_cast<std::uint16_t>(radius));
      std::size_t q = 0;
      for (std::size_t k = 0; k <= radius; ++k) {
        level.clear();
        for (; q < queue.size() && dist[static_cast<std::size_t>(queue[q])] == static_cast<std::int32_t>(k); ++q)
          level.push_back(queue[q]);
        std::sort(level.begin(), level.end());
        ring_begin_.push_back(entries_.size());
        for (auto c : level) {
          const auto j = static_cast<std::uint32_t>(static_cast<std::size_t>(c) >> 6);
          if (entries_.size() == ring_begin_.back() || entries_.back().word != j) entries_.push_back({j, 0});
          entries_.back().bits |= std::uint64_t{1} << (c & 63);
        }
      }
      ring_begin_.push_back(entries_.size());  // the end of the last ring
      std::int64_t far = -1;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto d = dist[static_cast<std::size_t>(cells[i])];
        if (d >= 0) nearest[i] = std::min<std::int64_t>(nearest[i], d);
        if (nearest[i] > far) far = nearest[i], next = cells[i];
      }
      if (far <= 0) break;  // every start cell is a sample
    }
  }
  std::size_t size() const { return radius_.size(); }
  std::size_t bytes() const { return entries_.size() * sizeof(Entry) + ring_begin_.size() * sizeof(std::size_t); }
  /// dist(sample i, set) for a set zero outside `span` (its words outside are not read),
  /// searched upwards from `lower` (a lower bound); never when no ring meets the set.
  std::uint16_t distance(std::size_t i, const std::uint64_t* set, Span span, std::uint16_t lower) const {
    for (std::size_t k = lower; k <= radius_[i]; ++k) {
      const std::size_t r = offset_[i] + k;
      for (std::size_t e = ring_begin_[r]; e < ring_begin_[r + 1]; ++e) {
        const std::size_t j = entries_[e].word;
        if (j >= span.lo && j < span.hi && (set[j] & entries_[e].bits)) return static_cast<std::uint16_t>(k);
      }
    }
    return never;
  }

 private:
  struct Entry {
    std::uint32_t word;
    std::uint64_t bits;
  };
  std::vector<std::uint16_t> radius_;
  std::vector<std::size_t> offset_;      // ring k of sample i: ring_begin_[offset_[i] + k] ..
  std::vector<std::size_t> ring_begin_;  // .. ring_begin_[offset_[i] + k + 1] in entries_
  std::vector<Entry> entries_;
};

// The wide beam's plan is usually about this share of the narrow one's depth (leaf: 732 of
// 1,209); the skip rule in beam_collect_shortened uses it to estimate the wide run's time.
constexpr double wide_depth_share = 0.5;

// The fast heuristic's cap on one deletion trial of the post-optimisation (cells stepped):
// same plans on the leaf, the 21 paper maps, Boston, bootybay, den312d, warehouse and
// maze512 as without it, maze512's post-optimisation ~1.4x and bootybay's ~2x faster
// (2^14 cost maze512 9 moves).
constexpr std::size_t fast_trial_work = std::size_t{1} << 16;

}  // namespace

PlanResult beam_collect(const Engine& engine, const Bitset& start, const Limits& limits, const BeamOptions& options) {
  const Deadline deadline(limits.max_seconds);
  const World& world = engine.world();
  PlanResult result;
  result.algorithm = "beam";
  result.strategy = "backward_preimage";
  // The shortest plan found through the incumbent's configurations (options.incumbent).
  std::optional<Plan> via_incumbent;
  if (options.own_plan) options.own_plan->clear();
  const auto finish = [&](Status s, StopReason why, std::string_view note) {
    if (via_incumbent && !result.has_plan) {
      result.plan = std::move(*via_incumbent);
      result.has_plan = true;
      // Nothing shorter could appear any more (or the beam died out): the plan stands.
      if (why == StopReason::DiedOut) {
        s = Status::Found;
        why = StopReason::None;
        note = "";
      }
    }
    return finished(result, s, why, note, deadline.elapsed());
  };
  // Which of the two halted the search: the stop flag (the caller's, or the budget's in
  // scope) or the time.
  const auto halt_reason = [&] {
    return deadline.stopped() || (options.stop && options.stop->load(std::memory_order_relaxed)) ? StopReason::Stopped
                                                                                                   : StopReason::Time;
  };
  // The deadline or the caller's stop flag; `why` names which, for the note.
  const auto halted = [&] { return deadline.expired() || (options.stop && options.stop->load(std::memory_order_relaxed)); };
  const auto why = [&](const std::string& where) {
    return (deadline.expired() ? "time limit reached " : "stopped on request ") + where;
  };
  if (engine.model().large()) return finish(Status::LimitReached, StopReason::DiedOut, "backward beam search is for small particles only");
  const std::size_t need = start.count();
  result.lower_bound = need > 1 ? 1 : 0;
  if (need == 0 || (need == 1 && (!options.cell || start.test(static_cast<std::size_t>(*options.cell))))) {
    result.has_plan = true;
    return finish(Status::Found, StopReason::None, "");
  }

  const Preimage pre(engine);
  // Setting up costs O(grid) per command and seed; on 10^5-cell grids that is noticeable.
  if (halted()) return finish(Status::LimitReached, halt_reason(), why("while setting up the beam"));
  const std::size_t W = pre.words();
  std::size_t width = std::max<std::size_t>(1, options.width);
  const auto bytes_for = [&](std::size_t b) { return static_cast<double>(b) * 5.0 * static_cast<double>(W) * 8.0 + 64.0 * b; };
  if (limits.max_memory_mb && bytes_for(width) > static_cast<double>(limits.max_memory_mb) * (1 << 20)) {
    const auto fit = static_cast<std::size_t>(static_cast<double>(limits.max_memory_mb) * (1 << 20) / bytes_for(1));
    if (fit < 1) return finish(Status::LimitReached, StopReason::Memory, "memory limit too small for one beam entry");
    result.note = "width lowered from " + std::to_string(width) + " to " + std::to_string(fit) + " by the memory limit";
    width = fit;
  }
  std::size_t max_depth = options.max_depth ? options.max_depth : 4 * static_cast<std::size_t>(world.free_count()) + 64;

  // Meet in the middle (options.incumbent): the configurations C_1 .. C_{L-1} after the
  // incumbent's first letters (C_0 is the start, the usual goal), each with its span,
  // size (non-increasing in k: motion maps cells to cells) and a witness cell — the last
  // cell found outside a kept set, tested first, so most rejections cost one bit test.
  struct Target {
    Bitset config;
    Span span;
    std::size_t count = 0;
    std::size_t witness = 0;
  };
  // Per plan met (the incumbent first, then options.more_incumbents): its configurations.
  std::vector<std::vector<Target>> targets;
  std::vector<const Plan*> target_plans;
  std::size_t best_total = 0;  // the length to beat (0: no incumbent)
  if (options.incumbent && !options.cell) {
    std::vector<const Plan*> plans{options.incumbent};
    if (options.more_incumbents)
      for (const auto& q : *options.more_incumbents) plans.push_back(&q);
    double bytes = 0;
    for (std::size_t pi = 0; pi < plans.size(); ++pi) {
      const Plan& inc = *plans[pi];
      Bitset c = start;
      engine.apply(c, inc);
      if (c.count() != 1) {
        if (pi == 0) result.note = "the incumbent does not collect the start: ignored";
        if (pi == 0) break;
        continue;
      }
      bytes += static_cast<double>(inc.size()) * static_cast<double>(W) * 8.0;
      if (bytes > static_cast<double>(max_incumbent_mb) * (1 << 20)) {
        if (pi == 0)
          result.note = "the incumbent's configurations would exceed " + std::to_string(max_incumbent_mb) + " MiB: ignored";
        break;
      }
      if (pi == 0) {
        best_total = inc.size();
        if (!options.own_plan) max_depth = std::min(max_depth, best_total > 0 ? best_total - 1 : 0);
      }
      c = start;
      std::vector<Target> configs;
      configs.reserve(inc.size());
      for (std::size_t k = 0; k < inc.size(); ++k) {
        if ((k & 63) == 63 && halted()) return finish(Status::LimitReached, halt_reason(), why("while replaying the incumbent"));
        Target t;
        t.config = c;
        t.span = trimmed(c.words(), 0, W);
        t.count = c.count();
        t.witness = c.first();
        configs.push_back(std::move(t));
        engine.apply(c, inc[k]);
      }
      targets.push_back(std::move(configs));
      target_plans.push_back(&inc);
    }
  }
  // Whether the kept set `set` (zero outside `sp`) holds target t.
  const auto holds = [&](const std::uint64_t* set, Span sp, Target& t) {
    if (t.span.lo < sp.lo || t.span.hi > sp.hi) return false;
    if (!((set[t.witness >> 6] >> (t.witness & 63)) & 1u)) return false;
    const std::uint64_t* c = t.config.words();
    for (std::size_t j = t.span.lo; j < t.span.hi; ++j) {
      if (const std::uint64_t out = c[j] & ~set[j]) {
        t.witness = (j << 6) + static_cast<std::size_t>(std::countr_zero(out));
        return false;
      }
    }
    return true;
  };

  // Seed: the requested cell, or the `width` cells with the largest one-step preimages
  // (|pre({c}, d)| = number of cells q with q·d = c, counted in one sweep per command).
  std::vector<std::int32_t> seeds;
  if (options.cell) {
    seeds.push_back(*options.cell);
  } else {
    std::vector<std::size_t> best(static_cast<std::size_t>(world.grid_size()), 0), count(best.size());
    for (auto d : world.directions()) {
      std::fill(count.begin(), count.end(), 0);
      for (auto q : world.free_cells()) ++count[static_cast<std::size_t>(engine.lone_move(q, d))];
      for (auto c : world.free_cells())
        best[static_cast<std::size_t>(c)] = std::max(best[static_cast<std::size_t>(c)], count[static_cast<std::size_t>(c)]);
    }
    std::vector<std::pair<std::size_t, std::int32_t>> scored;
    scored.reserve(static_cast<std::size_t>(world.free_count()));
    for (auto c : world.free_cells()) scored.emplace_back(best[static_cast<std::size_t>(c)], c);
    std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t i = 0; i < scored.size() && i < width; ++i) seeds.push_back(scored[i].second);
  }
  if (halted()) return finish(Status::LimitReached, halt_reason(), why("while choosing the seeds"));
  // width x grid/8 bytes of single-cell sets (100 MB on a 512 x 512 grid): filled in
  // pieces, with the clock read between them.
  // Slot i of `cur` holds a set on the words of cur_span[i] and zeros elsewhere.
  std::vector<std::uint64_t> cur;
  std::vector<Span> cur_span;
  cur.reserve(seeds.size() * W);
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    if ((i & 63) == 63 && halted()) return finish(Status::LimitReached, halt_reason(), why("while setting up the seeds"));
    const auto c = static_cast<std::size_t>(seeds[i]);
    cur.insert(cur.end(), W, 0);
    cur[i * W + (c >> 6)] |= std::uint64_t{1} << (c & 63);
    cur_span.push_back({c >> 6, (c >> 6) + 1});
  }
  std::size_t cur_count = seeds.size();

  struct Link {
    std::uint32_t parent;
    std::uint8_t letter;
  };
  std::vector<std::vector<Link>> levels;
  const auto dirs = world.directions();
  WordBuffer next;
  std::vector<std::uint32_t> table;  // open addressing over child indices (+1; 0 = empty)
  std::vector<std::uint64_t> hashes;
  std::vector<Link> links;
  std::vector<Span> spans;  // of the children in `next` (exact: first and last words non-zero)
  std::vector<std::size_t> covered, sizes, order;
  const std::uint64_t* s = start.words();
  // The look-ahead's reach levels and estimates (BeamOptions::lookahead_pool).
  std::optional<Reach> reach;
  std::optional<SampleBalls> balls;
  std::uint64_t extra_bytes = 0;  // the balls', counted in peak_memory_mb
  if (options.lookahead_pool && options.lookahead_samples) {
    // The balls within 128 MiB, and within half the memory limit (the beam's sets were fitted above).
    double ball_bytes = 128.0 * (1 << 20);
    if (limits.max_memory_mb) ball_bytes = std::min(ball_bytes, static_cast<double>(limits.max_memory_mb) * (1 << 19));
    balls.emplace(engine, start, options.lookahead_samples, ball_bytes);
    extra_bytes = balls->bytes();
    result.peak_memory_mb = std::max<std::uint64_t>(result.peak_memory_mb, extra_bytes >> 20);
    if (halted()) return finish(Status::LimitReached, halt_reason(), why("while sampling the start cells"));
  } else if (options.lookahead_pool) {
    reach.emplace(pre, s, need);
  }
  std::vector<std::size_t> la_h, la_sum;
  // With samples: their distances into every kept set and new set that has them (m each).
  const std::size_t m = balls ? balls->size() : 0;
  std::vector<std::uint16_t> cur_sd, child_sd;
  std::vector<char> cur_sd_ok, child_sd_ok;

  const auto stopped_at = [&](std::size_t depth, std::size_t p) {
    return why("at depth " + std::to_string(depth) + " (" + std::to_string(p) + " of " + std::to_string(cur_count) +
               " sets expanded)");
  };
  std::size_t best_cover = 0;  // most start cells covered by a kept set so far
  // Where that set was kept (level, index).
  std::size_t best_level = 0, best_index = 0;
  // The best score of a kept set so far and the depth where it was reached (stall_depths).
  double best_score = -1;
  std::size_t improved_at = 0;
  // The word of the set kept at levels[level][index]: its letters from the deepest step up.
  const auto word_of = [&](std::size_t level, std::size_t idx) {
    Plan plan;
    for (std::size_t l = level + 1; l-- > 0;) {
      plan.push_back(static_cast<Direction>(levels[l][idx].letter));
      idx = levels[l][idx].parent;
    }
    return plan;
  };
  // A search ending without a plan (died out, stalled, max_depth) leaves the best set's word.
  const auto give_up = [&](std::string_view note) {
    if (options.partial && best_cover > 0) {
      options.partial->word = word_of(best_level, best_index);
      options.partial->covered = best_cover;
    }
    return finish(Status::LimitReached, StopReason::DiedOut, note);
  };
  const auto show = [&](std::size_t depth) {
    if (!options.progress) return;
    ProgressState st;
    st.nodes = result.nodes_expanded;
    st.depth = depth;
    st.lower = result.lower_bound;
    st.note = "width " + std::to_string(width) + ", best set covers " + std::to_string(best_cover) + "/" +
              std::to_string(need) + " start cells";
    options.progress->update(st);
  };
  if (options.progress) options.progress->finish();  // a new run: the next update draws at once
  for (std::size_t depth = 1; depth <= max_depth; ++depth) {
    if (halted()) return finish(Status::LimitReached, halt_reason(), stopped_at(depth, 0));
    show(depth);
    if (limits.max_horizon && depth > limits.max_horizon)
      return finish(Status::LimitReached, StopReason::Horizon, "plan length limit (max_horizon) reached");
    const std::size_t cap = cur_count * dirs.size();
    next.reserve_words(cap * W);
    std::size_t tsize = 1;
    while (tsize < 2 * cap) tsize <<= 1;
    table.assign(tsize, 0);
    hashes.resize(cap);
    spans.resize(cap);
    links.resize(cap);
    covered.resize(cap);
    sizes.resize(cap);
    if (m > 0) {
      child_sd.resize(cap * m);
      child_sd_ok.assign(cap, 0);
    }
    std::size_t made = 0;
    std::int64_t goal = -1;
    for (std::size_t p = 0; p < cur_count && goal < 0; ++p) {
      if (limits.max_nodes && result.nodes_expanded >= limits.max_nodes)
        return finish(Status::LimitReached, StopReason::Nodes, "node limit reached");
      // One expansion costs a few passes over the grid's words: read the clock every time
      // on big grids, every 64 expansions on small ones.
      if ((W >= 256 || (p & 63) == 0) && halted()) return finish(Status::LimitReached, halt_reason(), stopped_at(depth, p));
      if ((p & (W >= 256 ? 15 : 255)) == 0) show(depth);  // Progress reads its clock every 64 calls
      ++result.nodes_expanded;
      const std::uint64_t* parent = cur.data() + p * W;
      for (auto d : dirs) {
        std::uint64_t* child = next.data() + made * W;
        // Only the words of the child's span are computed and read (the rest of its slot is stale).
        const Span to = pre.apply(parent, cur_span[p], d, child);
        if (to.lo >= to.hi) continue;  // empty
        const auto st = child_stats(child, parent, s, to.lo, to.hi);
        // A maximal move's span may miss some of the parent's words, which then differ.
        const bool changed = st.changed || cur_span[p].lo < to.lo || cur_span[p].hi > to.hi;
        if (!changed) continue;
        const std::size_t size = st.size;
        if (size == 0) continue;
        const auto h = st.hash;
        const Span span = trimmed(child, to.lo, to.hi);
        std::size_t slot = static_cast<std::size_t>(h) & (tsize - 1);
        bool dup = false;
        while (table[slot]) {
          const auto other = table[slot] - 1;
          if (hashes[other] == h && spans[other] == span &&
              std::memcmp(next.data() + other * W + span.lo, child + span.lo, (span.hi - span.lo) * 8) == 0) {
            dup = true;
            break;
          }
          slot = (slot + 1) & (tsize - 1);
        }
        if (dup) continue;
        table[slot] = static_cast<std::uint32_t>(made + 1);
        hashes[made] = h;
        spans[made] = span;
        links[made] = {static_cast<std::uint32_t>(p), static_cast<std::uint8_t>(d)};
        covered[made] = st.covered;
        sizes[made] = size;
        if (covered[made] == need) {
          goal = static_cast<std::int64_t>(made);
          ++made;
          break;
        }
        ++made;
      }
    }
    if (goal >= 0) {
      // Walk back: the letters from the deepest preimage step to the first are the plan.
      Plan plan;
      plan.push_back(static_cast<Direction>(links[static_cast<std::size_t>(goal)].letter));
      std::size_t idx = links[static_cast<std::size_t>(goal)].parent;
      for (std::size_t l = levels.size(); l-- > 0;) {
        plan.push_back(static_cast<Direction>(levels[l][idx].letter));
        idx = levels[l][idx].parent;
      }
      Bitset check = start;
      engine.apply(check, plan);
      const bool ok = check.count() == 1 &&
                      (!options.cell || check.test(static_cast<std::size_t>(*options.cell)));
      if (!ok) throw std::logic_error("beam_collect: backward plan does not collect forwards");
      if (options.own_plan) *options.own_plan = plan;
      // A shorter crossing with the incumbent is returned instead (by finish).
      if (via_incumbent && via_incumbent->size() < plan.size()) {
        result.peak_memory_mb = std::max<std::uint64_t>(result.peak_memory_mb, ((next.capacity() + cur.capacity()) * 8 + extra_bytes) >> 20);
        return finish(Status::LimitReached, StopReason::DiedOut, "");
      }
      via_incumbent.reset();
      result.plan = std::move(plan);
      result.has_plan = true;
      result.peak_memory_mb = std::max<std::uint64_t>(result.peak_memory_mb,
                                                      ((next.capacity() + cur.capacity()) * 8 + extra_bytes) >> 20);
      return finish(Status::Found, StopReason::None, "");
    }
    if (made == 0) return give_up("the beam died out (every preimage empty or unchanged)");
    // Selecting and copying the kept sets moves width x grid/8 bytes: not after the deadline.
    if (halted()) return finish(Status::LimitReached, halt_reason(), stopped_at(depth, cur_count));
    // Keep the best `width`: largest |P| + cover_weight * |P & start|, then most covered, then first made.
    order.resize(made);
    std::iota(order.begin(), order.end(), std::size_t{0});
    const double wgt = options.cover_weight;
    const auto score = [&](std::size_t a) { return static_cast<double>(sizes[a]) + wgt * static_cast<double>(covered[a]); };
    const auto plain_better = [&](std::size_t a, std::size_t b) {
      const double sa = score(a), sb = score(b);
      if (sa != sb) return sa > sb;
      if (covered[a] != covered[b]) return covered[a] > covered[b];
      return a < b;
    };
    // The look-ahead (BeamOptions::lookahead_pool): the pool's sets first, by their estimate.
    bool look = false;
    if (reach || m > 0) {
      const std::size_t most = *std::max_element(covered.begin(), covered.begin() + static_cast<std::ptrdiff_t>(made));
      look = !options.lookahead_missing || need - most <= options.lookahead_missing;
    }
    if (look) {
      la_h.assign(made, Reach::never + 1);  // outside the pool: after every set of it
      la_sum.assign(made, 0);
      const std::size_t pool = std::min(made, options.lookahead_pool);
      if (made > pool)
        std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(pool), order.end(), plain_better);
      for (std::size_t i = 0; i < pool; ++i) {
        if (halted()) return finish(Status::LimitReached, halt_reason(), stopped_at(depth, cur_count));
        const std::size_t c = order[i];
        if (m == 0) {
          const auto e = (*reach)(next.data() + c * W, spans[c], covered[c], options.lookahead_levels);
          la_h[c] = e.h;
          la_sum[c] = e.sum;
          continue;
        }
        const std::size_t parent = links[c].parent;
        const bool known = cur_sd_ok.size() > parent && cur_sd_ok[parent];
        std::size_t h = 0, sum = 0;
        for (std::size_t j = 0; j < m; ++j) {
          const std::uint16_t was = known ? cur_sd[parent * m + j] : 0;
          const auto v = balls->distance(j, next.data() + c * W, spans[c],
                                         was == SampleBalls::never ? 0 : static_cast<std::uint16_t>(was > 0 ? was - 1 : 0));
          child_sd[c * m + j] = v;
          h = std::max<std::size_t>(h, v == SampleBalls::never ? Reach::never : v);
          sum += v;
        }
        child_sd_ok[c] = 1;
        la_h[c] = h;
        la_sum[c] = sum * need / m;
      }
    }
    const double lambda = options.lookahead_lambda;
    const auto better = [&](std::size_t a, std::size_t b) {
      if (look) {
        const bool pa = la_h[a] <= Reach::never, pb = la_h[b] <= Reach::never;
        if (pa != pb) return pa;
        if (pa && lambda < 0) {
          if (la_h[a] != la_h[b]) return la_h[a] < la_h[b];
          if (la_sum[a] != la_sum[b]) return la_sum[a] < la_sum[b];
        } else if (pa) {
          const double ka = score(a) - lambda * static_cast<double>(la_sum[a]);
          const double kb = score(b) - lambda * static_cast<double>(la_sum[b]);
          if (ka != kb) return ka > kb;
        }
      }
      return plain_better(a, b);
    };
    // Branch and bound (lookahead_prune): a set whose word's length + h reaches the best
    // length so far can lead to no shorter plan (h is a lower bound on the letters in front);
    // the sets outside the pool, not bounded, are dropped too.
    if (look && options.lookahead_prune && best_total > 0) {
      order.erase(std::remove_if(order.begin(), order.end(),
                                 [&](std::size_t c) { return la_h[c] > Reach::never || depth + la_h[c] >= best_total; }),
                  order.end());
      if (order.empty()) return give_up("no new set can lead to a plan shorter than the best (look-ahead bound)");
    }
    if (order.size() > width) {
      std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(width), order.end(), better);
      order.resize(width);
    }
    std::sort(order.begin(), order.end(), better);
    std::vector<Link> kept(order.size());
    if (cur_span.size() < order.size()) {  // more sets than seeds: new zero slots
      cur.resize(order.size() * W, 0);
      cur_span.resize(order.size());
    }
    for (std::size_t i = 0; i < order.size(); ++i) {
      kept[i] = links[order[i]];
      // Zero what the slot's old span holds outside the new one, then copy the new span.
      const Span was = cur_span[i], now = spans[order[i]];
      std::uint64_t* slot = cur.data() + i * W;
      if (was.lo < now.lo) std::memset(slot + was.lo, 0, (std::min(was.hi, now.lo) - was.lo) * 8);
      if (was.hi > now.hi) {
        const std::size_t from = std::max(was.lo, now.hi);
        std::memset(slot + from, 0, (was.hi - from) * 8);
      }
      std::memcpy(slot + now.lo, next.data() + order[i] * W + now.lo, (now.hi - now.lo) * 8);
      cur_span[i] = now;
    }
    cur_count = order.size();
    if (m > 0) {  // the kept sets' sample distances, for their children's searches
      cur_sd.resize(cur_count * m);
      cur_sd_ok.assign(cur_count, 0);
      for (std::size_t i = 0; i < cur_count; ++i) {
        if (!child_sd_ok[order[i]]) continue;
        cur_sd_ok[i] = 1;
        std::copy_n(child_sd.begin() + static_cast<std::ptrdiff_t>(order[i] * m), m,
                    cur_sd.begin() + static_cast<std::ptrdiff_t>(i * m));
      }
    }
    for (std::size_t i = 0; i < order.size(); ++i)
      if (covered[order[i]] > best_cover) {
        best_cover = covered[order[i]];
        best_level = levels.size();
        best_index = i;
      }
    double top = 0;
    for (auto i : order) top = std::max(top, score(i));
    if (top > best_score) {
      best_score = top;
      improved_at = depth;
    }
    levels.push_back(std::move(kept));
    if (!targets.empty()) {
      // A kept set at this depth holding C_k of a plan met, with k + depth below the best
      // length, gives a shorter plan: per set and plan the smallest such k (sizes bound k
      // from below).
      for (std::size_t i = 0; i < cur_count && best_total > depth + 1; ++i) {
        const std::size_t size = sizes[order[i]];
        const std::uint64_t* set = cur.data() + i * W;
        for (std::size_t pi = 0; pi < targets.size(); ++pi) {
          auto& configs = targets[pi];
          const auto first = static_cast<std::size_t>(
              std::partition_point(configs.begin(), configs.end(), [&](const Target& t) { return t.count > size; }) -
              configs.begin());
          for (std::size_t k = std::max<std::size_t>(1, first); k < configs.size() && k + depth < best_total; ++k) {
            if (!holds(set, cur_span[i], configs[k])) continue;
            Plan plan(target_plans[pi]->begin(), target_plans[pi]->begin() + static_cast<std::ptrdiff_t>(k));
            std::size_t idx = i;
            for (std::size_t l = levels.size(); l-- > 0;) {
              plan.push_back(static_cast<Direction>(levels[l][idx].letter));
              idx = levels[l][idx].parent;
            }
            Bitset check = start;
            engine.apply(check, plan);
            if (check.count() != 1) throw std::logic_error("beam_collect: plan through the incumbent does not collect");
            best_total = plan.size();
            if (!options.own_plan) max_depth = std::min(max_depth, best_total - 1);
            via_incumbent = std::move(plan);
            break;
          }
        }
      }
    }
    if (options.stall_depths && depth - improved_at >= std::max(options.stall_depths, improved_at / 16))
      return give_up("the beam stalled: no kept set scored higher for " + std::to_string(depth - improved_at) +
                     " depths (the best covers " + std::to_string(best_cover) + " of the " + std::to_string(need) +
                     " start cells)");
    result.peak_memory_mb = std::max<std::uint64_t>(
        result.peak_memory_mb, (((next.capacity() + cur.capacity()) * 8 + extra_bytes) + levels.size() * width * sizeof(Link)) >> 20);
  }
  return give_up(targets.empty() ? "depth limit reached" : "no plan shorter than the incumbent");
}

namespace {

// The fast heuristic stops a beam whose best score has not grown for this many depths (or a
// sixteenth of the depth where it last grew): on the leaf, leafBWbig, maze512, den312d and
// vascular 256/512 the longest such run of a successful beam is 0-6 depths.
constexpr std::size_t fast_stall_depths = 64;
// After a stall, at most this many cells are merged by the scale planner's steps instead of
// a new beam. vascular(1024): the stall leaves 2 cells 1,152 depths later; a new beam
// merged them in 11,812 moves (18,240 after post-optimisation, 22.4 CPU s), CollectAB in
// 3 rounds of 1,175 moves (16,352, 18.9 CPU s).
constexpr std::size_t few_cells = 64;

// The fast heuristic's beam with restarts: a beam that stalls or dies out leaves the word
// of its best set (BeamPartial); applied forwards, that word gathers the start cells the
// set covers on one cell, and a new beam starts from the configuration reached — until a
// beam finds a plan (the words before it are its prefix) or a round gathers fewer than two
// cells. Every round removes at least one occupied cell, so it ends. When at most
// few_cells cells are left (discrete moves, no requested cell) scale_collect's merge and
// CollectAB steps finish instead (linear work per round; Theorem 1: they always do).
PlanResult restarting_beam(const Engine& engine, const Bitset& start, const Limits& limits, const BeamOptions& options) {
  const Deadline clock(0);
  Bitset config = start;
  Plan prefix;
  std::string rounds;
  std::uint64_t nodes = 0, peak = 0;
  for (std::size_t round = 1;; ++round) {
    Limits l = limits;
    if (limits.max_seconds > 0) l.max_seconds = std::max(0.01, limits.max_seconds - clock.elapsed());
    if (limits.max_nodes) l.max_nodes = limits.max_nodes > nodes ? limits.max_nodes - nodes : 1;
    if (limits.max_horizon) l.max_horizon = limits.max_horizon > prefix.size() ? limits.max_horizon - static_cast<std::uint32_t>(prefix.size()) : 1;
    if (round > 1 && config.count() <= few_cells && !options.cell && !engine.model().maximal()) {
      // Few cells left after a stall: the scale planner's merge and CollectAB steps.
      ScaleOptions so;
      so.endgame_width = 0;
      so.shorten = false;
      so.lower_bound = false;
      PlanResult r = scale_collect(engine, config, l, so);
      if (r.has_plan) r.plan.insert(r.plan.begin(), prefix.begin(), prefix.end());
      r.note = rounds + "; round " + std::to_string(round) + ": the scale planner's steps, " + r.note;
      r.nodes_expanded += nodes;
      r.peak_memory_mb = std::max(peak, r.peak_memory_mb);
      r.seconds = clock.elapsed();
      r.algorithm = "beam";
      return r;
    }
    BeamPartial part;
    BeamOptions o = options;
    if (!o.stall_depths) o.stall_depths = fast_stall_depths;
    o.partial = &part;
    PlanResult r = beam_collect(engine, config, l, o);
    nodes += r.nodes_expanded;
    peak = std::max(peak, r.peak_memory_mb);
    const bool again = !r.has_plan && r.status == Status::LimitReached && r.stop_reason == StopReason::DiedOut &&
                       part.covered >= 2 && !(limits.max_seconds > 0 && clock.elapsed() >= limits.max_seconds);
    if (!again) {
      if (r.has_plan) r.plan.insert(r.plan.begin(), prefix.begin(), prefix.end());
      r.nodes_expanded = nodes;
      r.peak_memory_mb = peak;
      if (round > 1) r.note = rounds + "; round " + std::to_string(round) + ": " + (r.has_plan ? "plan found" : r.note);
      r.seconds = clock.elapsed();
      return r;
    }
    const std::size_t before = config.count();
    engine.apply(config, part.word);
    const std::size_t after = config.count();
    if (after + part.covered > before + 1) throw std::logic_error("beam_collect: the best set's word does not gather its cells");
    prefix.insert(prefix.end(), part.word.begin(), part.word.end());
    rounds += (rounds.empty() ? "" : "; ") + ("round " + std::to_string(round) + ": " + r.note + "; its best set's word (" +
                                               std::to_string(part.word.size()) + " moves) applied: " +
                                               std::to_string(before) + " -> " + std::to_string(after) + " cells");
  }
}

}  // namespace

LookaheadEstimate lookahead_estimate(const Engine& engine, const Bitset& start, const Bitset& set, std::size_t cap) {
  const Preimage pre(engine);
  Reach reach(pre, start.words(), start.count());
  const Span span = trimmed(set.words(), 0, pre.words());
  if (span.lo >= span.hi) return {start.any() ? lookahead_never : 0, 0};
  Bitset inside = set;
  inside &= start;
  const auto covered = inside.count();
  const auto e = reach(set.words(), span, covered, cap);
  return {e.h, e.sum};
}

std::size_t greedy_width(const World& world) {
  const auto words = std::max<std::size_t>(1, (static_cast<std::size_t>(world.grid_size()) + 63) / 64);
  return std::clamp(greedy_word_budget / words, greedy_beam_width, greedy_max_width);
}

PlanResult beam_collect_shortened(const Engine& engine, const Bitset& start, const Limits& limits,
                                  const BeamOptions& options) {
  const Deadline clock(0);
  const bool narrow = options.fast.value_or(options.width <= greedy_beam_width);
  const auto until = [&](double share) {  // the limits, with `share` of the time that is left
    Limits l = limits;
    if (limits.max_seconds > 0) l.max_seconds = std::max(0.01, share * (limits.max_seconds - clock.elapsed()));
    return l;
  };
  std::string notes;
  const auto say = [&](const std::string& n) { notes += (notes.empty() ? "" : "; ") + n; };
  const std::string quick_name = "the width-" + std::to_string(greedy_beam_width) + " beam";
  // A wide beam first runs the narrow one (about 1/250 of its work on the leaf): its plan is
  // the fallback when a limit stops the wide search, and the shorter raw plan is the one
  // post-optimised.
  PlanResult quick;
  if (!narrow) {
    BeamOptions qo = options;
    qo.width = greedy_beam_width;
    quick = beam_collect(engine, start, limits, qo);
    if (quick.has_plan)
      say(quick_name + " run first: " + std::to_string(quick.plan.size()) + " moves in " +
          std::to_string(quick.seconds) + " s");
  }
  bool limited = false;
  PlanResult r;
  // Under a time limit, skip the wide beam when even half the narrow run's depth at the
  // wide width would not fit into the time left (every depth costs `width` expansions of
  // the same price): the time is better spent post-optimising the narrow plan.
  const double wide_estimate =
      quick.seconds * static_cast<double>(options.width) / static_cast<double>(greedy_beam_width) * wide_depth_share;
  const double left = limits.max_seconds - clock.elapsed();
  if (quick.has_plan && limits.max_seconds > 0 && wide_estimate > left) {
    say("width-" + std::to_string(options.width) + " beam skipped: about " + std::to_string(wide_estimate) +
        " s expected, " + std::to_string(std::max(0.0, left)) + " s left (time limit reached before it could run)");
    r = std::move(quick);
    r.note.clear();
    limited = true;
  } else if (!narrow && limits.max_seconds > 0 && left <= 0) {
    // The narrow run used up the time without a plan: nothing is left to start the wide one.
    r = std::move(quick);
  } else {
    // With a fallback in hand, keep a tenth of the time for post-optimising it.
    r = narrow ? restarting_beam(engine, start, until(1.0), options)
               : beam_collect(engine, start, until(quick.has_plan ? 0.9 : 1.0), options);
    r.nodes_expanded += quick.nodes_expanded;
    r.peak_memory_mb = std::max(r.peak_memory_mb, quick.peak_memory_mb);
    if (quick.has_plan && (!r.has_plan || quick.plan.size() < r.plan.size())) {
      if (!r.has_plan) {
        // A beam that died out hit no limit: the narrow plan then simply stands (Found).
        limited = r.status == Status::LimitReached && r.stop_reason != StopReason::DiedOut;
        r.note += (r.note.empty() ? "" : "; ") + ("returning the plan of " + quick_name);
      } else {
        r.note += (r.note.empty() ? "" : "; ") + (quick_name + " was shorter (" + std::to_string(quick.plan.size()) +
                                                  " < " + std::to_string(r.plan.size()) + ")");
      }
      r.plan = std::move(quick.plan);
      r.has_plan = true;
    }
  }
  if (narrow) {
    r.algorithm = "greedy";
    r.strategy = "backward";
  }
  if (!r.note.empty()) say(r.note);
  r.note = std::move(notes);
  if (r.has_plan && !options.cell) {
    const auto before = r.plan.size();
    ShortenOptions so;
    so.progress = options.progress;
    so.stop = options.stop;
    if (narrow) {  // the fast heuristic: a lighter post-optimisation (leaf: 1,125 moves in 0.4 s of
      so.window = 96;  // shortening; window 48 with segments up to 6 gave 1,157, the full pass 1,121 in 1.5 s)
      so.max_passes = 2;
      so.max_segment = 3;
      so.max_trial_work = fast_trial_work;
    }
    ShortenReport report;
    r.plan = shorten_plan(engine, start, r.plan, until(1.0), so, &report);
    std::string what = "post-optimisation " + std::to_string(before) + " -> " + std::to_string(r.plan.size());
    if (report.stopped_by_limit) {
      what = "time limit reached during the " + what;
      limited = true;
    }
    if (r.plan.size() < before || report.stopped_by_limit) r.note += (r.note.empty() ? "" : "; ") + what;
  }
  if (r.has_plan && limited) {
    // A plan stopped by a limit says which itself (the wide beam's reason, else the clock).
    const bool stopped = clock.stopped() || (options.stop && options.stop->load(std::memory_order_relaxed));
    const StopReason why = stopped ? StopReason::Stopped
                           : r.stop_reason != StopReason::None && r.stop_reason != StopReason::DiedOut ? r.stop_reason
                                                                                                        : StopReason::Time;
    r.conclude(Status::LimitReached, why, "", clock.elapsed());
  } else {
    r.conclude(r.has_plan ? Status::Found : r.status, "", clock.elapsed());
  }
  return r;
}

}  // namespace tilt::plan
