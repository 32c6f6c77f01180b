// The small-particle search of the exact solver.
//
// A* over configurations (bitsets over the free cells, stored compactly in a ConfigStore)
// with the lower bound h(C) = the largest of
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
// be popped next) is scanned at once. Nodes are taken off the open list in batches whose
// scans and children are computed on all cores. Upper bound from the start: the caller's
// incumbent, greedy pair merging and the backward beam (the shortest that collects);
// nodes with f >= upper bound are never stored in the open list, so the search only ever
// looks for strictly shorter plans. A pair that can never merge proves infeasibility at
// once.
//
// Phases: A* with the triple (and axis) bounds first; when it has not finished after
// max(10,000, C(n,4)/2,000) nodes, the quadruple table is built and the search restarts
// with it. The first phase then costs a small fraction of the table's build, and
// instances that finish within it never pay for the table.
//
// Memory: everything the search owns (store, node table, open list, tables) is accounted
// and the search stops with LimitReached before the accounted bytes exceed
// Limits::max_memory_mb.
#include "tilt/plan/exact/small_search.hpp"

#include <algorithm>
#include <thread>

#include "tilt/plan/beam.hpp"

namespace tilt::plan::exact {

void NodeTable::clear() {
  g.clear();
  h.clear();
  known.clear();
  triple.clear();
  pending.clear();
  axis.clear();
  wit.clear();
}

void NodeTable::add(std::uint32_t g0, std::uint32_t h0, std::uint32_t known0, std::uint32_t triple0, bool pending0,
                    const std::uint8_t* axis0, std::uint64_t w0, std::uint64_t w1) {
  g.push_back(static_cast<std::uint16_t>(g0));
  h.push_back(static_cast<std::uint16_t>(h0));
  known.push_back(static_cast<std::uint16_t>(known0));
  triple.push_back(static_cast<std::uint16_t>(triple0));
  pending.push_back(pending0 ? 1 : 0);
  if (axes) axis.insert(axis.end(), axis0, axis0 + axes);
  if (witnesses) wit.insert(wit.end(), {w0, w1});
}

std::uint64_t NodeTable::memory_bytes() const {
  return g.capacity() * 2 + h.capacity() * 2 + axis.capacity() + known.capacity() * 2 + triple.capacity() * 2 +
         pending.capacity() + wit.capacity() * 8;
}

std::uint64_t NodeTable::next_growth_bytes() const {
  const auto grow = [](const auto& v, std::size_t per_node) -> std::uint64_t {
    if (v.capacity() - v.size() >= per_node) return 0;
    return std::max<std::uint64_t>(v.capacity(), per_node) * sizeof(v[0]);  // doubling
  };
  return grow(g, 1) + grow(h, 1) + grow(known, 1) + grow(triple, 1) + grow(pending, 1) +
         (axes ? grow(axis, axes) : 0) + (witnesses ? grow(wit, 2) : 0);
}

void OpenList::take(std::uint64_t f, std::size_t k, std::vector<std::uint32_t>& out) {
  auto& top = buckets_[f];
  k = std::min(k, top.size());
  out.assign(top.rbegin(), top.rbegin() + static_cast<std::ptrdiff_t>(k));
  top.resize(top.size() - k);
  entries_ -= k;
}

void ChildBatch::reset(std::size_t kids, std::size_t words) {
  bits.assign(kids * words, 0);
  kind.assign(kids, cut);
  hl.assign(kids, 0);
  hash.resize(kids);
  axes.assign(kids * max_axes, 0);
  win.assign(kids * 8, -1);
  triple.assign(kids, inf16);
}

SmallSearch::SmallSearch(const Engine& engine, const Bitset& start, const Limits& limits, const ExactOptions& options,
                         Deadline& clock, bool sub_swarm_anywhere, const Tables* shared)
    : engine_(engine), start_(start), limits_(limits), options_(options), clock_(clock),
      memory_limit_(limits.max_memory_mb * 1024 * 1024), sub_swarm_anywhere_(sub_swarm_anywhere),
      shared_tables_(shared != nullptr),
      // A shared table is only read: build_tables() builds nothing into it, and such a
      // search never restarts with quadruples (see sub_swarm_bound).
      T_(shared ? const_cast<Tables&>(*shared) : own_tables_) {
  r_.algorithm = "exact";
  r_.strategy = "astar-pairs";
}

PlanResult SmallSearch::run() {
  if (!prepare()) return std::move(*done_);
  while (true) {
    if (conclude()) return std::move(*done_);
    pop_batch();
    bound_batch();
    const Step step = settle_batch();
    if (step == Step::stop) return std::move(*done_);
    if (step == Step::restart) continue;
    expand_batch();
    if (!store_batch()) return std::move(*done_);
  }
}

// ---- before the search ----

bool SmallSearch::prepare() {
  build_tables();
  if (done_) return false;
  if (is_goal(A_, s_.data(), words_)) {
    r_.has_plan = true;
    r_.optimal = true;
    return stop(Status::Found, "start is already collected");
  }
  if (!root_bound()) return false;
  upper_bounds();
  if (!sub_swarm_bound()) return false;
  if (!meets_root()) return false;
  if (!shared_tables_ && options_.quadruples && T_.all.has_triples && !T_.quad.built && A_.n >= 4) {
    const auto n = static_cast<std::uint64_t>(A_.n);
    const std::uint64_t quads = n * (n - 1) * (n - 2) * (n - 3) / 24;
    if (quads <= max_quadruples)
      phase_budget_ = options_.quadruples_after ? *options_.quadruples_after : std::max<std::uint64_t>(10'000, quads / 2000);
  }
  init_search(h0_, w0_);
  fmin_ = h0_;
  if (T_.quad.built) forward_beams();
  // Small searches (most of them) go one node at a time on this thread: batches change
  // the order inside a bucket, and a thread costs more than such a search.
  lanes_wanted_ = std::min(options_.threads ? options_.threads : std::max(1u, std::thread::hardware_concurrency()), 8u);
  lanes_ = std::make_unique<Lanes>(1u);
  lane_cells_.resize(lanes_wanted_);
  if (options_.node_sub_swarm >= 4 && A_.cell < 0 && T_.all.has_pairs) {
    subs_ = std::make_unique<SubSwarms>(A_, T_, options_.node_sub_swarm_nodes, lanes_wanted_);
    lane_sub_.resize(lanes_wanted_);
  }
  return true;
}

void SmallSearch::build_tables() {
  A_ = build_automaton(engine_);
  words_ = A_.words;
  letters_ = static_cast<std::size_t>(A_.letters);
  // What the tables may still take (0 = no limit; at least one byte when the limit is spent).
  auto budget_left = [&]() -> std::uint64_t {
    return memory_limit_ ? std::max<std::uint64_t>(1, memory_limit_ - std::min(memory_limit_, held_bytes(A_, T_))) : 0;
  };
  if (!shared_tables_) {
    T_.all.cost_mask = (1u << A_.letters) - 1;
    build_pairs(A_, T_.all, budget_left(), clock_);
  }
  if (options_.cell) {
    const std::int32_t dc = engine_.world().dense(*options_.cell);
    if (dc == no_cell) {
      r_.status = Status::Infeasible;
      r_.note = "the asked cell is not free";
      done_ = std::move(r_);
      return;
    }
    set_target(A_, dc);
  }
  start_bits();
  // Greedy pair merging needs only the pairs; it runs before the longer builds, so that a
  // stop flag raised during them still leaves its plan.
  if (options_.greedy_incumbent && T_.all.has_pairs)
    greedy_ = greedy_letters(A_, T_, s_.data(), clock_, limits_.max_seconds);  // until the overall deadline
  if (!shared_tables_) {
    build_triples(A_, T_.all, budget_left(), clock_, limits_.max_seconds > 0 ? limits_.max_seconds / 4 : 0);
    if (options_.axis_bounds) build_axes(A_, T_, memory_limit_, clock_);
  }
  nb_ = T_.axes.size();
  if (!shared_tables_ && options_.quadruples && options_.quadruples_after && *options_.quadruples_after == 0) {
    build_quadruple_bounds(
        A_, T_, [&] { return memory_limit_ ? (memory_limit_ - std::min(memory_limit_, held_bytes(A_, T_))) / 2 : 0; },
        clock_, limits_.max_seconds > 0 ? limits_.max_seconds / 2 : 0, peak_, options_.fourth_cells);
  }
  name_strategy();
  peak_ = std::max(peak_, held_bytes(A_, T_));
}

// The start over dense indices (s_) and its cells.
void SmallSearch::start_bits() {
  const World& world = engine_.world();
  s_.assign(words_, 0);
  start_.for_each([&](std::size_t g) {
    const std::int32_t c = world.dense(static_cast<std::int32_t>(g));
    if (c != no_cell) s_[static_cast<std::size_t>(c) >> 6] |= std::uint64_t{1} << (c & 63);
  });
  cells_of(s_.data(), words_, cells0_);
}

void SmallSearch::name_strategy() {
  if (!T_.all.has_pairs) r_.strategy = "astar-no-pair-table";
  else if (T_.quad.built) r_.strategy = "astar-quadruples";
  else if (T_.all.has_triples) r_.strategy = "astar-triples";
  else r_.strategy = "astar-pairs";
  if (nb_) r_.strategy += "+axes";
}

bool SmallSearch::root_bound() {
  b0_.assign(nb_, 0);
  hl0_ = nb_ ? axis_bound(T_, cells0_, s_.data(), nullptr, b0_.data()) : 0;
  const Bound b = lower_bound(A_, T_, {.cells = cells0_, .bits = s_.data()});
  t0_ = b.triple;
  std::copy(b.witness, b.witness + 4, w0_);
  h0_ = b.h == inf16 ? inf16 : std::max(b.h, hl0_);
  if (h0_ == inf16) return stop(Status::Infeasible, "two particles can never be merged (pair graph)");
  r_.lower_bound = h0_;
  return true;
}

// Where no quadruple table can be built (more than 404 cells), the bound of a large start
// is the worst pair or triple (and the axis sum), far below the distance of a few
// particles far apart: on a 666-cell maze the worst pair needs 107 commands, four chosen
// particles 122. So the start's bound is raised to the exact distance of sub-swarms of 4,
// 5, ... particles (see pick_sub_swarm), each solved by a nested search (without this
// step, on this search's tables) within an eighth of the time left; the next size is
// tried only when one was proven. A nested lower bound holds whether or not it was
// proven. False when that answers the question.
bool SmallSearch::sub_swarm_bound() {
  const auto n = static_cast<std::uint64_t>(A_.n);
  const bool table_fits = n * (n - 1) * (n - 2) * (n - 3) / 24 <= max_quadruples;
  const std::size_t most = std::min(options_.sub_swarm, cells0_.size() - 1);
  if ((table_fits && !sub_swarm_anywhere_) || most < 4 || limits_.max_seconds <= 0 || !T_.all.has_pairs) return true;
  std::vector<std::int32_t> chosen;
  std::uint64_t best = 0;
  std::string found;
  for (std::size_t size = 4; size <= most && !clock_.expired(); ++size) {
    pick_sub_swarm(T_.all, cells0_, nullptr, 0, size, chosen);
    const double seconds = (limits_.max_seconds - clock_.elapsed()) / 8;
    if (seconds < 0.01) break;
    const PlanResult pr = solve_sub_swarm(chosen, seconds);
    if (pr.status == Status::Infeasible)
      return stop(Status::Infeasible, "a sub-swarm of " + std::to_string(chosen.size()) + " particles can never be collected");
    if (pr.lower_bound > best) {
      best = pr.lower_bound;
      found = std::to_string(chosen.size()) + "-particle sub-swarm to " + std::to_string(best) +
              (pr.optimal ? " (its optimum)" : " (its lower bound)");
    }
    if (!pr.optimal) break;
  }
  if (best > h0_ && best < inf16) {
    h0_ = static_cast<std::uint32_t>(best);
    r_.lower_bound = std::max<std::uint64_t>(r_.lower_bound, best);
    r_.strategy += "+sub-swarm";
    sub_note_ = "; start bound raised by a " + found;
  }
  return true;
}

// The nested search of one sub-swarm: this search's limits but `seconds`, its tables (it
// counts them in its own memory), neither incumbent nor sub-swarms of its own.
PlanResult SmallSearch::solve_sub_swarm(const std::vector<std::int32_t>& chosen, double seconds) {
  Limits sub = limits_;
  sub.max_nodes = 0;
  sub.max_seconds = seconds;
  ExactOptions o = options_;
  o.incumbent.reset();
  o.sub_swarm = 0;
  o.node_sub_swarm = 0;
  o.quadruples = false;
  o.progress = nullptr;
  Bitset part(start_.size());
  for (const std::int32_t c : chosen)
    part.set(static_cast<std::size_t>(engine_.world().free_cells()[static_cast<std::size_t>(c)]));
  Deadline sub_clock(sub.max_seconds);
  PlanResult pr = SmallSearch(engine_, part, sub, o, sub_clock, false, &T_).run();
  peak_ = std::max(peak_, pr.peak_memory_mb << 20);
  return pr;
}

// The caller's incumbent (checked), greedy pair merging and the backward beam.
void SmallSearch::upper_bounds() {
  inc_ = caller_incumbent(engine_, start_, options_, options_.cell);
  if (greedy_) {
    inc_.record("greedy " + std::to_string(greedy_->size()));
    if (greedy_->size() < inc_.length) inc_.offer(to_plan(A_, *greedy_));
  }
  if (options_.greedy_incumbent && options_.beam_width > 0) backward_beam();
}

// The backward beam is near-optimal on these worlds (within a few commands) and far
// cheaper than the search; it gets a tenth of the time left at most.
void SmallSearch::backward_beam() {
  Limits bl;
  bl.max_memory_mb = limits_.max_memory_mb;
  bl.max_seconds = limits_.max_seconds > 0 ? std::max(0.01, (limits_.max_seconds - clock_.elapsed()) / 10) : 0;
  BeamOptions bo;
  bo.width = options_.beam_width;
  bo.cell = options_.cell;
  const PlanResult b = beam_collect_shortened(engine_, start_, bl, bo);
  if (!b.has_plan) return;
  inc_.record("backward beam " + std::to_string(b.plan.size()));
  if (b.plan.size() < inc_.length && collects(engine_, start_, b.plan, options_.cell)) inc_.offer(b.plan);
}

// The forward beams' plans as tighter upper bounds (see forward_beam: both rankings),
// with the quadruple table in force; together at most a tenth of the time left.
void SmallSearch::forward_beams() {
  if (!options_.greedy_incumbent || options_.forward_beam_width == 0 || !T_.quad.built) return;
  const double left = limits_.max_seconds > 0 ? limits_.max_seconds - clock_.elapsed() : 0;
  if (limits_.max_seconds > 0 && left <= 0) return;
  std::string found;
  const std::uint64_t below = inc_.length;  // each beam on its own (a tighter cut changes what a beam keeps)
  for (const double weight : {0.0, 3.0}) {
    auto f = forward_beam(A_, T_, s_.data(), options_.forward_beam_width, weight, below, clock_,
                          limits_.max_seconds > 0 ? clock_.elapsed() + left / 20 : 0);
    found += std::string(found.empty() ? "" : "/") + (f ? std::to_string(f->size()) : std::string("none"));
    if (f && f->size() < inc_.length) {
      inc_.offer(to_plan(A_, *f));
      goal_parent_ = ConfigStore::no_node;
      if (inc_.length < ub_) ub_ = inc_.length;
    }
  }
  inc_.record("forward beams " + found);
}

// The search's cut ub_ from the best plan (also capped by the horizon and by the 16-bit
// depths); false when the root's bound already meets it.
bool SmallSearch::meets_root() {
  ub_ = inc_.length;
  if (limits_.max_horizon && ub_ > limits_.max_horizon + std::uint64_t{1}) ub_ = limits_.max_horizon + std::uint64_t{1};
  if (ub_ > inf16 - 1) ub_ = inf16 - 1;
  if (h0_ < ub_) return true;
  if (inc_.length != no_bound && h0_ >= inc_.length) {
    r_.optimal = true;
    r_.lower_bound = inc_.length;
    return stop(Status::Found, inc_.note + "upper bound meets the lower bound of the start");
  }
  return stop(Status::LimitReached, inc_.note + "no plan within the horizon");
}

void SmallSearch::init_search(std::uint32_t h_root, const std::int32_t* w_root) {
  store_ = ConfigStore(words_);
  nodes_.clear();
  nodes_.axes = nb_;
  nodes_.witnesses = T_.quad.built;
  open_.clear();
  store_.insert(s_.data(), ConfigStore::no_node, Direction::Up);
  nodes_.add(0, h_root, h_root, t0_, false, b0_.data(), pack_witness(w_root), no_witness);
  open_.push(0, h_root);
}

// ---- the loop ----

// Ends the search when every open node has f >= ub (or the open list is empty).
bool SmallSearch::conclude() {
  fmin_ = open_.first_at_or_after(fmin_);
  if (fmin_ < ub_ && fmin_ < open_.buckets()) {
    r_.lower_bound = std::max<std::uint64_t>(r_.lower_bound, fmin_);
    return false;
  }
  materialize_goal();
  if (inc_.length != no_bound && inc_.length <= ub_) {
    r_.optimal = true;
    r_.lower_bound = inc_.length;
    return !stop(Status::Found, inc_.note + "optimal (A* lower bound met the best plan)");
  }
  if (inc_.length == no_bound && !cut_by_cap_)
    return !stop(Status::Infeasible, inc_.note + "reachable configurations exhausted, none collected");
  r_.lower_bound = std::max<std::uint64_t>(r_.lower_bound, ub_);
  return !stop(Status::LimitReached, inc_.note + "no plan within the horizon");
}

// A batch from the top of the smallest bucket, topmost first. After `parallel_after`
// nodes the batches grow to ExactOptions::batch and the lanes to all cores.
void SmallSearch::pop_batch() {
  if (batch_ == 1 && r_.nodes_expanded >= options_.parallel_after) {
    batch_ = std::max<std::size_t>(1, options_.batch);
    if (lanes_wanted_ > 1) lanes_ = std::make_unique<Lanes>(lanes_wanted_);
  }
  open_.take(fmin_, batch_, popped_);
}

// Full bounds of the popped nodes that still have only their cheap bound (a node popped
// twice in one batch is scanned once), and the sub-swarm bounds of those to be expanded,
// on all lanes. The sub-swarm queries read the cache as it was before the batch: what
// they prove is added in batch order (settle_batch), so the results do not depend on
// the lanes.
void SmallSearch::bound_batch() {
  const std::size_t p = popped_.size();
  scan_.assign(p, 0);
  ask_.assign(p, 0);
  bool any = false;
  for (std::size_t k = 0; k < p; ++k)
    if (nodes_.pending[popped_[k]]) {
      nodes_.pending[popped_[k]] = 0;
      scan_[k] = 1;
      any = true;
    }
  if (subs_ && !(phase_budget_ && !T_.quad.built)) {
    for (std::size_t k = 0; k < p; ++k)
      ask_[k] = std::find(popped_.begin(), popped_.begin() + static_cast<std::ptrdiff_t>(k), popped_[k]) ==
                popped_.begin() + static_cast<std::ptrdiff_t>(k);
    any = true;
    sub_log_.resize(p);
    for (auto& log : sub_log_) log.clear();
  }
  bound_of_.assign(p, Scan{});
  sub_lb_.assign(p, no_sub_bound);
  if (!any) return;
  const std::uint64_t ub_batch = ub_;
  lanes_->run(p, [&](std::size_t k, unsigned lane) {
    if (!scan_[k] && !ask_[k]) return;
    const std::uint32_t id = popped_[k];
    auto& cs = lane_cells_[lane];
    cells_of(store_.config(id), words_, cs);
    if (scan_[k]) {
      std::int32_t win[8];  // the two inherited witnesses
      for (int x = 0; x < 2; ++x) unpack_witness(nodes_.witness(id, x), win + 4 * x);
      // A node whose bound reaches ub - g is cut: the scans stop there.
      const std::uint64_t g = nodes_.g[id];
      const auto enough = static_cast<std::uint32_t>(std::min<std::uint64_t>(inf16, ub_batch > g ? ub_batch - g : 0));
      bound_of_[k] = full_scan(A_, T_, cs, store_.config(id), nodes_.triple[id], nodes_.known[id], win, enough);
    }
    if (ask_[k]) ask_sub_swarm(k, lane, cs, ub_batch);
  });
}

// The sub-swarm query of popped item k (see ExactOptions::node_sub_swarm), when the node
// is to be expanded now: its bound into sub_lb_[k].
void SmallSearch::ask_sub_swarm(std::size_t k, unsigned lane, const std::vector<std::int32_t>& cells,
                                std::uint64_t ub_batch) {
  const std::uint32_t id = popped_[k];
  const Scan& b = bound_of_[k];
  if (b.done && b.h == inf16) return;
  const std::uint64_t g = nodes_.g[id], hf = std::max<std::uint32_t>(nodes_.h[id], b.done ? b.h : 0);
  if (g + hf > fmin_ || g + hf >= ub_batch || cells.size() < 3) return;
  if (options_.node_sub_swarm_depth && g > options_.node_sub_swarm_depth) return;
  // Its two witness quadruples (then pick_sub_swarm adds the farthest particles).
  std::int32_t win[8];
  if (b.done) {
    std::copy(b.worst, b.worst + 4, win);
    std::copy(b.kept, b.kept + 4, win + 4);
  } else {
    for (int x = 0; x < 2; ++x) unpack_witness(nodes_.witness(id, x), win + 4 * x);
  }
  const std::size_t size = std::min<std::size_t>(options_.node_sub_swarm, SubSwarms::max_size);
  auto& sub = lane_sub_[lane];
  pick_sub_swarm(T_.all, cells, win, 8, size, sub);
  // Enough to leave the current bucket (not to cut the node: where the upper bound is
  // further away, proving more costs more and a node raised again is queried again).
  const auto target = static_cast<std::uint32_t>(std::min<std::uint64_t>(inf16, std::min(ub_batch, fmin_ + 1) - g));
  sub_lb_[k] = subs_->bound(lane, sub.data(), static_cast<int>(sub.size()), target, sub_log_[k]);
}

// In batch order: raised bounds go back to the open list, the rest is to be expanded.
SmallSearch::Step SmallSearch::settle_batch() {
  expand_.clear();
  for (std::size_t k = 0; k < popped_.size(); ++k) {
    const std::uint32_t id = popped_[k];
    const std::uint32_t g = nodes_.g[id];
    if (subs_ && ask_[k]) subs_->commit(sub_log_[k]);
    if (bound_of_[k].done && !settle_scan(id, g, bound_of_[k])) continue;
    if (sub_lb_[k] != no_sub_bound && !settle_sub_swarm(id, g, sub_lb_[k])) continue;
    if (phase_budget_ && ++phase_nodes_ > phase_budget_) {
      phase_budget_ = 0;
      if (restart_with_quadruples()) return Step::restart;
    }
    ++r_.nodes_expanded;
    if (!count_expansion(g)) return Step::stop;
    // A node re-pushed after a shorter path was found may be expanded twice; harmless.
    expand_.push_back({id, g, nodes_.h[id], nodes_.triple[id], {nodes_.witness(id, 0), nodes_.witness(id, 1)}});
  }
  return Step::expand;
}

// A popped node's scan: its witnesses and bound; whether it is to be expanded now.
bool SmallSearch::settle_scan(std::uint32_t id, std::uint32_t g, const Scan& b) {
  nodes_.triple[id] = static_cast<std::uint16_t>(std::min<std::uint32_t>(b.t, inf16 - 1));
  if (nodes_.witnesses) {
    nodes_.wit[2 * std::size_t{id}] = pack_witness(b.worst);
    nodes_.wit[2 * std::size_t{id} + 1] = pack_witness(b.kept);
  }
  if (b.h == inf16) return false;  // some pair or triple never merges: a dead end
  const std::uint32_t hf = std::max<std::uint32_t>(b.h, nodes_.h[id]);
  nodes_.h[id] = static_cast<std::uint16_t>(hf);
  if (g + hf >= ub_) {
    if (inc_.length == no_bound) cut_by_cap_ = true;
    nodes_.pending[id] = 1;  // the scan may have stopped early: again if a shorter path re-opens it
    return false;
  }
  if (g + hf > fmin_) {
    open_.push(id, g + hf);
    return false;
  }
  return true;
}

// A node's sub-swarm bound `lb` (ask_sub_swarm): whether it is still to be expanded now
// (false: raised to a later bucket, cut or a dead end).
bool SmallSearch::settle_sub_swarm(std::uint32_t id, std::uint32_t g, std::uint32_t lb) {
  if (lb == inf16) return false;  // a part that never collects
  if (lb <= nodes_.h[id]) return true;
  ++sub_raised_;
  nodes_.h[id] = static_cast<std::uint16_t>(lb);
  if (g + lb >= ub_) {
    ++sub_cut_;
    if (inc_.length == no_bound) cut_by_cap_ = true;
    return false;
  }
  if (g + lb > fmin_) {
    open_.push(id, g + lb);
    return false;
  }
  return true;
}

// The end of the first phase: the quadruple table (and its lists) within half the memory
// left and the rest of the time limit, then a fresh search with it from the root. False
// when the table could not be built (the search goes on as it was).
bool SmallSearch::restart_with_quadruples() {
  std::uint64_t held = 0;  // the build's bytes on top of the search's
  const std::uint64_t before = memory_now() - held_bytes(A_, T_);
  // The lists before the forward beams: with their bounds the beams find better plans.
  build_quadruple_bounds(
      A_, T_, [&] { return memory_limit_ ? (memory_limit_ - std::min(memory_limit_, memory_now())) / 2 : 0; }, clock_,
      limits_.max_seconds, held, options_.fourth_cells);
  peak_ = std::max({peak_, before + held, memory_now()});
  if (!T_.quad.built) return false;
  name_strategy();
  r_.strategy += " (after " + std::to_string(r_.nodes_expanded) + " nodes with triples)";
  const Bound b = lower_bound(A_, T_, {.cells = cells0_, .bits = s_.data()});
  t0_ = b.triple;
  const std::uint32_t h1 = std::max<std::uint32_t>(std::max(b.h, hl0_), static_cast<std::uint32_t>(r_.lower_bound));
  materialize_goal();
  cut_by_cap_ = false;  // a fresh, complete search starts
  if (h1 >= ub_) {      // the loop head concludes
    open_.clear();
    if (inc_.length == no_bound) cut_by_cap_ = true;
    return true;
  }
  forward_beams();
  init_search(h1, b.witness);
  fmin_ = h1;
  peak_ = std::max(peak_, held_bytes(A_, T_));
  return true;
}

// The node, time and progress bookkeeping of one expansion; false when a limit stops.
bool SmallSearch::count_expansion(std::uint32_t g) {
  if (limits_.max_nodes && r_.nodes_expanded > limits_.max_nodes) {
    materialize_goal();
    return stop(Status::LimitReached, inc_.note + "node limit reached");
  }
  if ((r_.nodes_expanded & 255) != 0) return true;
  if (clock_.expired()) {
    materialize_goal();
    return stop(Status::LimitReached, inc_.note + "time limit reached");
  }
  if (options_.progress)
    options_.progress->update(r_.nodes_expanded, g, fmin_,
                              inc_.length == no_bound ? std::nullopt : std::optional<std::uint64_t>(inc_.length));
  return true;
}

// The children: images (one table lookup per particle), their cheap bounds and, for those
// not cut, the store lookup and (current bucket) the full scan — read-only work on all
// lanes, results in the batch's slots.
void SmallSearch::expand_batch() {
  kids_.reset(expand_.size() * letters_, words_);
  const std::uint64_t ub_now = ub_, f_now = fmin_;
  lanes_->run(expand_.size() * letters_,
              [&](std::size_t k, unsigned lane) { make_child(k, lane_cells_[lane], ub_now, f_now); });
}

void SmallSearch::make_child(std::size_t k, std::vector<std::int32_t>& cs, std::uint64_t ub_now, std::uint64_t f_now) {
  const Expand& e = expand_[k / letters_];
  const int a = static_cast<int>(k % letters_);
  std::uint64_t* child = kids_.bits.data() + k * words_;
  cs.clear();
  image(A_, a, store_.config(e.id), child, words_);
  if (is_goal(A_, child, words_)) {
    kids_.kind[k] = ChildBatch::goal;
    return;
  }
  const std::uint64_t gc = std::uint64_t{e.g} + 1;
  if (gc + 1 >= ub_now) return;  // a non-goal child needs one more command
  // Cheap bounds first: the parent's minus one, the images of its witness quadruples, the
  // axis bound. A child they cut is never stored.
  std::uint32_t h = e.hp > 0 ? e.hp - 1 : 0;
  for (int x = 0; x < 2; ++x) {
    std::int32_t* win = kids_.win.data() + k * 8 + 4 * x;
    witness_image(A_, a, e.pw[x], win);
    if (win[0] < 0) continue;
    const std::uint32_t v = T_.quad.q4(win[0], win[1], win[2], win[3]);
    if (v >= T_.quad.dead()) {  // never merges: a dead end
      kids_.kind[k] = ChildBatch::dead;
      return;
    }
    h = std::max(h, v);
  }
  if (gc + h >= ub_now) return;
  if (nb_) {
    cells_of(child, words_, cs);
    std::uint8_t floor[max_axes];
    axis_floors(T_, nodes_.axis.data() + static_cast<std::size_t>(e.id) * nb_, a, floor);
    h = std::max(h, axis_bound(T_, cs, child, floor, kids_.axes.data() + k * max_axes));
  }
  kids_.hl[k] = h;
  if (gc + h >= ub_now) return;
  kids_.hash[k] = store_.hash(child);
  kids_.kind[k] = store_.find(child, kids_.hash[k]) != ConfigStore::no_node ? ChildBatch::stored : ChildBatch::fresh;
  // A new child that enters the current bucket would be popped next: its full scan now
  // (one it cuts is never stored). Children of higher buckets keep the lazy scan: many of
  // them are never popped.
  if (kids_.kind[k] == ChildBatch::fresh && gc + h == f_now) scan_child_now(k, e, cs, ub_now);
}

void SmallSearch::scan_child_now(std::size_t k, const Expand& e, std::vector<std::int32_t>& cs, std::uint64_t ub_now) {
  const std::uint64_t* child = kids_.bits.data() + k * words_;
  const std::uint64_t gc = std::uint64_t{e.g} + 1;
  if (!nb_) cells_of(child, words_, cs);
  std::int32_t* win = kids_.win.data() + k * 8;
  const Scan sc = full_scan(A_, T_, cs, child, e.t > 0 ? e.t - 1 : 0, e.hp > 0 ? e.hp - 1 : 0, win,
                            static_cast<std::uint32_t>(std::min<std::uint64_t>(inf16, ub_now - gc)));
  if (sc.h == inf16) {
    kids_.kind[k] = ChildBatch::dead;
    return;
  }
  std::copy(sc.worst, sc.worst + 4, win);
  std::copy(sc.kept, sc.kept + 4, win + 4);
  kids_.triple[k] = std::min<std::uint32_t>(sc.t, inf16 - 1);
  kids_.hl[k] = std::max(kids_.hl[k], sc.h);
  if (gc + kids_.hl[k] >= ub_now) kids_.kind[k] = ChildBatch::cut;
}

// Store and open list, last node of the batch first (so that the first node of a batch
// has its children on top: the search stays depth-first inside a bucket). The store's
// buckets of the next few children are fetched ahead (they are cache misses, one after
// the other here).
bool SmallSearch::store_batch() {
  to_store_.clear();
  for (std::size_t x = expand_.size(); x-- > 0;)
    for (std::size_t a = 0; a < letters_; ++a) {
      const auto kind = kids_.kind[x * letters_ + a];
      if (kind == ChildBatch::fresh || kind == ChildBatch::stored) to_store_.push_back(static_cast<std::uint32_t>(x * letters_ + a));
    }
  constexpr std::size_t fetch_ahead = 8;
  for (fetched_ = 0; fetched_ < std::min(fetch_ahead, to_store_.size()); ++fetched_)
    store_.prefetch(kids_.hash[to_store_[fetched_]]);
  for (std::size_t x = expand_.size(); x-- > 0;) {
    for (std::size_t a = 0; a < letters_; ++a)
      if (!store_child(x, a)) return false;
    peak_ = std::max(peak_, memory_now());
    if (store_.size() >= ConfigStore::max_nodes() - 8) {
      materialize_goal();
      return stop(Status::LimitReached, inc_.note + "node store full");
    }
  }
  return true;
}

// One child: a shorter plan, or a node stored (new, or reached by a shorter path) and
// pushed; false when the memory limit stops the search.
bool SmallSearch::store_child(std::size_t x, std::size_t a) {
  const Expand& e = expand_[x];
  const std::size_t k = x * letters_ + a;
  const std::uint64_t gc = std::uint64_t{e.g} + 1;
  const auto kind = kids_.kind[k];
  if (kind == ChildBatch::goal) {
    if (gc < inc_.length) {
      inc_.length = gc;
      goal_parent_ = e.id;
      goal_letter_ = static_cast<int>(a);
      if (gc < ub_) ub_ = gc;
    }
    return true;
  }
  if (kind == ChildBatch::dead) return true;
  if (kind == ChildBatch::cut || gc + 1 >= ub_) {  // by its bound, or it needs one more command
    if (inc_.length == no_bound) cut_by_cap_ = true;
    return true;
  }
  if (memory_limit_ && memory_now() + store_.next_growth_bytes() + nodes_.next_growth_bytes() + 64 > memory_limit_) {
    materialize_goal();
    return stop(Status::LimitReached, inc_.note + "memory limit reached");
  }
  if (fetched_ < to_store_.size()) store_.prefetch(kids_.hash[to_store_[fetched_++]]);
  auto [cid, inserted] = store_.insert(kids_.bits.data() + k * words_, kids_.hash[k], e.id, A_.dirs[a]);
  std::uint32_t h;
  if (!inserted) {
    if (nodes_.g[cid] <= gc) return true;
    store_.set_parent(cid, e.id, A_.dirs[a]);
    nodes_.g[cid] = static_cast<std::uint16_t>(gc);
    h = nodes_.h[cid];
  } else {  // a new configuration (one found in the store before stays there)
    // One command lowers the true distance by at most one: hp - 1 is a valid start. The
    // scan (when popped) starts from this path bound, not from the axis bound: the worst
    // triple it finds seeds the quadruple bound.
    const std::uint32_t known = e.hp > 0 ? e.hp - 1 : 0;
    const bool scanned = kids_.triple[k] != inf16;
    const std::uint32_t parent_t = nodes_.triple[e.id];
    h = kids_.hl[k];
    nodes_.add(static_cast<std::uint32_t>(gc), h, known, scanned ? kids_.triple[k] : parent_t > 0 ? parent_t - 1 : 0,
               !scanned, kids_.axes.data() + k * max_axes, pack_witness(kids_.win.data() + k * 8),
               pack_witness(kids_.win.data() + k * 8 + 4));
  }
  if (h == inf16) return true;  // some pair or triple never merges: a dead end
  if (gc + h >= ub_) {
    if (inc_.length == no_bound) cut_by_cap_ = true;
    return true;
  }
  open_.push(cid, std::max<std::uint64_t>(gc + h, fmin_));
  return true;
}

// ---- results ----

std::uint64_t SmallSearch::memory_now() const {
  return held_bytes(A_, T_) + store_.memory_bytes() + nodes_.memory_bytes() + open_.memory_bytes() +
         (subs_ ? subs_->memory_bytes() : 0);
}

// The plan the search found (kept as its last node and letter) becomes the incumbent's.
void SmallSearch::materialize_goal() {
  if (goal_parent_ == ConfigStore::no_node) return;
  inc_.plan = store_.path(goal_parent_);
  inc_.plan.push_back(A_.dirs[static_cast<std::size_t>(goal_letter_)]);
  inc_.has_plan = true;
  goal_parent_ = ConfigStore::no_node;
}

// Ends the run with status `st` (into done_); returns false, for `return stop(...)`.
bool SmallSearch::stop(Status st, const std::string& remark) {
  if (inc_.has_plan) {
    r_.plan = inc_.plan;
    r_.has_plan = true;
  }
  r_.note = (inc_.tried.empty() ? "" : "upper bounds: " + inc_.tried) + sub_note_;
  if (subs_) {
    const SubSwarms::Stats ss = subs_->stats();
    r_.note += "; node sub-swarms: " + std::to_string(ss.queries) + " queries (" + std::to_string(ss.cached) +
               " cached), " + std::to_string(ss.searches) + " searches (" + std::to_string(ss.spent) +
               " out of nodes) of " + std::to_string(ss.nodes) + " nodes, " +
               std::to_string(sub_raised_) + " nodes raised, " + std::to_string(sub_cut_) + " cut";
  }
  r_.peak_memory_mb = mib(peak_);
  done_ = finished(r_, st, remark, clock_.elapsed());
  return false;
}

}  // namespace tilt::plan::exact
