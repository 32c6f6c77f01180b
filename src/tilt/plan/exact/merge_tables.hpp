#pragma once
// Internal to the exact solver (small particles): merge distances of small
// sub-configurations — pairs, triples (with a bitset index for the exact maximum over the
// triples of a configuration), per-axis letter counts, quadruples and, per triple, the
// fourth cells that raise its distance most — and their builds within a memory budget.
// D(S) = the least cost of a word that maps the set of cells S into one cell; every such
// distance of a sub-configuration is a lower bound on the configuration's own.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "tilt/core/limits.hpp"
#include "tilt/plan/exact/automaton.hpp"
#include "tilt/core/huge_pages.hpp"

namespace tilt::plan::exact {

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
  HugeVector<std::uint8_t> triple;
  bool has_triples = false;
  bool saturated = false;
  // Triple index for the exact maximum over all triples: for each pair i < j and level t,
  // the bitset of the cells c with D3(i, j, c) > t (third_row); pmax[i * n + j] = max over
  // c of D3(i, j, c); far_row(i, t) = bitset of the cells j with pmax(i, j) > t. Level-major:
  // the nodes of a search sit at a few levels, and one level of a 150-cell table (268 KB)
  // stays in the cache where the whole table (13 MB) does not.
  HugeVector<std::uint64_t> third;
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

// Per triple a < b < c (index tri3(c) + tri2(b) + a): the fourth cells x with the largest
// D4({a, b, c, x}), largest first, so that the best fourth particle of a configuration is
// usually found in two cache lines instead of one table access per particle (with 20
// cells instead of 42, several times more look-ups fell back to the table).
struct alignas(128) Fourths {
  static constexpr int size = 42;
  std::uint16_t cell[size];
  std::uint8_t value[size];
  std::uint8_t count;
  std::uint8_t unused[1];
};
static_assert(sizeof(Fourths) == 128);

// Largest quadruple table (entries = bytes): n <= 404 free cells. The build holds only the
// table (it finds each BFS level by scanning the table), so 300 cells take 330 MB and 400
// cells 1.05 GB.
constexpr std::uint64_t max_quadruples = 1'100'000'000;

// Quadruple merge distances (same encoding as triples), one byte per quadruple at index
// b4[l] + tri3(k) + tri2(j) + i, with the fourth-cell lists. The bytes are stored in 64-bit
// words: the build's threads update them by compare-and-swap on whole words.
struct Quadruples {
  HugeVector<std::uint64_t> words;
  std::vector<std::uint64_t> b4;
  bool built = false;
  bool saturated = false;
  HugeVector<Fourths> fourths;

  const std::uint8_t* table() const { return reinterpret_cast<const std::uint8_t*>(words.data()); }
  std::uint32_t q4(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) const {  // distinct
    if (a > b) std::swap(a, b);
    if (c > d) std::swap(c, d);
    if (a > c) std::swap(a, c);
    if (b > d) std::swap(b, d);
    if (b > c) std::swap(b, c);
    return table()[b4[static_cast<std::size_t>(d)] + tri3(static_cast<std::uint64_t>(c)) +
                   tri2(static_cast<std::uint64_t>(b)) + static_cast<std::size_t>(a)];
  }
  const Fourths& fourths_of(const std::int32_t* t) const {  // t[0] < t[1] < t[2]
    return fourths[tri3(static_cast<std::uint64_t>(t[2])) + tri2(static_cast<std::uint64_t>(t[1])) +
                   static_cast<std::size_t>(t[0])];
  }
  std::uint32_t dead() const { return saturated ? 256 : 255; }  // values at or above never merge
  std::uint64_t memory_bytes() const {
    return words.capacity() * 8 + b4.capacity() * 8 + fourths.capacity() * sizeof(Fourths);
  }
};

constexpr std::size_t max_axes = 3;  // u/d, l/r, f/b

/// Every table of one search.
struct Tables {
  MergeTables all;                // plain merge distances
  std::vector<MergeTables> axes;  // per axis: the fewest letters of that axis in a merging word
  Quadruples quad;
  std::uint64_t memory_bytes() const {
    std::uint64_t b = all.memory_bytes() + quad.memory_bytes();
    for (const auto& t : axes) b += t.memory_bytes();
    return b;
  }
};

/// What the automaton and its tables hold.
inline std::uint64_t held_bytes(const Automaton& A, const Tables& T) { return A.memory_bytes() + T.memory_bytes(); }

/// Whether a table build must stop: `clock` expired (the search's time limit, the
/// question's deadline or a raised stop flag) or the build's own share, `seconds`
/// absolute on `clock` (0 = none), passed. Builds poll it every few milliseconds, so that
/// a stop flag ends them at once; an unfinished table is dropped (it is not a bound).
inline bool build_over(const Deadline& clock, double seconds) {
  return clock.expired() || (seconds > 0 && clock.elapsed() > seconds);
}

/// Pair distances under T.cost_mask, when the table fits `budget` bytes (0 = no limit);
/// dropped when `clock` expires first.
void build_pairs(const Automaton& A, MergeTables& T, std::uint64_t budget, const Deadline& clock);
/// Triple distances and their index, when they fit `budget`; dropped when build_over
/// first.
void build_triples(const Automaton& A, MergeTables& T, std::uint64_t budget, const Deadline& clock, double seconds);
/// The axis tables, each when it fits a quarter of the memory left (0 = no limit); none
/// when `clock` expires first.
void build_axes(const Automaton& A, Tables& T, std::uint64_t memory_limit, const Deadline& clock);
/// The quadruple table, then the fourth-cell lists (`fourth_cells` per triple), each
/// within the budget that `budget()` gives when it starts; `held` is raised to the most
/// bytes the automaton and tables held at once (a table that was dropped included).
void build_quadruple_bounds(const Automaton& A, Tables& T, const std::function<std::uint64_t()>& budget,
                            const Deadline& clock, double seconds, std::uint64_t& held, int fourth_cells);

/// The plain tables without limits (pairs, triples, the quadruples and their lists of
/// `fourth_cells`), for the tests and benchmarks; the most bytes held at once.
std::uint64_t build_plain_tables(const Automaton& A, Tables& T, int fourth_cells);

}  // namespace tilt::plan::exact
