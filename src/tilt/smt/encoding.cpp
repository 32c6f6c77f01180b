// The encodings (docs/smt.md). Notation: o_t[c] occupancy of free cell c after t commands,
// x_t[d] "command t is d" (one-hot). For each direction d a set next_d[c] of literals over
// step t is built whose OR is c's occupancy after command d; define_cases then ties
// o_{t+1}[c] to next_d[c] under x_t[d]. The structure of each model keeps next_d small:
//  small+discrete: next_d[c] = { o_t[p] : p moves to c }  (the cell's predecessors)
//  small+maximal:  next_d[c] = { o_t[p] : slide(p, d) = c } (its slide preimage)
//  large+maximal:  a segment along d (cells e_0 = front, e_1, ...) holds its particles at
//                  the far end: next_d[e_j] = "the segment holds > j particles", from a
//                  sequential counter; sticky: only the part before the frontmost target
//                  counts, everything behind it is absorbed
//  large+discrete: blocked chain b_0 = true, b_{j+1} = b_j AND o_t[e_j] ("e_0..e_j all
//                  full": the particle at e_j cannot move); next_d[e_j] = { b_{j+1},
//                  o_t[e_{j+1}] } (stays, or the one behind moves in); sticky targets
//                  are never occupied and absorb whoever moves in
// The tracked particle (deliver) has one position literal per cell and step following
// Engine::track, plus a "delivered" literal for sticky absorption.
#include "tilt/smt/encoding.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tilt/core/engine.hpp"

