// The quadruple merge-distance table and the fourth-cell lists (see merge_tables.hpp),
// built on up to four threads.
#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <thread>

#include "tilt/plan/exact/merge_tables.hpp"
#include "tilt/plan/exact/test_hooks.hpp"

namespace tilt::plan::exact {
namespace {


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

// A build's deadline (build_over: `clock` expired, or `seconds` absolute on it passed),
// checked by every thread; once passed it stays passed, so that all threads stop and the
// build is dropped.
class BuildDeadline {
 public:
  BuildDeadline(const Deadline& clock, double seconds) : clock_(clock), seconds_(seconds) {}
  bool past() {
    if (late_.load(std::memory_order_relaxed)) return true;
    if (build_over(clock_, seconds_)) late_.store(true, std::memory_order_relaxed);
    return late_.load(std::memory_order_relaxed);
  }
  /// Whether some thread found the deadline passed (without looking at the clock again).
  bool stopped() const { return late_.load(std::memory_order_relaxed); }

 private:
  const Deadline& clock_;
  double seconds_;
  std::atomic<bool> late_{false};
};

// The byte of entry `index` inside its 64-bit word.
constexpr unsigned byte_shift(std::size_t index) {
  return std::endian::native == std::endian::little ? 8u * (index & 7) : 8u * (7 - (index & 7));
}

// One build of the quadruple table (see build_quads): the seeds, then one BFS level at a
// time, each split over the build threads. A level is not kept in a list: its entries are
// found by scanning the table for their value, so the build holds nothing but the table
// (the lists of the levels took about 10 bytes per quadruple, ten times the table).
class QuadBuild {
 public:
  QuadBuild(const Automaton& A, Tables& T, const Deadline& clock, double seconds, std::uint64_t& held)
      : A_(A), T_(T), Q_(T.quad), deadline_(clock, seconds), held_(held), base_(held_bytes(A, T)),
        threads_(build_threads()) {}

  // Whether the table was completed (else it is dropped).
  bool run() {
    const auto n = static_cast<std::uint64_t>(A_.n);
    Q_.b4.resize(n + 1);
    for (std::uint64_t k = 0; k <= n; ++k) Q_.b4[k] = k >= 4 ? k * (k - 1) * (k - 2) * (k - 3) / 24 : 0;
    Q_.words.assign((Q_.b4[n] + 7) / 8, ~std::uint64_t{0});  // every entry (and the padding) 255
    held_ = std::max(held_, base_ + Q_.words.capacity() * 8);
    seed();
    for (std::uint32_t d = 1; d < 254; ++d) {
      if (deadline_.past()) return drop();
      std::uint64_t left = 0;  // entries at d or above that are still to be expanded
      for (std::uint32_t e = d; e < 254; ++e) left += count_[e];
      if (left == 0) break;
      if (count_[d]) level(d);
    }
    if (deadline_.past()) return drop();
    if (count_[254]) {
      Q_.saturated = true;
      auto* bytes = reinterpret_cast<std::uint8_t*>(Q_.words.data());
      for (std::uint64_t x = 0; x < Q_.b4[n]; ++x)
        if (bytes[x] == 255) bytes[x] = 254;
    }
    return Q_.built = true;
  }

