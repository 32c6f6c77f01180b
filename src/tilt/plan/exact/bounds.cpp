// Lower bounds of the exact solver (see bounds.hpp).
#include "tilt/plan/exact/bounds.hpp"
#include "tilt/plan/exact/sub_swarms.hpp"

#include <algorithm>
#include <bit>
#include <utility>

namespace tilt::plan::exact {
namespace {

// The pair (wi, wj) of the worst triple found by a scan (n when none raised the bound).
struct Worst {
  std::size_t i, j;
};

// The exact triple maximum from the triple index: for each pair whose worst triple beats
// h, the threshold bitsets say whether a third cell of the configuration does.
std::uint32_t indexed_triples(const MergeTables& T, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
                              std::uint32_t h, Worst& worst, std::uint32_t enough) {
  const std::size_t n = T.n, m = cells.size(), W = T.words;
  const std::uint32_t dead = T.saturated ? 256 : 255;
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
          worst = {i, j};
        }
        if (h >= dead) return inf16;
        if (h >= enough) return h;
      }
    }
  }
  return h;
}

// The exact pair maximum from the pair index (the axis tables keep no triples). A cell
// with no partner above level t has none above any higher level either.
std::uint32_t indexed_pairs(const MergeTables& T, const std::uint64_t* bits, std::uint32_t h) {
  const std::size_t n = T.n, W = T.words;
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

// Without an index: the worst pair; then every triple of a small configuration, else the
// worst pair with every third particle.
std::uint32_t scanned_triples(const MergeTables& T, const std::vector<std::int32_t>& cells, std::uint32_t h) {
  const std::size_t n = T.n, m = cells.size();
  const std::uint32_t dead = T.saturated ? 256 : 255;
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
  auto raise = [&](std::uint32_t v) {
    if (v <= h) return true;
    if (v >= dead) return false;
    h = v;
    return true;
  };
  if (m <= 14) {
    for (std::size_t i = 0; i + 2 < m; ++i)
      for (std::size_t j = i + 1; j + 1 < m; ++j)
        for (std::size_t k = j + 1; k < m; ++k)
          if (!raise(T.t3(cells[i], cells[j], cells[k]))) return inf16;
    return h;
  }
  if (wa >= 0)
    for (auto c : cells)
      if (c != wa && c != wb && !raise(T.t3(wa, wb, c))) return inf16;
  return h;
}

// Raises h to the maximum merge distance (under T) over the pairs and triples of the
// configuration, or returns inf16 when one of them never merges: exact with the triple
// index; without it see scanned_triples; without triples, the worst pair. The pair of the
// worst triple is reported when the index raised h (else n).
std::uint32_t triple_scan(const MergeTables& T, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
                          std::uint32_t h, Worst& worst, std::uint32_t enough = inf16) {
  worst = {T.n, T.n};
  const std::size_t m = cells.size();
  if (!T.has_pairs || m < 2) return h;
  if (m == 2) {
    const std::uint32_t v = T.d(cells[0], cells[1]);
    return v == inf16 ? inf16 : std::max(h, v);
  }
  if (T.has_triples && !T.third.empty()) return indexed_triples(T, cells, bits, h, worst, enough);
  if (!T.pair_far.empty()) return indexed_pairs(T, bits, h);
  return scanned_triples(T, cells, h);
}

// The best fourth particle for the triple a < b < c of a configuration: the largest
// D4({a, b, c, x}) over its other particles x, when it is above `floor`; {0, -1} otherwise.
// From the triple's fourth-cell list (two cache lines) unless every listed cell is outside
// the configuration and could still beat `floor`; then one table access per particle.
std::pair<std::uint32_t, std::int32_t> best_fourth(const Automaton& A, const Quadruples& Q,
                                                   const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
                                                   const std::int32_t* t, std::uint32_t floor) {
  const Fourths& f = Q.fourths_of(t);
  for (int e = 0; e < f.count; ++e) {
    if (f.value[e] <= floor) return {0, -1};
    const std::int32_t x = f.cell[e];
    if ((bits[x >> 6] >> (x & 63)) & 1u) return {f.value[e], x};
  }
  if (f.count + 3 == A.n) return {0, -1};  // the list holds every other cell
  std::pair<std::uint32_t, std::int32_t> best{0, -1};
  for (auto x : cells) {  // ties to the larger cell, as in the lists
    if (x == t[0] || x == t[1] || x == t[2]) continue;
    const std::uint32_t v = Q.q4(t[0], t[1], t[2], x);
    if (v > floor && v >= best.first) best = {v, x};
  }
  return best;
}

// The quadruple part of the bound over one configuration: h so far and the worst
// quadruple found (for the children), raised by take().
class QuadSearch {
 public:
  QuadSearch(const Automaton& A, const Quadruples& Q, const std::vector<std::int32_t>& cells,
             const std::uint64_t* bits, std::uint32_t h, std::uint32_t enough, std::int32_t* witness_out)
      : A_(A), Q_(Q), cells_(cells), bits_(bits), h_(h), enough_(enough), out_(witness_out) {}

  std::uint32_t result() const { return h_ >= Q_.dead() ? inf16 : h_; }

  // Every quadruple of a small configuration.
  void all() {
    const auto& c = cells_;
    const std::size_t m = c.size();
    for (std::size_t a = 0; a + 3 < m; ++a)
      for (std::size_t b = a + 1; b + 2 < m; ++b)
        for (std::size_t x = b + 1; x + 1 < m; ++x)
          for (std::size_t d = x + 1; d < m; ++d) take(c[a], c[b], c[x], c[d], Q_.q4(c[a], c[b], c[x], c[d]));
  }

  // With the fourth-cell lists: a local search from each witness and from the worst
  // triple (ti < 0 when unknown) with its best fourth particle.
  void climb_from(const std::int32_t* witnesses, int count, std::int32_t ti, std::int32_t tj, std::int32_t tk) {
    for (int w = 0; w < count && h_ < enough_; ++w) {
      if (witnesses[4 * w] < 0) continue;
      std::int32_t q[4];
      std::copy(witnesses + 4 * w, witnesses + 4 * w + 4, q);
      climb(q, Q_.q4(q[0], q[1], q[2], q[3]));
    }
    if (ti < 0 || h_ >= enough_) return;
    std::int32_t q[4] = {ti, tj, tk, -1};
    std::sort(q, q + 3);
    const auto [u, x] = best_fourth(A_, Q_, cells_, bits_, q, 0);
    if (x < 0) return;
    q[3] = x;
    climb(q, u);
  }

  // Without the lists: the witnesses, and the worst triple with every fourth particle.
  void scan_from(const std::int32_t* witnesses, int count, std::int32_t ti, std::int32_t tj, std::int32_t tk) {
    for (int w = 0; w < count; ++w) {
      const std::int32_t* q = witnesses + 4 * w;
      if (q[0] >= 0) take(q[0], q[1], q[2], q[3], Q_.q4(q[0], q[1], q[2], q[3]));
    }
    if (ti < 0) return;
    for (auto x : cells_) {
      if (h_ >= enough_) break;
      if (x != ti && x != tj && x != tk) take(ti, tj, tk, x, Q_.q4(ti, tj, tk, x));
    }
  }

 private:
  void take(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d, std::uint32_t v) {
    h_ = std::max(h_, v);
    if (v > worst_ || out_[0] < 0) {
      worst_ = v;
      out_[0] = a;
      out_[1] = b;
      out_[2] = c;
      out_[3] = d;
    }
  }
  // Replace one cell of quadruple q (distance v) by the best fourth particle of the other
  // three while that raises its distance.
  void climb(std::int32_t* q, std::uint32_t v) {
    take(q[0], q[1], q[2], q[3], v);
    for (int round = 0; round < 8 && h_ < enough_ && v < Q_.dead(); ++round) {
      std::uint32_t best = v;
      std::int32_t next[4];
      // The four sub-triples' lists are random accesses: fetch them all first.
      std::int32_t sub[4][3];
      for (int drop = 0; drop < 4; ++drop) {
        for (int y = 0, z = 0; y < 4; ++y)
          if (y != drop) sub[drop][z++] = q[y];
        std::sort(sub[drop], sub[drop] + 3);
        const Fourths* f = &Q_.fourths_of(sub[drop]);
        __builtin_prefetch(f);
        __builtin_prefetch(reinterpret_cast<const char*>(f) + 64);
      }
      for (int drop = 0; drop < 4; ++drop) {
        const std::int32_t* t = sub[drop];
        const auto [u, x] = best_fourth(A_, Q_, cells_, bits_, t, best);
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
  }

  const Automaton& A_;
  const Quadruples& Q_;
  const std::vector<std::int32_t>& cells_;
  const std::uint64_t* bits_;
  std::uint32_t h_, enough_;
  std::int32_t* out_;
  std::uint32_t worst_ = 0;  // the distance of the worst quadruple found
};

// The third particle of the worst triple: a cell of the configuration above level t - 1
// of the pair's threshold bitsets (-1 when none was reported).
std::int32_t third_of(const Tables& T, const std::uint64_t* bits, Worst w, std::uint32_t t) {
  if (w.i >= T.all.n || t == 0) return -1;
  const std::uint64_t* row = T.all.third_row(w.i, w.j, t - 1);
  for (std::size_t k = 0; k < T.all.words; ++k)
    if (row[k] & bits[k]) return static_cast<std::int32_t>((k << 6) + static_cast<std::size_t>(std::countr_zero(row[k] & bits[k])));
  return -1;
}

// Whether two quadruples (cells in any order; -1 = none) are the same set.
bool same_quadruple(const std::int32_t* p, const std::int32_t* q) {
  if (p[0] < 0 || q[0] < 0) return false;
  for (int x = 0; x < 4; ++x)
    if (std::find(q, q + 4, p[x]) == q + 4) return false;
  return true;
}

// Of the two inherited witnesses `in` (8 cells), the one with the larger quadruple
// distance that is not the worst quadruple the scan found; kept[0] = -1 when there is none.
void second_witness(const Quadruples& Q, const std::int32_t* in, const std::int32_t* worst, std::int32_t* kept) {
  std::uint32_t best = 0;
  kept[0] = -1;
  for (int x = 0; x < 2; ++x) {
    const std::int32_t* q = in + 4 * x;
    if (q[0] < 0 || same_quadruple(q, worst)) continue;
    const std::uint32_t v = Q.q4(q[0], q[1], q[2], q[3]);
    if (kept[0] < 0 || v > best) {
      best = v;
      std::copy(q, q + 4, kept);
    }
  }
}

}  // namespace

Bound lower_bound(const Automaton& A, const Tables& T, const BoundQuery& q) {
  Bound out;
  const auto& cells = q.cells;
  bool climb = !T.quad.fourths.empty() && cells.size() > 8;
  if (climb) {
    climb = false;
    for (int x = 0; x < q.witness_count; ++x) climb = climb || q.witnesses[4 * x] >= 0;
  }
  // With the fourth-cell lists and a witness to climb from, the triple scan is skipped: it
  // rarely raised the bound above `known` and was there to find a triple to start the
  // quadruples from. Otherwise it starts from its own floor (the parent's triple maximum
  // minus one), not from `known`: started higher it would often raise nothing and so find
  // no worst triple to seed the quadruple bound (then the search takes several times more
  // nodes).
  Worst worst{T.all.n, T.all.n};
  const std::uint32_t t = climb ? q.triple_floor : triple_scan(T.all, cells, q.bits, q.triple_floor, worst, q.enough);
  out.triple = t;
  if (t == inf16) {
    out.h = inf16;
    return out;
  }
  std::uint32_t h = std::max(q.known, t);
  out.h = h;
  if (h >= q.enough) return out;
  if (A.cell >= 0)
    for (auto c : cells) h = std::max<std::uint32_t>(h, A.to_cell[static_cast<std::size_t>(c)]);
  out.h = h;
  if (!T.quad.built || cells.size() < 4) return out;
  const std::int32_t wk = third_of(T, q.bits, worst, t);
  const std::int32_t ti = wk >= 0 ? static_cast<std::int32_t>(worst.i) : -1, tj = static_cast<std::int32_t>(worst.j);
  QuadSearch quads(A, T.quad, cells, q.bits, h, q.enough, out.witness);
  if (cells.size() <= 8) quads.all();
  else if (!T.quad.fourths.empty()) quads.climb_from(q.witnesses, q.witness_count, ti, tj, wk);
  else quads.scan_from(q.witnesses, q.witness_count, ti, tj, wk);
  out.h = quads.result();
  return out;
}

// For an axis (u/d, l/r or f/b), D_X(S) is the fewest letters of that axis in any word
// that maps S into one cell (tables built with those letters costing one and the others
// nothing). A collecting word maps every sub-configuration into one cell, so it holds at
// least max over pairs P of the configuration of D_X(P) letters of axis X, and its length
// is at least the sum of these maxima over the axes. Example (discrete moves): one pair
// needing 20 vertical moves and another needing 15 horizontal ones force 35 commands,
// while each pair alone merges in about 25. (Every other partition of the letters was
// tried on random polyominoes; the axis partition gave the maximum in all but a handful
// of configurations.) Consistent: a command lowers its own axis's maximum by at most one
// and the others' not at all.
std::uint32_t axis_bound(const Tables& T, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
                         const std::uint8_t* floor, std::uint8_t* out) {
  std::uint32_t sum = 0;
  for (std::size_t x = 0; x < T.axes.size(); ++x) {
    Worst worst{};
    std::uint32_t v = triple_scan(T.axes[x], cells, bits, floor ? floor[x] : 0, worst);
    if (v == inf16) v = 0;  // never merges: the plain bound reports it
    v = std::min<std::uint32_t>(v, 254);
    out[x] = static_cast<std::uint8_t>(v);
    sum += v;
  }
  return sum;
}

void axis_floors(const Tables& T, const std::uint8_t* parent, int a, std::uint8_t (&floor)[max_axes]) {
  for (std::size_t x = 0; x < max_axes && x < T.axes.size(); ++x)
    floor[x] = static_cast<std::uint8_t>(parent[x] - ((T.axes[x].cost_mask >> a & 1u) && parent[x] > 0 ? 1 : 0));
}

std::uint64_t pack_witness(const std::int32_t* w) {
  if (w[0] < 0) return no_witness;
  return static_cast<std::uint64_t>(w[0]) | static_cast<std::uint64_t>(w[1]) << 16 |
         static_cast<std::uint64_t>(w[2]) << 32 | static_cast<std::uint64_t>(w[3]) << 48;
}

void unpack_witness(std::uint64_t packed, std::int32_t* out) {
  for (int k = 0; k < 4; ++k)
    out[k] = packed == no_witness ? -1 : static_cast<std::int32_t>((packed >> (16 * k)) & 0xFFFF);
}

void witness_image(const Automaton& A, int a, std::uint64_t packed, std::int32_t* out) {
  out[0] = out[1] = out[2] = out[3] = -1;
  if (packed == no_witness) return;
  for (int k = 0; k < 4; ++k) out[k] = A.step(a, static_cast<std::int32_t>((packed >> (16 * k)) & 0xFFFF));
  for (int x = 0; x < 4; ++x)
    for (int y = x + 1; y < 4; ++y)
      if (out[x] == out[y]) out[0] = -1;
}

Scan full_scan(const Automaton& A, const Tables& T, const std::vector<std::int32_t>& cells, const std::uint64_t* bits,
               std::uint32_t triple_floor, std::uint32_t known, const std::int32_t* win, std::uint32_t enough) {
  Scan sc;
  sc.done = true;
  const Bound b = lower_bound(A, T,
                              {.cells = cells, .bits = bits, .triple_floor = triple_floor, .known = known,
                               .witnesses = win, .witness_count = 2, .enough = enough});
  sc.h = b.h;
  sc.t = b.triple;
  std::copy(b.witness, b.witness + 4, sc.worst);
  second_witness(T.quad, win, sc.worst, sc.kept);
  return sc;
}

}  // namespace tilt::plan::exact

// ---- sub-swarms (sub_swarms.hpp) ----

namespace tilt::plan::exact {

std::size_t SubSwarms::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (int x = 0; x < max_size; x += 4) {
    std::uint64_t w = 0;
    for (int y = 0; y < 4; ++y) w |= static_cast<std::uint64_t>(k[static_cast<std::size_t>(x + y)]) << (16 * y);
    h = (h ^ w) * 0xBF58476D1CE4E5B9ull;
    h ^= h >> 31;
  }
  return static_cast<std::size_t>(h);
}

SubSwarms::SubSwarms(const Automaton& A, const Tables& T, std::uint64_t node_budget, unsigned lanes,
                     std::size_t max_entries)
    : A_(A), T_(T), budget_(std::max<std::uint64_t>(1, node_budget)), max_entries_(max_entries),
      lanes_(std::max(1u, lanes)) {}

std::uint32_t SubSwarms::table_bound(const Key& s, int k) const {
  if (k <= 1) return 0;
  const MergeTables& P = T_.all;
  std::uint32_t h = 0;
  if (k >= 4 && T_.quad.built) {
    const std::uint32_t dead = T_.quad.dead();
    for (int a = 0; a + 3 < k; ++a)
      for (int b = a + 1; b + 2 < k; ++b)
        for (int c = b + 1; c + 1 < k; ++c)
          for (int d = c + 1; d < k; ++d) {
            const std::uint32_t v = T_.quad.q4(s[a], s[b], s[c], s[d]);
            if (v >= dead) return inf16;
            h = std::max(h, v);
          }
  } else if (k >= 3 && P.has_triples) {
    const std::uint32_t dead = P.saturated ? 256 : 255;
    for (int a = 0; a + 2 < k; ++a)
      for (int b = a + 1; b + 1 < k; ++b)
        for (int c = b + 1; c < k; ++c) {
          const std::uint32_t v = P.t3(s[a], s[b], s[c]);
          if (v >= dead) return inf16;
          h = std::max(h, v);
        }
  } else if (P.has_pairs) {
    for (int a = 0; a + 1 < k; ++a)
      for (int b = a + 1; b < k; ++b) {
        const std::uint32_t v = P.d(s[a], s[b]);
        if (v == inf16) return inf16;
        h = std::max(h, v);
      }
  }
  std::uint32_t sum = 0;  // the axis bound over the sub-swarm's pairs (see axis_bound)
  for (const MergeTables& X : T_.axes) {
    std::uint32_t most = 0;
    for (int a = 0; a + 1 < k; ++a)
      for (int b = a + 1; b < k; ++b)
        if (const std::uint32_t v = X.d(s[a], s[b]); v != inf16) most = std::max(most, v);
    sum += most;
  }
  return std::max(h, sum);
}

SubSwarms::Key SubSwarms::image(const Key& s, int k, int a, int& kout) const {
  Key out;
  out.fill(0xFFFF);
  int m = 0;
  for (int x = 0; x < k; ++x) {
    const auto c = static_cast<std::uint16_t>(A_.step(a, s[x]));
    int y = m;  // insertion into the ascending prefix, dropping merged particles
    while (y > 0 && out[y - 1] > c) --y;
    if (y > 0 && out[y - 1] == c) continue;
    for (int z = m; z > y; --z) out[z] = out[z - 1];
    out[y] = c;
    ++m;
  }
  kout = m;
  return out;
}

const SubSwarms::Entry* SubSwarms::cached(const Key& s) const { return cache_.find(s); }

std::uint32_t SubSwarms::bound(unsigned lane, const std::int32_t* cells, int k, std::uint32_t target, Log& log) {
  Lane& L = lanes_[lane];
  ++L.stats.queries;
  if (k <= 1) return 0;
  Key s;
  s.fill(0xFFFF);
  for (int x = 0; x < k; ++x) s[x] = static_cast<std::uint16_t>(cells[x]);
  Entry e;
  if (const Entry* c = cached(s)) {
    if (c->exact || c->lb >= target || c->spent) {
      ++L.stats.cached;
      return c->lb;
    }
    e.lb = c->lb;
  }
  const std::uint32_t lb = search(L, s, k, target, e, log);
  log.emplace_back(s, e);
  return lb;
}

void SubSwarms::commit(const Log& log) {
  for (const auto& [s, e] : log) {
    if (cache_.size() >= max_entries_) cache_.clear();
    Entry& cur = *cache_.try_emplace(s, Entry{}).first;
    if (cur.exact) continue;
    if (e.exact) {
      cur = e;
      continue;
    }
    if (e.lb > cur.lb) cur.lb = e.lb;
    cur.spent = cur.spent || e.spent;
  }
}

// A* over the sub-swarm's configurations (ascending cell arrays), LIFO inside a bucket of
// f = g + h, with h = the table bound, the cache's bound and the parent's h minus one (all
// admissible, so the smallest open f is a lower bound whenever the search stops). `out`
// comes in with the cache's bound of the root.
std::uint32_t SubSwarms::search(Lane& L, const Key& root, int k, std::uint32_t target, Entry& out, Log& log) const {
  ++L.stats.searches;
  L.node.clear();
  L.size.clear();
  L.g.clear();
  L.h.clear();
  L.parent.clear();
  L.index.clear();
  for (auto& b : L.open) b.clear();
  constexpr std::uint32_t none = ~std::uint32_t{0};
  const std::uint32_t h0 = std::max<std::uint32_t>(table_bound(root, k), out.lb);
  if (h0 >= inf16) {
    out = {inf16, true, false};
    return inf16;
  }
  auto add = [&](const Key& c, int kc, std::uint32_t g, std::uint32_t h, std::uint32_t parent) {
    const auto id = static_cast<std::uint32_t>(L.node.size());
    L.node.push_back(c);
    L.size.push_back(static_cast<std::uint8_t>(kc));
    L.g.push_back(static_cast<std::uint16_t>(g));
    L.h.push_back(static_cast<std::uint16_t>(h));
    L.parent.push_back(parent);
    return id;
  };
  auto push = [&](std::uint32_t id, std::uint32_t f) {
    if (L.open.size() <= f) L.open.resize(f + 1);
    L.open[f].push_back(id);
  };
  L.index.try_emplace(root, 0);
  push(add(root, k, 0, h0, none), h0);
  std::uint32_t ub = inf16, goal_parent = none, f = h0;
  std::uint64_t expanded = 0;
  while (true) {
    while (f < L.open.size() && L.open[f].empty()) ++f;
    if (f >= ub || f >= L.open.size()) {  // solved (or never collected: nothing left to try)
      out = {static_cast<std::uint16_t>(ub), true, false};
      break;
    }
    if (f >= target || expanded >= budget_) {
      out.lb = static_cast<std::uint16_t>(std::max<std::uint32_t>(out.lb, f));
      out.spent = f < target;
      L.stats.spent += out.spent ? 1 : 0;
      break;
    }
    const std::uint32_t id = L.open[f].back();
    L.open[f].pop_back();
    if (std::uint32_t{L.g[id]} + L.h[id] != f) continue;  // stale: reached by a shorter path since
    ++expanded;
    const Key cur = L.node[id];
    const int kc = L.size[id];
    const std::uint32_t gc = std::uint32_t{L.g[id]} + 1, hp = L.h[id] > 0 ? L.h[id] - 1u : 0u;
    for (int a = 0; a < A_.letters; ++a) {
      int kn = 0;
      const Key c = image(cur, kc, a, kn);
      if (kn <= 1) {
        if (gc < ub) {
          ub = gc;
          goal_parent = id;
        }
        continue;
      }
      if (gc + 1 >= ub) continue;  // not collected yet: no shorter plan through it
      const auto [slot, fresh] = L.index.try_emplace(c, static_cast<std::uint32_t>(L.node.size()));
      if (fresh) {
        std::uint32_t h = std::max(table_bound(c, kn), hp);
        if (const Entry* e = cached(c)) h = std::max<std::uint32_t>(h, e->lb);
        const std::uint32_t cid = add(c, kn, gc, h, id);
        if (h < inf16 && gc + h < ub) push(cid, gc + h);
        continue;
      }
      const std::uint32_t cid = *slot;
      if (gc >= L.g[cid] || L.h[cid] >= inf16) continue;
      L.g[cid] = static_cast<std::uint16_t>(gc);
      L.h[cid] = static_cast<std::uint16_t>(std::max<std::uint32_t>(L.h[cid], hp));
      L.parent[cid] = id;
      if (gc + L.h[cid] < ub) push(cid, gc + L.h[cid]);
    }
  }
  L.stats.nodes += expanded;
  // Every configuration on the plan found is at its exact distance: ub - its depth (no
  // shorter plan exists from the root, and its rest of the plan is that long).
  if (out.exact && ub < inf16)
    for (std::uint32_t x = goal_parent; x != none && x != 0; x = L.parent[x])
      log.emplace_back(L.node[x], Entry{static_cast<std::uint16_t>(ub - L.g[x]), true, false});
  return out.lb;
}

SubSwarms::Stats SubSwarms::stats() const {
  Stats sum;
  for (const Lane& L : lanes_) {
    sum.queries += L.stats.queries;
    sum.cached += L.stats.cached;
    sum.searches += L.stats.searches;
    sum.spent += L.stats.spent;
    sum.nodes += L.stats.nodes;
  }
  return sum;
}

std::uint64_t SubSwarms::Lane::memory_bytes() const {
  std::uint64_t b = index.memory_bytes() + node.capacity() * sizeof(Key) + g.capacity() * 4 + parent.capacity() * 4 +
                    size.capacity();
  for (const auto& o : open) b += o.capacity() * 4;
  return b;
}

std::uint64_t SubSwarms::memory_bytes() const {
  std::uint64_t b = cache_.memory_bytes();
  for (const Lane& L : lanes_) b += L.memory_bytes();
  return b;
}

void pick_sub_swarm(const MergeTables& P, const std::vector<std::int32_t>& cells, const std::int32_t* preferred,
                    int preferred_count, std::size_t k, std::vector<std::int32_t>& out) {
  out.clear();
  if (k >= cells.size()) {
    out = cells;
    return;
  }
  for (int x = 0; x < preferred_count; ++x) {
    const std::int32_t c = preferred[x];
    if (c >= 0 && out.size() < k && std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  if (out.size() < 2) {
    out.clear();
    std::uint32_t worst = 0;
    for (std::size_t x = 0; x < cells.size(); ++x)
      for (std::size_t y = x + 1; y < cells.size(); ++y)
        if (const std::uint32_t v = P.d(cells[x], cells[y]); out.empty() || v > worst) {
          worst = v;
          out = {cells[x], cells[y]};
        }
  }
  while (out.size() < k) {
    std::int32_t far = -1;
    std::uint64_t far_sum = 0;
    for (const std::int32_t c : cells) {
      if (std::find(out.begin(), out.end(), c) != out.end()) continue;
      std::uint64_t sum = 0;
      for (const std::int32_t x : out) sum += P.d(c, x);
      if (far < 0 || sum > far_sum) {
        far = c;
        far_sum = sum;
      }
    }
    out.push_back(far);
  }
  std::sort(out.begin(), out.end());
}

}  // namespace tilt::plan::exact