namespace tilt::smt::detail {
namespace {
// "<c><n>", e.g. x3 (GCC 12 warns falsely about "literal" + std::string).
std::string tag(char c, int n) {
  std::string s(1, c);
  s += std::to_string(n);
  return s;
}
}  // namespace

Encoding::Encoding(const World& world, const Model& model, const Goal& goal,
                   std::optional<std::int32_t> designated, bool prune_repeats, CnfBuilder& cnf)
    : world_(world), goal_(goal), prune_(prune_repeats), cnf_(cnf) {
  const Engine engine(world, model);
  model_ = engine.model();
  const auto dirs = world.directions();
  dirs_.assign(dirs.begin(), dirs.end());
  const auto n = static_cast<std::size_t>(world.free_count());
  const auto& free = world.free_cells();
  target_.assign(n, false);
  if (model_.sticky)
    for (std::size_t c = 0; c < n; ++c) target_[c] = world.is_target(free[c]);
  // Exits (SPEC.md "Exits, sensitive cells, losses"): absorbing like a sticky target, the
  // particle lost instead of delivered. Sticky targets with exits, and delivery with exits,
  // are not encoded (refused by solve_bounded).
  has_exits_ = !world.exits().empty();
  absorb_ = target_;
  for (std::size_t c = 0; c < n; ++c)
    if (world.is_exit(free[c])) absorb_[c] = true;
  avoid_ = !world.sensitive_cells().empty() && !goal.ignore_sensitive;
  initial_ = world.particles().size();
  allowance_ = initial_ == 0 ? 0 : std::min(goal.allow_loss, initial_ - 1);

  if (model_.large()) {
    seg_.resize(dirs_.size());
    for (std::size_t di = 0; di < dirs_.size(); ++di) {
      const Direction d = dirs_[di];
      for (auto i : free) {
        if (world.neighbour(i, d) != no_cell) continue;
        std::vector<std::int32_t> s;
        for (auto c = i; c != no_cell; c = world.neighbour(c, opposite(d))) s.push_back(world.dense(c));
        seg_[di].push_back(std::move(s));
      }
    }
  } else {
    pre_.resize(dirs_.size());
    lose_.resize(dirs_.size());
    const Bitset empty(static_cast<std::size_t>(world.grid_size()));
    for (std::size_t di = 0; di < dirs_.size(); ++di) {
      pre_[di].resize(n);
      for (std::size_t p = 0; p < n; ++p) {
        const auto to = engine.track(empty, free[p], dirs_[di]);
        if (to == no_cell) {  // lost through an exit
          lose_[di].push_back(static_cast<std::int32_t>(p));
          continue;
        }
        pre_[di][static_cast<std::size_t>(world.dense(to))].push_back(static_cast<std::int32_t>(p));
      }
    }
  }

  // Step 0: the start configuration, as constants.
  const Bitset start = engine.start();
  particles_ = start.count();
  std::vector<Lit> o0(n, lit_false);
  for (std::size_t c = 0; c < n; ++c)
    if (start.test(static_cast<std::size_t>(free[c]))) o0[c] = lit_true;
  occ_.push_back(std::move(o0));
  // Small particles losing some but not all: each initial particle's cell, per step (the
  // ones an exit loses before the first move have none).
  count_losses_ = goal_.kind == GoalKind::Collect && has_exits_ && !model_.large() && allowance_ > 0 &&
                  allowance_ + 1 < initial_;
  if (count_losses_)
    for (auto q : world.particles()) {
      std::vector<Lit> p0(n, lit_false);
      if (!world.is_exit(q)) p0[static_cast<std::size_t>(world.dense(q))] = lit_true;
      part_.push_back({std::move(p0)});
    }

  if (goal_.kind == GoalKind::Deliver) {
    if (!designated || !world.is_free(*designated) || !world.initial().test(static_cast<std::size_t>(*designated)))
      throw std::invalid_argument("deliver needs a designated particle on an initially occupied cell");
    track_ = true;
    std::vector<Lit> p0(n, lit_false);
    const bool absorbed = model_.sticky && world.is_target(*designated);
    if (!absorbed) p0[static_cast<std::size_t>(world.dense(*designated))] = lit_true;
    pos_.push_back(std::move(p0));
    del_.push_back(absorbed ? lit_true : lit_false);
  }
  if ((goal_.kind == GoalKind::Occupy || (goal_.kind == GoalKind::Collect && goal_.cell && !model_.large())) &&
      (!goal_.cell || *goal_.cell < 0 || *goal_.cell >= world.grid_size() || !world.is_free(*goal_.cell)))
    throw std::invalid_argument("the goal cell must be a free cell");
  if (goal_.kind == GoalKind::Reach) {
    if (!goal_.configuration || goal_.configuration->size() != static_cast<std::size_t>(world.grid_size()))
      throw std::invalid_argument("reach needs a configuration over the world's grid");
    if (!goal_.configuration->subset_of(world.free_mask()))
      throw std::invalid_argument("the goal configuration occupies an obstacle cell");
  }
}

std::string Encoding::cell_name(char kind, int t, std::int32_t dense) const {
  const Cell c = world_.cell(world_.free_cells()[static_cast<std::size_t>(dense)]);
  std::string s(1, kind);
  for (int v : {t, c.x, c.y}) {
    if (s.size() > 1) s += '_';
    s += std::to_string(v);
  }
  if (world_.dimensions() == 3) {
    s += '_';
    s += std::to_string(c.z);
  }
  return s;
}

Lit Encoding::define_cases(const std::vector<Lit>& cmds, std::vector<std::vector<Lit>> sets, const std::string& name) {
  for (auto& s : sets) {
    std::vector<Lit> out;
    bool any_true = false;
    for (Lit a : s) {
      if (a == lit_true) any_true = true;
      else if (a != lit_false) out.push_back(a);
    }
    if (any_true) out = {lit_true};
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    s = std::move(out);
  }
  if (std::all_of(sets.begin(), sets.end(), [&](const auto& s) { return s == sets.front(); }))
    return cnf_.or_n(sets.front());
  const Lit v = cnf_.new_var(name);
  for (std::size_t di = 0; di < sets.size(); ++di) {
    std::vector<Lit> up{-cmds[di], -v};
    for (Lit a : sets[di]) {
      up.push_back(a);
      cnf_.add({-cmds[di], v, -a});
    }
    cnf_.add(std::move(up));
  }
  return v;
}

void Encoding::add_step() {
  const int t = horizon();
  const auto n = static_cast<std::size_t>(world_.free_count());
  const std::size_t nd = dirs_.size();
  // Command choice: exactly one of x_t[d].
  std::vector<Lit> x(nd);
  for (std::size_t di = 0; di < nd; ++di)
    x[di] = cnf_.new_var(tag('x', t) + '_' + to_letter(dirs_[di]));
  cnf_.add(x);
  for (std::size_t a = 0; a < nd; ++a)
    for (std::size_t b = a + 1; b < nd; ++b) cnf_.add({-x[a], -x[b]});
  if (prune_ && model_.maximal() && t > 0)
    for (std::size_t di = 0; di < nd; ++di) cnf_.add({-cmd_.back()[di], -x[di]});
  cmd_.push_back(x);

  const auto& o = occ_.back();
  const std::vector<Lit>* p = track_ ? &pos_.back() : nullptr;
  // next[di][c]: occupancy sets; pnext: position sets; absorbed[di]: tracked particle absorbed.
  std::vector<std::vector<std::vector<Lit>>> next(nd, std::vector<std::vector<Lit>>(n));
  std::vector<std::vector<std::vector<Lit>>> pnext(track_ ? nd : 0, std::vector<std::vector<Lit>>(n));
  std::vector<std::vector<Lit>> absorbed(nd);

  for (std::size_t di = 0; di < nd; ++di) {
    if (!model_.large()) {
      for (std::size_t c = 0; c < n; ++c)
        for (auto q : pre_[di][c]) {
          next[di][c].push_back(o[static_cast<std::size_t>(q)]);
          if (p) pnext[di][c].push_back((*p)[static_cast<std::size_t>(q)]);
        }
      continue;
    }
    for (const auto& seg : seg_[di]) {
      const std::size_t len = seg.size();
      auto oc = [&](std::size_t j) { return j < len ? o[static_cast<std::size_t>(seg[j])] : lit_false; };
      if (model_.maximal()) {
        std::size_t e = len;  // cells before the frontmost absorbing cell (sticky target, exit)
        for (std::size_t j = 0; j < len; ++j)
          if (absorb_[static_cast<std::size_t>(seg[j])]) {
            e = j;
            break;
          }
        // prefix[q][m]: at least m+1 particles among seg[0..q].
        std::vector<std::vector<Lit>> prefix(e);
        for (std::size_t q = 0; q < e; ++q) {
          prefix[q].resize(q + 1);
          for (std::size_t m = 0; m <= q; ++m) {
            const Lit keep = (q > 0 && m < q) ? prefix[q - 1][m] : lit_false;
            const Lit below = m == 0 ? lit_true : (q > 0 ? prefix[q - 1][m - 1] : lit_false);
            prefix[q][m] = cnf_.or2(keep, cnf_.and2(oc(q), below));
          }
        }
        auto at_least = [&](std::ptrdiff_t q, std::size_t m) -> Lit {  // among seg[0..q]
          if (m == 0) return lit_true;
          if (q < 0 || m - 1 > static_cast<std::size_t>(q)) return lit_false;
          return prefix[static_cast<std::size_t>(q)][m - 1];
        };
        for (std::size_t j = 0; j < e; ++j) next[di][static_cast<std::size_t>(seg[j])].push_back(prefix[e - 1][j]);
        if (p) {
          for (std::size_t j = 0; j < e; ++j)
            for (std::size_t q = j; q < e; ++q) {
              const Lit here = (*p)[static_cast<std::size_t>(seg[q])];
              if (here == lit_false) continue;
              const auto before = static_cast<std::ptrdiff_t>(q) - 1;
              pnext[di][static_cast<std::size_t>(seg[j])].push_back(
                  cnf_.and_n({here, at_least(before, j), -at_least(before, j + 1)}));
            }
          for (std::size_t q = e + 1; q < len; ++q) absorbed[di].push_back((*p)[static_cast<std::size_t>(seg[q])]);
        }
      } else {
        std::vector<Lit> b(len + 1);
        b[0] = lit_true;
        for (std::size_t j = 0; j < len; ++j) b[j + 1] = cnf_.and2(b[j], oc(j));
        for (std::size_t j = 0; j < len; ++j) {
          const auto c = static_cast<std::size_t>(seg[j]);
          const Lit behind_moves = j + 1 < len ? -b[j + 1] : lit_false;
          const Lit pbehind = (p && j + 1 < len) ? (*p)[static_cast<std::size_t>(seg[j + 1])] : lit_false;
          if (absorb_[c]) {  // sticky target or exit: absorbs whoever moves in
            if (p) absorbed[di].push_back(cnf_.and2(pbehind, behind_moves));
            continue;
          }
          next[di][c] = {b[j + 1], oc(j + 1)};
          if (p) pnext[di][c] = {cnf_.and2((*p)[c], b[j]), cnf_.and2(pbehind, behind_moves)};
        }
      }
    }
  }

  std::vector<Lit> o1(n), p1(track_ ? n : 0);
  for (std::size_t c = 0; c < n; ++c) {
    std::vector<std::vector<Lit>> sets(nd);
    for (std::size_t di = 0; di < nd; ++di) sets[di] = next[di][c];
    o1[c] = define_cases(x, std::move(sets), cell_name('o', t + 1, static_cast<std::int32_t>(c)));
    if (track_) {
      std::vector<std::vector<Lit>> ps(nd);
      for (std::size_t di = 0; di < nd; ++di) ps[di] = pnext[di][c];
      p1[c] = define_cases(x, std::move(ps), cell_name('p', t + 1, static_cast<std::int32_t>(c)));
    }
  }
  // Sensitive cells: no particle rests on one after the command.
  if (avoid_)
    for (std::size_t c = 0; c < n; ++c)
      if (world_.is_sensitive(world_.free_cells()[c])) cnf_.add({-o1[c]});
  // Collect with no loss allowed (small particles): no occupied cell may be lost.
  if (goal_.kind == GoalKind::Collect && has_exits_ && !model_.large() && allowance_ == 0)
    for (std::size_t di = 0; di < nd; ++di)
      for (auto q : lose_[di]) cnf_.add({-x[di], -o[static_cast<std::size_t>(q)]});
  for (std::size_t i = 0; i < part_.size(); ++i) {
    const auto& pi = part_[i].back();
    std::vector<Lit> p1i(n);
    for (std::size_t c = 0; c < n; ++c) {
      std::vector<std::vector<Lit>> sets(nd);
      for (std::size_t di = 0; di < nd; ++di)
        for (auto q : pre_[di][c]) sets[di].push_back(pi[static_cast<std::size_t>(q)]);
      p1i[c] = define_cases(x, std::move(sets), "q" + std::to_string(i) + "_" + cell_name('t', t + 1, static_cast<std::int32_t>(c)));
    }
    part_[i].push_back(std::move(p1i));
  }
  occ_.push_back(std::move(o1));
  if (track_) {
    pos_.push_back(std::move(p1));
    std::vector<std::vector<Lit>> ds(nd);
    for (std::size_t di = 0; di < nd; ++di) {
      ds[di] = absorbed[di];
      ds[di].push_back(del_.back());
    }
    del_.push_back(define_cases(x, std::move(ds), tag('d', t + 1)));
  }
}

Lit Encoding::collect_large_connected(const std::vector<Lit>& occ) {
  // Sound connectivity: a single root among the occupied cells, and "reached within l
  // steps over occupied cells" literals R_l that only ever under-approximate reachability
  // (R_l[c] -> R_{l-1}[c] or (o[c] and some neighbour in R_{l-1})); every occupied cell
  // must be in R_L, L = particles - 1 >= the component's radius.
  const auto n = occ.size();
  std::size_t live = 0;
  for (Lit a : occ)
    if (a != lit_false) ++live;
  if (particles_ <= 1) return lit_true;
  const std::size_t levels = std::min(particles_, live) - 1;
  const int k = horizon();
  std::vector<Lit> r(n, lit_false);
  Lit seen = lit_false;
  for (std::size_t c = 0; c < n; ++c) {
    if (occ[c] == lit_false) continue;
    r[c] = cnf_.new_var(cell_name('r', k, static_cast<std::int32_t>(c)));
    cnf_.add({-r[c], occ[c]});
    cnf_.add({-r[c], -seen});  // at most one root
    seen = cnf_.or2(seen, r[c]);
  }
  const auto& free = world_.free_cells();
  std::vector<Lit> cur = r;
  for (std::size_t l = 1; l <= levels; ++l) {
    std::vector<Lit> nxt(n, lit_false);
    for (std::size_t c = 0; c < n; ++c) {
      if (occ[c] == lit_false) continue;
      nxt[c] = cnf_.new_var();
      cnf_.add({-nxt[c], cur[c], occ[c]});
      std::vector<Lit> via{-nxt[c], cur[c]};
      for (auto d : dirs_) {
        const auto j = world_.neighbour(free[c], d);
        if (j != no_cell) via.push_back(cur[static_cast<std::size_t>(world_.dense(j))]);
      }
      cnf_.add(std::move(via));
    }
    cur = std::move(nxt);
  }
  const Lit g = cnf_.new_var(tag('g', k));
  for (std::size_t c = 0; c < n; ++c) cnf_.add({-g, -occ[c], cur[c]});
  return g;
}

Lit Encoding::kept_enough() {
  // Losses by the initial count: at least initial - allowance particles remain.
  const auto& o = occ_.back();
  std::size_t lost0 = 0;
  for (auto q : world_.particles()) lost0 += world_.is_exit(q) ? 1 : 0;
  if (lost0 > allowance_) return lit_false;
  const std::size_t keep = initial_ - allowance_;
  if (model_.large()) return at_least(o, keep);
  if (count_losses_) {
    std::vector<Lit> here;
    for (const auto& pi : part_) here.push_back(cnf_.or_n(pi.back()));
    return at_least(here, keep);
  }
  if (allowance_ > 0) return cnf_.or_n(o);  // any number lost, one remains
  return lit_true;                           // none allowed: the step clauses forbid every loss
}

Lit Encoding::collected() {
  const int k = horizon();
  const auto& o = occ_.back();
  const auto n = o.size();
  if (model_.sticky) {
    std::vector<Lit> none;
    for (Lit a : o) none.push_back(-a);
    return cnf_.and_n(std::move(none));
  }
  if (model_.large()) return collect_large_connected(o);
  if (goal_.cell) {
    const auto want = static_cast<std::size_t>(world_.dense(*goal_.cell));
    std::vector<Lit> all;
    for (std::size_t c = 0; c < n; ++c) all.push_back(c == want ? o[c] : -o[c]);
    return cnf_.and_n(std::move(all));
  }
  // At most one occupied cell (at least one: small particles never vanish without exits;
  // with them kept_enough() asks for it).
  std::vector<Lit> live;
  for (Lit a : o)
    if (a != lit_false) live.push_back(a);
  if (live.size() <= 1) return lit_true;
  const Lit g = cnf_.new_var(tag('g', k));
  Lit seen = lit_false;
  for (Lit a : live) {
    cnf_.add({-g, -a, -seen});
    seen = cnf_.or2(seen, a);
  }
  return g;
}

Lit Encoding::goal_literal() {
  const auto& o = occ_.back();
  const auto n = o.size();
  const auto& free = world_.free_cells();
  switch (goal_.kind) {
    case GoalKind::Collect: return has_exits_ ? cnf_.and2(kept_enough(), collected()) : collected();
    case GoalKind::Deliver: {
      std::vector<Lit> any{del_.back()};
      for (std::size_t c = 0; c < n; ++c)
        if (world_.is_target(free[c])) any.push_back(pos_.back()[c]);
      return cnf_.or_n(std::move(any));
    }
    case GoalKind::Occupy: return o[static_cast<std::size_t>(world_.dense(*goal_.cell))];
    case GoalKind::Reach: {
      std::vector<Lit> all;
      for (std::size_t c = 0; c < n; ++c)
        all.push_back(goal_.configuration->test(static_cast<std::size_t>(free[c])) ? o[c] : -o[c]);
      // Redundant invariant, so that Z3 refutes a wrong particle count at once instead of
      // by exhausting all command sequences: large particles without sticky targets keep
      // their number; small ones and sticky targets never increase it.
      const std::size_t m = particles_;
      std::vector<Lit> live;
      for (Lit a : o)
        if (a != lit_false) live.push_back(a);
      std::vector<Lit> at_least(m + 2, lit_false);  // at_least[j]: >= j of the cells so far
      at_least[0] = lit_true;
      for (Lit a : live)
        for (std::size_t j = m + 1; j >= 1; --j) at_least[j] = cnf_.or2(at_least[j], cnf_.and2(a, at_least[j - 1]));
      all.push_back(-at_least[m + 1]);
      if (model_.large() && !model_.sticky && !has_exits_) all.push_back(at_least[m]);
      return cnf_.and_n(std::move(all));
    }
  }
  return lit_false;
}

Lit Encoding::at_least(const std::vector<Lit>& lits, std::size_t m) {
  if (m == 0) return lit_true;
  std::vector<Lit> c(m + 1, lit_false);  // c[j]: at least j of the literals so far
  c[0] = lit_true;
  for (Lit a : lits) {
    if (a == lit_false) continue;
    for (std::size_t j = m; j >= 1; --j) c[j] = cnf_.or2(c[j], cnf_.and2(a, c[j - 1]));
  }
  return c[m];
}

std::size_t Encoding::memory_bytes() const {
  std::size_t b = 0;
  for (const auto* table : {&occ_, &pos_, &cmd_})
    for (const auto& v : *table) b += sizeof(v) + v.capacity() * sizeof(Lit);
  for (const auto& per : part_)
    for (const auto& v : per) b += sizeof(v) + v.capacity() * sizeof(Lit);
  for (const auto* table : {&pre_, &seg_})
    for (const auto& per_dir : *table)
      for (const auto& v : per_dir) b += sizeof(v) + v.capacity() * sizeof(std::int32_t);
  return b + del_.capacity() * sizeof(Lit) + target_.size() / 8;
}

}  // namespace tilt::smt::detail
