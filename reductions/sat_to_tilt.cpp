#include "reductions/sat_to_tilt.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include "tilt/core/input_error.hpp"

namespace tilt::reductions {
namespace {

// A growable drawing surface: every cell starts as obstacle; gadgets carve free cells.
struct Canvas {
  int width = 0, height = 0;
  std::vector<CellKind> kinds;
  Canvas(int w, int h) : width(w), height(h), kinds(static_cast<std::size_t>(w) * h, CellKind::Obstacle) {}
  std::int32_t at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) throw std::logic_error("reduction layout out of bounds");
    return x + width * y;
  }
  void carve(int x, int y) {
    auto& k = kinds[static_cast<std::size_t>(at(x, y))];
    if (k == CellKind::Obstacle) k = CellKind::Free;
  }
  void row(int x0, int x1, int y) {
    for (int x = x0; x <= x1; ++x) carve(x, y);
  }
  void column(int x, int y0, int y1) {
    for (int y = y0; y <= y1; ++y) carve(x, y);
  }
};

// Columns are planned in 64 bits and drawn in int once the grid is known to fit (20,000
// clauses overflowed an int width).
struct PlannedBranch {
  int literal = 0, rank = 0;
  bool positive = true;
  std::int64_t x_s = 0, x0 = 0;  // stopper column, chooser centre
};

struct PlannedClause {
  int formula_clause = -1;
  std::int64_t x_tall = 0;
  std::vector<PlannedBranch> branches;
};

}  // namespace

