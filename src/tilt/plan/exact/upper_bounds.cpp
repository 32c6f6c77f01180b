// Upper bounds of the exact solver (see upper_bounds.hpp).
#include "tilt/plan/exact/upper_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "tilt/plan/exact/bounds.hpp"
#include "tilt/core/config_store.hpp"

namespace tilt::plan::exact {

bool collects(const Engine& engine, const Bitset& start, const Plan& plan, std::optional<std::int32_t> cell) {
  Bitset check = start;
  engine.apply(check, plan);
  if (!engine.collected(check)) return false;
  return !cell || check.count() == 0 || (check.count() == 1 && check.test(static_cast<std::size_t>(*cell)));
}

Incumbent caller_incumbent(const Engine& engine, const Bitset& start, const ExactOptions& options,
                           std::optional<std::int32_t> cell) {
  Incumbent inc;
  if (!options.incumbent) return inc;
  if (collects(engine, start, *options.incumbent, cell)) inc.offer(*options.incumbent);
  else inc.note = "incumbent ignored: it does not collect; ";
  return inc;
}

Plan to_plan(const Automaton& A, const std::vector<int>& letters) {
  Plan p;
  p.reserve(letters.size());
  for (int a : letters) p.push_back(A.dirs[static_cast<std::size_t>(a)]);
  return p;
}

namespace {

// The letters of a shortest merge word of the particles at x and y (pair distances
// descend by one per letter), applied to the configuration `cur` as they are chosen.
bool merge_pair(const Automaton& A, const MergeTables& all, std::int32_t x, std::int32_t y, std::vector<int>& out,
                std::vector<std::uint64_t>& cur, std::vector<std::uint64_t>& tmp) {
  while (x != y) {
    const std::uint32_t dxy = all.d(x, y);
    int chosen = -1;
    for (int a = 0; a < A.letters && chosen < 0; ++a)
      if (std::uint32_t{all.d(A.step(a, x), A.step(a, y))} + 1 == dxy) chosen = a;
    if (chosen < 0) return false;  // cannot happen with a correct table
    out.push_back(chosen);
    x = A.step(chosen, x);
    y = A.step(chosen, y);
    image(A, chosen, cur.data(), tmp.data(), A.words);
    cur.swap(tmp);
  }
  return true;
}

// The walk of a lone particle at c to the asked cell.
bool walk_to_cell(const Automaton& A, std::int32_t c, std::vector<int>& out) {
  if (A.to_cell[static_cast<std::size_t>(c)] == inf16) return false;
  while (c != A.cell) {
    int chosen = -1;
    for (int a = 0; a < A.letters && chosen < 0; ++a)
      if (A.to_cell[static_cast<std::size_t>(A.step(a, c))] + 1 == A.to_cell[static_cast<std::size_t>(c)]) chosen = a;
    out.push_back(chosen);
    c = A.step(chosen, c);
  }
  return true;
}

}  // namespace

std::optional<std::vector<int>> greedy_letters(const Automaton& A, const Tables& T, const std::uint64_t* start,
                                               const Deadline& clock, double seconds) {
  const MergeTables& all = T.all;
  if (!all.has_pairs) return std::nullopt;
  const std::size_t words = A.words;
  std::vector<std::uint64_t> cur(start, start + words), tmp(words);
  std::vector<int> out;
  std::vector<std::int32_t> cells;
  const std::size_t cap = 50'000'000;
  while (true) {
    cells_of(cur.data(), words, cells);
    if (cells.size() <= 1) break;
    std::uint32_t best = inf16;
    std::int32_t bx = -1, by = -1;
    for (std::size_t i = 0; i + 1 < cells.size() && best > 1; ++i)
      for (std::size_t j = i + 1; j < cells.size(); ++j) {
        const std::uint32_t v = all.d(cells[i], cells[j]);
        if (v < best) {
          best = v;
          bx = cells[i];
          by = cells[j];
          if (best == 1) break;
        }
      }
    if (best == inf16 || !merge_pair(A, all, bx, by, out, cur, tmp)) return std::nullopt;
    if (out.size() > cap || build_over(clock, seconds)) return std::nullopt;
  }
  if (A.cell >= 0 && !cells.empty() && !walk_to_cell(A, cells[0], out)) return std::nullopt;
  return out;
}

namespace {

// One depth of the forward beam: per node its parent (index at the depth before), letter,
// bounds and witness, with the configurations and axis maxima beside.
struct BeamNode {
  std::uint32_t parent;
  int letter;
  std::uint32_t h, t;
  std::size_t particles;
  std::uint64_t witness;
};
struct BeamLevel {
  std::vector<BeamNode> nodes;
  std::vector<std::uint64_t> configs;  // words per node
  std::vector<std::uint8_t> axes;      // T.axes.size() per node
};

class ForwardBeam {
 public:
  ForwardBeam(const Automaton& A, const Tables& T, std::size_t width, double particle_weight)
      : A_(A), T_(T), W_(A.words), nb_(T.axes.size()), width_(width), weight_(particle_weight), child_(A.words) {}

  std::optional<std::vector<int>> run(const std::uint64_t* start, std::uint64_t below, const Deadline& clock,
                                      double seconds) {
    levels_.assign(1, root(start));
    for (std::uint64_t depth = 0; depth + 1 < below; ++depth) {
      if (build_over(clock, seconds)) return std::nullopt;
      BeamLevel next;
      if (auto plan = children(depth, below, next)) return plan;
      if (next.nodes.empty()) return std::nullopt;
      levels_.push_back(best_of(next));
    }
    return std::nullopt;
  }

