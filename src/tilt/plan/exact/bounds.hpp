#pragma once
// Internal to the exact solver (small particles): lower bounds on the commands that
// collect a configuration, from the merge-distance tables. Every part is a maximum over
// merge distances of sub-configurations (or a sum of such maxima over the axes), hence
// admissible; the maximum over all triples and the axis sum are also consistent.
// Witness quadruples (the worst quadruple a bound found) are carried from a node to its
// children, whose bound starts its quadruple search from their images.
#include <cstdint>
#include <vector>

#include "tilt/plan/exact/merge_tables.hpp"

namespace tilt::plan::exact {

/// What lower_bound() is asked about one configuration.
struct BoundQuery {
  const std::vector<std::int32_t>& cells;  ///< its cells, ascending dense indices
  const std::uint64_t* bits;               ///< the same set as a bitset
  std::uint32_t triple_floor = 0;          ///< known to hold for the triple maximum alone
  std::uint32_t known = 0;                 ///< known to hold for the whole bound (e.g. the parent's minus one)
  const std::int32_t* witnesses = nullptr; ///< `witness_count` quadruples (4 cells each, the first -1 when absent)
  int witness_count = 0;
  std::uint32_t enough = inf16;            ///< the scans may stop once the bound reaches it
};

/// A lower bound with what it found.
struct Bound {
  std::uint32_t h = 0;       ///< the bound; inf16 when some pair or triple never merges
  std::uint32_t triple = 0;  ///< the triple maximum (or the floor, when the triples were not scanned)
  std::int32_t witness[4] = {-1, -1, -1, -1};  ///< the worst quadruple found (-1: none)
};

/// The plain merge distances: the triple maximum, then the quadruples when their table
/// exists; and, when a cell is asked for, the distance of every particle to it.
Bound lower_bound(const Automaton& A, const Tables& T, const BoundQuery& q);

/// Axis bound: per axis, the fewest commands of that axis that merge some pair of the
/// configuration, summed over the axes. `floor` holds per-axis values known to hold (null:
/// none); the per-axis maxima go to `out` (T.axes.size() entries).
std::uint32_t axis_bound(const Tables& T, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
                         const std::uint8_t* floor, std::uint8_t* out);

/// A child's per-axis floors: the parent's maxima, minus one on the axis of command a.
void axis_floors(const Tables& T, const std::uint8_t* parent, int a, std::uint8_t (&floor)[max_axes]);

/// A witness quadruple travels packed in 64 bits (4 x 16; all ones = none).
constexpr std::uint64_t no_witness = ~std::uint64_t{0};
std::uint64_t pack_witness(const std::int32_t* w);
void unpack_witness(std::uint64_t packed, std::int32_t* out);
/// The image under letter a of a packed witness, unpacked; out[0] = -1 when there is none
/// or two of its cells merged (then it is no longer a quadruple).
void witness_image(const Automaton& A, int a, std::uint64_t packed, std::int32_t* out);

/// A search node's full scan: its bound and its two witnesses for the children — the worst
/// quadruple found and the better of the two inherited ones that is not the same set.
struct Scan {
  bool done = false;
  std::uint32_t h = 0, t = 0;
  std::int32_t worst[4] = {-1, -1, -1, -1};
  std::int32_t kept[4] = {-1, -1, -1, -1};
};
/// lower_bound() from the triple floor and the known bound, stopping at `enough`, seeded
/// by the two inherited witnesses `win` (8 cells).
Scan full_scan(const Automaton& A, const Tables& T, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
               std::uint32_t triple_floor, std::uint32_t known, const std::int32_t* win, std::uint32_t enough);

}  // namespace tilt::plan::exact