Reduction reduce(const Cnf& f, const std::string& name) {
  Reduction r;
  r.formula = f;
  // Ranks: occurring variables in increasing index order.
  std::set<int> occurring;
  for (const auto& c : f.clauses) {
    if (c.empty()) throw std::invalid_argument("reduce: empty clause");
    for (int lit : c) {
      if (lit == 0 || std::abs(lit) > f.variables) throw std::invalid_argument("reduce: literal out of range");
      occurring.insert(std::abs(lit));
    }
  }
  r.rank_of.assign(static_cast<std::size_t>(f.variables) + 2, 0);
  r.variable_of.assign(1, 0);
  for (int v : occurring) {
    r.variable_of.push_back(v);
    r.rank_of[static_cast<std::size_t>(v)] = static_cast<int>(r.variable_of.size()) - 1;
  }
  r.ranks = static_cast<int>(r.variable_of.size()) - 1;
  const int K = std::max(1, r.ranks);

  // The extended clause list: one gate (v ∨ ¬v) per occurring variable in rank order,
  // then the formula's clauses.
  std::vector<std::pair<int, std::vector<int>>> ext;
  for (int q = 1; q <= r.ranks; ++q) {
    const int v = r.variable_of[static_cast<std::size_t>(q)];
    ext.push_back({-1, {v, -v}});
  }
  for (std::size_t j = 0; j < f.clauses.size(); ++j) ext.push_back({static_cast<int>(j), f.clauses[j]});

  // Rows.
  std::int64_t max_rows = 1;
  for (const auto& [_, lits] : ext) max_rows = std::max<std::int64_t>(max_rows, static_cast<std::int64_t>(lits.size()) - 1);
  const std::int64_t height64 = 1 + 4 * max_rows + 4 + 2 * std::int64_t{K} + 5 + 3 + 2;  // y_m + 2 below
  // Checked as the columns are planned, so a formula far too large stops early (and plans
  // no branch it will not draw).
  auto check_size = [&](std::int64_t columns) {
    if (columns * height64 <= max_grid_cells) return;
    throw InputError(name, 0, 0,
                     "formula too large for a world: its reduction needs a grid of at least " + std::to_string(columns) +
                         " x " + std::to_string(height64) + " cells, over the limit of " +
                         std::to_string(max_grid_cells) + " grid cells (" + counted(r.ranks, "occurring variable") +
                         ", widest clause " + counted(static_cast<std::int64_t>(max_width(f)), "literal") + ")");
  };
  check_size(1);
  const int y_t = 1;                                          // t-rows (D arrives at their left end)
  const int y_c0 = y_t + 4 * static_cast<int>(max_rows) + 4;  // chooser tops (level 0)
  const int y_x = y_c0 + 2 * K + 5;                           // exit cells X (one above the door bottoms)
  const int y_m = y_x + 3;                                    // merge rows
  const int height = y_m + 2;
  r.row_top = y_t;
  r.row_choosers = y_c0;
  r.row_exit = y_x;
  r.row_merge = y_m;

  // Columns. A branch's door column x_s is the chooser's valve column on the literal's
  // side; positive literals put the chooser to the right of it (left valve = door),
  // negative ones to the left (right valve = door). The exit row leaves the door column on
  // the side away from the chooser.
  std::vector<PlannedClause> plan;
  std::int64_t x = 1;
  for (const auto& [fc, lits] : ext) {
    PlannedClause pc;
    pc.formula_clause = fc;
    pc.x_tall = x;
    std::int64_t X = x + 4, last_end = x;
    for (int lit : lits) {
      PlannedBranch b;
      b.literal = lit;
      b.rank = r.rank_of[static_cast<std::size_t>(std::abs(lit))];
      b.positive = lit > 0;
      const std::int64_t i = b.rank;
      if (b.positive) {
        b.x_s = X + 3;
        b.x0 = b.x_s + 2 * i + 1;
        last_end = std::max<std::int64_t>(b.x0 + 2 * i + 1, b.x_s + 4);
      } else {
        b.x0 = X + 2 * i + 1;
        b.x_s = b.x0 + 2 * i + 1;
        last_end = b.x_s + 4;
      }
      X = last_end + 5;
      check_size(last_end + 2);
      pc.branches.push_back(b);
    }
    plan.push_back(pc);
    x = last_end + 3;
  }
  check_size(x + 2);
  const int x_final = static_cast<int>(x);
  const int width = x_final + 2;

  Canvas cv(width, height);
  std::vector<std::int32_t> particles;

  for (std::size_t j = 0; j < plan.size(); ++j) {
    const auto& pc = plan[j];
    const int w = static_cast<int>(pc.branches.size());
    const int next_tall = static_cast<int>(j + 1 < plan.size() ? plan[j + 1].x_tall : x_final);
    const int x_tall = static_cast<int>(pc.x_tall);
    auto xs = [&](int k) { return static_cast<int>(pc.branches[static_cast<std::size_t>(k)].x_s); };
    ClauseGadget g;
    g.formula_clause = pc.formula_clause;
    g.entry = cv.at(x_tall, y_t);
    // Tall column (D climbs it from the previous merge row, or starts at its bottom).
    cv.column(x_tall, y_t, y_m);
    // t-row and the drop to the first selector row.
    const int t_end = xs(0) + 2;
    cv.row(x_tall, t_end, y_t);
    cv.column(t_end, y_t, y_t + 4);
    // Selector chain: row q has the door column of branch q at its left end; its right end
    // drops to the middle of row q+1, and the last row ends at the last branch's column.
    // Every row end has a two-cell spike above and a way down, so a vertical command always
    // takes D off a selector row.
    const int rows = std::max(1, w - 1);
    for (int q = 1; q <= rows; ++q) {
      const int yq = y_t + 4 * q;
      const int left = xs(q - 1);
      int right;
      if (q < rows)
        right = xs(q) + 2;
      else
        right = w >= 2 ? xs(w - 1) : left + 4;
      cv.row(left, right, yq);
      if (q < rows) {
        cv.column(right, yq - 2, yq + 4);
      } else if (w == 1) {
        cv.column(right, yq - 2, yq + 1);  // dead end: spike and a one-cell pocket
      }
    }
    int min_y = width;
    for (int k = 0; k < w; ++k) {
      const auto& b = pc.branches[static_cast<std::size_t>(k)];
      const int q = (w == 1) ? 1 : std::min(k + 1, w - 1);
      const int top_y = y_t + 4 * q;
      const int i = b.rank, x0 = static_cast<int>(b.x0), x_s = static_cast<int>(b.x_s), p = 2 * i - 1;
      const int yi = y_c0 + 2 * i;
      Branch br;
      br.literal = b.literal;
      br.top = cv.at(x_s, top_y);
      // Door column: spike, selector cell, ..., valve entry E at yi, ..., exit X, bottom B.
      cv.column(x_s, top_y - 2, y_x + 1);
      br.a = cv.at(x_s, yi);  // the valve entry E of the door side
      br.c = cv.at(x_s, y_x);
      br.s = cv.at(x_s, y_x + 1);
      // Exit row away from the chooser, then the one-way drop to the merge row.
      const int dir = b.positive ? -1 : 1;
      const int y_col = x_s + 3 * dir;
      cv.row(std::min(x_s, y_col), std::max(x_s, y_col), y_x);
      cv.column(y_col, y_x - 2, y_m);
      br.exit_bottom = cv.at(y_col, y_x);
      min_y = std::min(min_y, y_col);
      // Chooser staircase of `rank` levels: level l spans x0 ± (2l+1) with a hole below and
      // a one-cell spike above each end (the spike makes every drop irreversible).
      for (int l = 0; l < i; ++l) {
        const int yl = y_c0 + 2 * l, e = 2 * l + 1;
        cv.row(x0 - e, x0 + e, yl);
        cv.column(x0 - e, yl - 1, yl + 1);
        cv.column(x0 + e, yl - 1, yl + 1);
      }
      cv.row(x0 - p - 2, x0 - p, yi);
      cv.row(x0 + p, x0 + p + 2, yi);
      ChooserCopy cp;
      cp.variable = std::abs(b.literal);
      cp.rank = i;
      cp.clause = static_cast<int>(j);
      cp.branch = k;
      cp.positive = b.positive;
      cp.start = cv.at(x0, y_c0);
      // The dummy valve: five cells centred on its entry.
      const int dummy_x = b.positive ? x0 + p + 2 : x0 - p - 2;
      cv.column(dummy_x, yi - 2, yi + 2);
      auto collect = [&](int cx) {
        std::vector<std::int32_t> cells;
        const int y0 = cx == x_s ? top_y - 2 : yi - 2, y1 = cx == x_s ? y_x + 1 : yi + 2;
        for (int y = y0; y <= y1; ++y) cells.push_back(cv.at(cx, y));
        return cells;
      };
      cp.left_valve = collect(x0 - p - 2);
      cp.right_valve = collect(x0 + p + 2);
      br.copy = r.copies.size();
      particles.push_back(cp.start);
      r.copies.push_back(std::move(cp));
      g.branches.push_back(br);
    }
    // Merge row to the next tall column.
    cv.row(min_y - 1, next_tall, y_m);
    r.clauses.push_back(std::move(g));
  }
  // Final column: the target at its top.
  cv.column(x_final, y_t, y_m);
  r.target = cv.at(x_final, y_t);
  cv.kinds[static_cast<std::size_t>(r.target)] = CellKind::Target;
  r.designated = cv.at(plan.empty() ? x_final : static_cast<int>(plan[0].x_tall), y_m);
  particles.push_back(r.designated);
  std::sort(particles.begin(), particles.end());

  World world(width, height, 1, std::move(cv.kinds), particles);
  world.set_designated(r.designated);
  world.add_metadata("reduction", "3sat-to-full-tilt (tiltlab reduce; docs/reductions.md)");
  world.add_metadata("model", "maximal large non-sticky; goal: deliver the designated particle to a target cell");
  world.add_metadata("formula", std::to_string(f.variables) + " variables, " + std::to_string(f.clauses.size()) +
                                    " clauses");
  r.world = std::move(world);
  return r;
}

ReductionSize size_of(const Reduction& r) {
  ReductionSize s;
  s.width = r.world.width();
  s.height = r.world.height();
  s.cells = r.world.free_count();
  s.particles = static_cast<std::int64_t>(r.world.particles().size());
  for (const auto& c : r.formula.clauses) s.occurrences += static_cast<std::int64_t>(c.size());
  s.occurring_variables = r.ranks;
  return s;
}

}  // namespace tilt::reductions