 private:
  BeamLevel root(const std::uint64_t* start) {
    BeamLevel l;
    l.configs.assign(start, start + W_);
    l.axes.assign(nb_, 0);
    cells_of(start, W_, cells_);
    const Bound b = lower_bound(A_, T_, {.cells = cells_, .bits = start});
    const std::uint32_t h0 = std::max(b.h, nb_ ? axis_bound(T_, cells_, start, nullptr, l.axes.data()) : 0u);
    l.nodes.push_back({0, -1, h0, b.triple, cells_.size(), pack_witness(b.witness)});
    return l;
  }

  // The children of depth `depth` that could still be shorter than `below` into `next`
  // (duplicates within the level dropped); the plan when one is collected.
  std::optional<std::vector<int>> children(std::uint64_t depth, std::uint64_t below, BeamLevel& next) {
    const BeamLevel& cur = levels_[depth];
    ConfigStore seen(W_);
    for (std::uint32_t b = 0; b < cur.nodes.size(); ++b) {
      const std::uint64_t* pc = cur.configs.data() + std::size_t{b} * W_;
      for (int a = 0; a < A_.letters; ++a) {
        image(A_, a, pc, child_.data(), W_);
        if (std::equal(child_.begin(), child_.end(), pc)) continue;
        if (is_goal(A_, child_.data(), W_)) return walk_back(depth, b, a);
        if (!seen.insert(child_.data(), 0, Direction::Up).second) continue;
        add_child(cur, b, a, depth, below, next);
      }
    }
    return std::nullopt;
  }

  void add_child(const BeamLevel& cur, std::uint32_t b, int a, std::uint64_t depth, std::uint64_t below,
                 BeamLevel& next) {
    const BeamNode& p = cur.nodes[b];
    cells_of(child_.data(), W_, cells_);
    std::int32_t win[4];
    witness_image(A_, a, p.witness, win);
    const Bound bd = lower_bound(A_, T_,
                                 {.cells = cells_, .bits = child_.data(), .triple_floor = p.t > 0 ? p.t - 1 : 0,
                                  .known = p.h > 0 ? p.h - 1 : 0, .witnesses = win, .witness_count = 1});
    std::uint32_t h = bd.h;
    if (h == inf16) return;
    std::uint8_t floor[max_axes], out[max_axes];
    axis_floors(T_, cur.axes.data() + std::size_t{b} * nb_, a, floor);
    if (nb_) h = std::max(h, axis_bound(T_, cells_, child_.data(), floor, out));
    if (depth + 1 + h >= below) return;
    next.nodes.push_back({b, a, h, bd.triple, cells_.size(), pack_witness(bd.witness)});
    next.configs.insert(next.configs.end(), child_.begin(), child_.end());
    next.axes.insert(next.axes.end(), out, out + nb_);
  }

  std::vector<int> walk_back(std::uint64_t depth, std::uint32_t b, int a) const {
    std::vector<int> out = {a};
    for (std::uint64_t d = depth; d > 0; --d) {
      out.push_back(levels_[d].nodes[b].letter);
      b = levels_[d].nodes[b].parent;
    }
    return std::vector<int>(out.rbegin(), out.rend());
  }

  // The `width` best of a level: smallest key, then smallest bound, then fewest particles.
  BeamLevel best_of(const BeamLevel& next) const {
    const auto& nodes = next.nodes;
    std::vector<std::uint32_t> order(nodes.size());
    for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
    std::vector<double> key(weight_ > 0 ? nodes.size() : 0);  // once per node, not per comparison
    for (std::size_t k = 0; k < key.size(); ++k)
      key[k] = nodes[k].h + weight_ * std::log2(static_cast<double>(nodes[k].particles));
    auto better = [&](std::uint32_t x, std::uint32_t y) {
      if (!key.empty() && key[x] != key[y]) return key[x] < key[y];
      return nodes[x].h != nodes[y].h ? nodes[x].h < nodes[y].h : nodes[x].particles < nodes[y].particles;
    };
    if (order.size() > width_) {
      std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(width_), order.end(), better);
      order.resize(width_);
    }
    BeamLevel keep;
    for (auto k : order) {
      keep.nodes.push_back(nodes[k]);
      const auto c = next.configs.begin() + static_cast<std::ptrdiff_t>(std::size_t{k} * W_);
      keep.configs.insert(keep.configs.end(), c, c + static_cast<std::ptrdiff_t>(W_));
      const auto x = next.axes.begin() + static_cast<std::ptrdiff_t>(std::size_t{k} * nb_);
      keep.axes.insert(keep.axes.end(), x, x + static_cast<std::ptrdiff_t>(nb_));
    }
    return keep;
  }

  const Automaton& A_;
  const Tables& T_;
  const std::size_t W_, nb_, width_;
  const double weight_;
  std::vector<BeamLevel> levels_;
  std::vector<std::uint64_t> child_;
  std::vector<std::int32_t> cells_;
};

}  // namespace

std::optional<std::vector<int>> forward_beam(const Automaton& A, const Tables& T, const std::uint64_t* start,
                                             std::size_t width, double particle_weight, std::uint64_t below,
                                             const Deadline& clock, double seconds) {
  return ForwardBeam(A, T, width, particle_weight).run(start, below, clock, seconds);
}

}  // namespace tilt::plan::exact