 private:
  bool drop() {
    decltype(Q_.words)().swap(Q_.words);
    return false;
  }
  std::size_t index(const std::int32_t* y) const {  // y ascending
    return Q_.b4[static_cast<std::size_t>(y[3])] + tri3(static_cast<std::uint64_t>(y[2])) +
           tri2(static_cast<std::uint64_t>(y[1])) + static_cast<std::size_t>(y[0]);
  }
  // The distance of i < j < k < l when one command maps it onto at most three cells
  // (inf16 when no command does, or the image never merges).
  std::uint32_t seed_value(std::int32_t i, std::int32_t j, std::int32_t k, std::int32_t l) const {
    const MergeTables& all = T_.all;
    const std::uint32_t dead3 = all.saturated ? 256 : 255;
    std::uint32_t best = inf16;
    for (int a = 0; a < A_.letters; ++a) {
      std::int32_t x[4] = {A_.step(a, i), A_.step(a, j), A_.step(a, k), A_.step(a, l)};
      if (x[0] != x[1] && x[0] != x[2] && x[0] != x[3] && x[1] != x[2] && x[1] != x[3] && x[2] != x[3]) continue;
      std::sort(x, x + 4);
      const int u = static_cast<int>(std::unique(x, x + 4) - x);
      std::uint32_t v;
      if (u == 1) v = 1;
      else if (u == 2) v = all.d(x[0], x[1]) == inf16 ? inf16 : 1u + all.d(x[0], x[1]);
      else if (u == 3) {
        const std::uint32_t tv = all.t3(x[0], x[1], x[2]);
        v = tv >= dead3 ? inf16 : 1u + tv;
      } else continue;
      best = std::min(best, v);
    }
    return best;
  }
  // Whether one command maps two of the cells j, k, l onto one.
  bool collide(std::int32_t j, std::int32_t k, std::int32_t l) const {
    for (int a = 0; a < A_.letters; ++a) {
      const std::int32_t x = A_.step(a, j), y = A_.step(a, k), z = A_.step(a, l);
      if (x == y || x == z || y == z) return true;
    }
    return false;
  }
  // Seeds: thread t takes the largest cells l with l % threads == t (interleaved, so the
  // slices are about equal) and writes only their entries; the counts per value are summed.
  // When no command maps two of j < k < l onto one, only the cells i that some command
  // maps onto the image of j, k or l can make (i, j, k, l) a seed: the preimages of those
  // images (one or two cells each under discrete moves) instead of every i < j.
  void seed() {
    std::vector<std::array<std::uint64_t, 256>> local(threads_);
    auto* bytes = reinterpret_cast<std::uint8_t*>(Q_.words.data());
    const auto n = static_cast<std::size_t>(A_.n);
    run_build_threads(threads_, [&](unsigned t) {
      local[t].fill(0);
      std::vector<std::int32_t> cand;
      auto take = [&](std::int32_t i, std::int32_t j, std::int32_t k, std::int32_t l, std::size_t idx) {
        std::uint32_t best = seed_value(i, j, k, l);
        if (best >= inf16) return;
        if (best > 254) best = 254;
        bytes[idx] = static_cast<std::uint8_t>(best);
        ++local[t][best];
      };
      for (std::int32_t l = 3 + static_cast<std::int32_t>(t); l < A_.n; l += static_cast<std::int32_t>(threads_)) {
        for (std::int32_t k = 2; k < l; ++k) {
          if (deadline_.past()) return;  // a cell l takes up to l^3 / 6 entries: poll per k
          for (std::int32_t j = 1; j < k; ++j) {
            const std::size_t row = Q_.b4[static_cast<std::size_t>(l)] + tri3(static_cast<std::uint64_t>(k)) +
                                    tri2(static_cast<std::uint64_t>(j));  // entry (0, j, k, l)
            if (collide(j, k, l)) {
              for (std::int32_t i = 0; i < j; ++i) take(i, j, k, l, row + static_cast<std::size_t>(i));
              continue;
            }
            cand.clear();
            for (int a = 0; a < A_.letters; ++a) {
              const auto* pb = A_.pre_begin.data() + static_cast<std::size_t>(a) * n;
              for (const std::int32_t c : {j, k, l}) {
                const std::int32_t target = A_.step(a, c);
                for (auto p = pb[target]; p < pb[target + 1]; ++p)
                  if (A_.pre[p] < j) cand.push_back(A_.pre[p]);
              }
            }
            std::sort(cand.begin(), cand.end());
            cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
            for (const std::int32_t i : cand) take(i, j, k, l, row + static_cast<std::size_t>(i));
          }
        }
      }
    });
    for (const auto& c : local)
      for (std::size_t d = 0; d < 256; ++d) count_[d] += c[d];
  }
  // Level d: every entry at d lowers its preimages above d + 1 to d + 1. Thread t scans the
  // blocks of the largest cells l with l % threads == t.
  void level(std::uint32_t d) {
    std::vector<std::uint64_t> lowered(threads_, 0);
    run_build_threads(threads_, [&](unsigned t) {
      Expander ex(*this, d);
      for (std::int32_t l = 3 + static_cast<std::int32_t>(t); l < A_.n; l += static_cast<std::int32_t>(threads_)) {
        if (deadline_.past()) return;
        scan_block(l, d, ex);
      }
      ex.flush();
      lowered[t] = ex.lowered;
    });
    for (auto c : lowered) count_[d + 1] += c;
  }
  // The entries of one BFS level, expanded in chunks with software prefetching: the table
  // is far larger than the caches and every preimage is a random access, so the loads of a
  // chunk are issued together. The updates are relaxed compare-and-swaps of the entry's
  // 64-bit word (threads lower entries of each other's blocks, each only to d + 1).
  struct Expander {
    static constexpr std::size_t chunk = 64;
    QuadBuild& b;
    const std::uint32_t d;
    std::uint64_t lowered = 0;
    std::int32_t y[chunk][4];
    std::size_t size = 0;
    std::vector<std::size_t> pending;
    Expander(QuadBuild& build, std::uint32_t level) : b(build), d(level) {}
    void add(std::int32_t i, std::int32_t j, std::int32_t k, std::int32_t l) {
      y[size][0] = i;
      y[size][1] = j;
      y[size][2] = k;
      y[size][3] = l;
      if (++size == chunk) flush();
    }
    void flush() {
      const auto n = static_cast<std::size_t>(b.A_.n);
      const auto& A = b.A_;
      pending.clear();
      for (std::size_t e = 0; e < size; ++e) {
        const std::int32_t* c = y[e];
        for (int a = 0; a < A.letters; ++a) {
          const auto* pb = A.pre_begin.data() + static_cast<std::size_t>(a) * n;
          for (auto p = pb[c[0]]; p < pb[c[0] + 1]; ++p)
            for (auto q = pb[c[1]]; q < pb[c[1] + 1]; ++q)
              for (auto r = pb[c[2]]; r < pb[c[2] + 1]; ++r)
                for (auto s = pb[c[3]]; s < pb[c[3] + 1]; ++s) {
                  std::int32_t z[4] = {A.pre[p], A.pre[q], A.pre[r], A.pre[s]};
                  sort4(z);
                  const std::size_t qi = b.index(z);
                  __builtin_prefetch(b.Q_.words.data() + (qi >> 3), 1);
                  pending.push_back(qi);
                }
        }
      }
      size = 0;
      for (const std::size_t qi : pending) {
        std::atomic_ref<std::uint64_t> word(b.Q_.words[qi >> 3]);
        const unsigned sh = byte_shift(qi);
        std::uint64_t cur = word.load(std::memory_order_relaxed);
        while (((cur >> sh) & 0xFF) > d + 1) {
          const std::uint64_t next = (cur & ~(std::uint64_t{0xFF} << sh)) | (std::uint64_t{d + 1} << sh);
          if (word.compare_exchange_weak(cur, next, std::memory_order_relaxed)) {
            ++lowered;
            break;
          }
        }
      }
    }
  };
  // The entries at d of cell l's block (the quadruples i < j < k < l), found eight at a
  // time: a byte of x ^ (d * 0x01..01) is zero where x has d.
  void scan_block(std::int32_t l, std::uint32_t d, Expander& ex) {
    const std::size_t lo = Q_.b4[static_cast<std::size_t>(l)], hi = Q_.b4[static_cast<std::size_t>(l) + 1];
    constexpr std::uint64_t ones = 0x0101010101010101ull, low7 = 0x7F7F7F7F7F7F7F7Full;
    const std::uint64_t pattern = ones * d;
    std::int32_t k = 2, j = 1;  // the row (k, j) of the last entry found: entries come in order
    std::size_t row = lo;       // the index of entry (0, j, k, l)
    for (std::size_t w = lo >> 3; w <= (hi - 1) >> 3; ++w) {
      if ((w & 4095) == 0 && deadline_.past()) return;
      const std::uint64_t x = std::atomic_ref<std::uint64_t>(Q_.words[w]).load(std::memory_order_relaxed) ^ pattern;
      std::uint64_t zero = ~(((x & low7) + low7) | x | low7);  // 0x80 in each zero byte
      while (zero) {
        const unsigned bit = static_cast<unsigned>(std::countr_zero(zero));
        zero &= zero - 1;
        const unsigned in_word = std::endian::native == std::endian::little ? bit >> 3 : 7 - (bit >> 3);
        const std::size_t idx = (w << 3) + in_word;
        if (idx < lo || idx >= hi) continue;
        // Advance the row to the entry: rows (j, k) have j entries each.
        while (idx >= row + static_cast<std::size_t>(j)) {
          row += static_cast<std::size_t>(j);
          if (++j == k) {
            j = 1;
            ++k;
          }
        }
        ex.add(static_cast<std::int32_t>(idx - row), j, k, l);
      }
    }
  }

  const Automaton& A_;
  Tables& T_;
  Quadruples& Q_;
  BuildDeadline deadline_;
  std::uint64_t& held_;
  const std::uint64_t base_;  // what the automaton and tables held before
  const unsigned threads_;
  std::array<std::uint64_t, 256> count_{};  // entries set to each value (a race may count one twice)
};

// Quadruple merge distances, built like the triples (seeds: quadruples that one command
// maps onto at most three cells; then a backward BFS over preimages, level by level).
// Only for worlds where the table fits the memory budget. Both the seeding and each BFS
// level are split over the machine's cores (up to four threads): each thread seeds its own
// slice of the table, and the BFS updates are relaxed compare-and-swaps.
// `seconds`: absolute deadline on `clock` (0 = none), checked with `clock` itself
// (build_over) by every thread every 4096 words scanned and per seeded cell pair; an
// unfinished table is dropped.
// `held`: raised to the most bytes the build held at once, so that the caller's peak
// includes a table that was dropped.
void build_quads(const Automaton& A, Tables& T, std::uint64_t memory_limit, const Deadline& clock, double seconds,
                 std::uint64_t& held) {
  if (!T.all.has_triples || A.n < 4) return;
  const auto n = static_cast<std::uint64_t>(A.n);
  const std::uint64_t count = n * (n - 1) * (n - 2) * (n - 3) / 24;
  const std::uint64_t bytes = count + (std::uint64_t{1} << 20);  // the table and the threads' chunks
  if (count > max_quadruples || (memory_limit && held_bytes(A, T) + bytes > memory_limit)) return;
  QuadBuild(A, T, clock, seconds, held).run();
}

// The fourth-cell lists (Automaton::fourths) once the quadruple table exists, when they
// fit `memory_limit` (128 bytes a triple: 70 MB for 150 cells, 570 MB for 300), on up to
// four threads; dropped when the deadline passes before they are complete.
// The values of every fourth cell x for the triples a < b < c of one pair b < c, all a
// at once, read in the table's order (consecutive a are consecutive entries):
// val[a * n + x] = D4({a, b, c, x}) (0 for x in the triple).
void fourth_values(const Automaton& A, const Quadruples& Q, std::uint64_t ub, std::uint64_t uc,
                   std::vector<std::uint8_t>& val) {
  const auto n = static_cast<std::uint64_t>(A.n);
  val.assign(ub * n, 0);
  for (std::uint64_t x = 0; x < n; ++x) {
    if (x == ub || x == uc) continue;
    std::uint8_t* out = val.data() + x;
    if (x > uc) {
      const std::uint8_t* q = Q.table() + Q.b4[x] + tri3(uc) + tri2(ub);
      for (std::uint64_t a = 0; a < ub; ++a) out[a * n] = q[a];
    } else if (x > ub) {
      const std::uint8_t* q = Q.table() + Q.b4[uc] + tri3(x) + tri2(ub);
      for (std::uint64_t a = 0; a < ub; ++a) out[a * n] = q[a];
    } else {  // x < b: (x, a, b, c) for a > x, (a, x, b, c) for a < x
      const std::uint64_t top = Q.b4[uc] + tri3(ub);
      for (std::uint64_t a = 0; a < x; ++a) out[a * n] = Q.table()[top + tri2(x) + a];
      for (std::uint64_t a = x + 1; a < ub; ++a) out[a * n] = Q.table()[top + tri2(a) + x];
    }
  }
}

// One list from the n values v of a triple: counting selection of the k largest values,
// ties to the larger cell (best_fourth's fall-back breaks ties the same way), in value order.
void select_fourths(const std::uint8_t* v, std::uint64_t n, std::size_t list_size, Fourths& f) {
  std::uint8_t top = 0;  // the largest value (the three cells' own entries are 0)
  for (std::uint64_t x = 0; x < n; ++x) top = std::max(top, v[x]);
  // Two histograms (alternate cells): consecutive increments of one counter wait on each
  // other. The three cells' own zero entries are counted too; the cut never reaches 0
  // (every D4 is at least 1 and k <= n - 3), so they are never listed.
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
  std::uint16_t cell[Fourths::size + 1];
  std::uint8_t value[Fourths::size + 1];
  for (std::uint64_t x = n; x-- > 0;) {
    const std::uint8_t vx = v[x];
    const std::size_t idx = vx >= cut ? vx : 0;
    const std::uint32_t e = offset[idx];
    const std::size_t slot = e < k ? e : k;
    cell[slot] = static_cast<std::uint16_t>(x);
    value[slot] = vx;
    offset[idx] = e + (e < k);
  }
  f.count = static_cast<std::uint8_t>(k);
  std::copy(cell, cell + k, f.cell);
  std::copy(value, value + k, f.value);
}

// The fourth-cell lists once the quadruple table exists, when they fit `memory_limit`
// (128 bytes a triple), on up to four threads; dropped when the deadline passes before
// they are complete.
void build_fourths(const Automaton& A, Tables& T, std::uint64_t memory_limit, const Deadline& clock, double seconds,
                   int fourth_cells) {
  const auto n = static_cast<std::uint64_t>(A.n);
  const std::uint64_t triples = n * (n - 1) * (n - 2) / 6;
  if (!T.quad.built || n < 8 || fourth_cells <= 0 ||
      (memory_limit && held_bytes(A, T) + triples * sizeof(Fourths) > memory_limit))
    return;
  const auto list_size = static_cast<std::size_t>(std::min(fourth_cells, Fourths::size));
  T.quad.fourths.resize(triples);
  const unsigned threads = build_threads();
  BuildDeadline deadline(clock, seconds);
  run_build_threads(threads, [&](unsigned t) {
    std::vector<std::uint8_t> val;
    for (std::int32_t c = 2 + static_cast<std::int32_t>(t); c < A.n; c += static_cast<std::int32_t>(threads)) {
      const auto uc = static_cast<std::uint64_t>(c);
      for (std::uint64_t ub = 1; ub < uc; ++ub) {
        if (deadline.past()) return;  // a pair b < c takes n * b steps: poll per pair
        fourth_values(A, T.quad, ub, uc, val);
        for (std::uint64_t a = 0; a < ub; ++a)
          select_fourths(val.data() + a * n, n, list_size, T.quad.fourths[tri3(uc) + tri2(ub) + a]);
      }
    }
  });
  if (deadline.stopped()) decltype(T.quad.fourths)().swap(T.quad.fourths);  // unfinished: not used
}

// The disagreements of one triple's list with the table (see fourth_list_errors).
long list_errors(const Automaton& A, const Quadruples& Q, const std::int32_t* t, int fourth_cells) {
  const std::int32_t a = t[0], b = t[1], c = t[2];
  const Fourths& f = Q.fourths_of(t);
  long errors = 0;
  const int want = std::min(std::min(fourth_cells, Fourths::size), A.n - 3);
  if (f.count != want) ++errors;
  std::vector<bool> listed(static_cast<std::size_t>(A.n), false);
  for (int e = 0; e < f.count; ++e) {
    const std::int32_t x = f.cell[e];
    if (x == a || x == b || x == c || x >= A.n || listed[static_cast<std::size_t>(x)]) {
      ++errors;
      continue;
    }
    listed[static_cast<std::size_t>(x)] = true;
    if (f.value[e] != Q.q4(a, b, c, x)) ++errors;
    if (e > 0 && (f.value[e] > f.value[e - 1] || (f.value[e] == f.value[e - 1] && x > f.cell[e - 1]))) ++errors;
  }
  // No unlisted cell beats the list, nor ties with its last value from a larger cell.
  const std::uint32_t last = f.count ? f.value[f.count - 1] : 0;
  const std::int32_t last_cell = f.count ? f.cell[f.count - 1] : -1;
  for (std::int32_t x = 0; x < A.n; ++x) {
    if (x == a || x == b || x == c || listed[static_cast<std::size_t>(x)]) continue;
    const std::uint32_t v = Q.q4(a, b, c, x);
    if (v > last || (v == last && x > last_cell)) ++errors;
  }
  return errors;
}

}  // namespace

void build_quadruple_bounds(const Automaton& A, Tables& T, const std::function<std::uint64_t()>& budget,
                            const Deadline& clock, double seconds, std::uint64_t& held, int fourth_cells) {
  build_quads(A, T, budget(), clock, seconds, held);
  build_fourths(A, T, budget(), clock, seconds, fourth_cells);
}

std::uint64_t build_plain_tables(const Automaton& A, Tables& T, int fourth_cells) {
  T.all.cost_mask = (1u << A.letters) - 1;
  const Deadline clock(0);
  build_pairs(A, T.all, 0, clock);
  build_triples(A, T.all, 0, clock, 0);
  std::uint64_t held = 0;
  build_quadruple_bounds(A, T, [] { return std::uint64_t{0}; }, clock, 0, held, fourth_cells);
  return std::max(held, held_bytes(A, T));
}

}  // namespace tilt::plan::exact

namespace tilt::plan::detail {

long fourth_list_errors(const Engine& engine, int fourth_cells) {
  using namespace exact;
  if (engine.model().size != ParticleSize::Small) return -1;
  const Automaton A = build_automaton(engine);
  Tables T;
  build_plain_tables(A, T, fourth_cells);
  if (T.quad.fourths.empty()) return -1;
  long errors = 0;
  for (std::int32_t c = 2; c < A.n; ++c)
    for (std::int32_t b = 1; b < c; ++b)
      for (std::int32_t a = 0; a < b; ++a) {
        const std::int32_t t[3] = {a, b, c};
        errors += list_errors(A, T.quad, t, fourth_cells);
      }
  return errors;
}

std::vector<std::uint8_t> quadruple_table(const Engine& engine) {
  using namespace exact;
  if (engine.model().size != ParticleSize::Small) return {};
  const Automaton A = build_automaton(engine);
  Tables T;
  build_plain_tables(A, T, 0);
  if (!T.quad.built) return {};
  return std::vector<std::uint8_t>(T.quad.table(), T.quad.table() + T.quad.b4[static_cast<std::size_t>(A.n)]);
}

}  // namespace tilt::plan::detail
