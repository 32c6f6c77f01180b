#include "tilt/core/engine.hpp"

#include "tilt/core/limits.hpp"

#include <algorithm>
#include <bit>

namespace tilt {
namespace {

// out = shift(src & mask, s) | (src & ~mask), in place; s > 0 moves bits to higher
// indices. Bits that move never leave the grid because mask only holds cells whose
// neighbour is free.
void masked_shift(std::uint64_t* w, const std::uint64_t* m, std::size_t n, std::int64_t s) {
  if (s > 0) {
    const std::size_t q = static_cast<std::size_t>(s) >> 6;
    const unsigned r = static_cast<unsigned>(s & 63);
    for (std::size_t j = n; j-- > 0;) {
      std::uint64_t moved = 0;
      if (j >= q) {
        moved = (w[j - q] & m[j - q]) << r;
        if (r && j >= q + 1) moved |= (w[j - q - 1] & m[j - q - 1]) >> (64 - r);
      }
      w[j] = (w[j] & ~m[j]) | moved;
    }
  } else {
    const std::size_t q = static_cast<std::size_t>(-s) >> 6;
    const unsigned r = static_cast<unsigned>((-s) & 63);
    for (std::size_t j = 0; j < n; ++j) {
      std::uint64_t moved = 0;
      if (j + q < n) {
        moved = (w[j + q] & m[j + q]) >> r;
        if (r && j + q + 1 < n) moved |= (w[j + q + 1] & m[j + q + 1]) << (64 - r);
      }
      w[j] = (w[j] & ~m[j]) | moved;
    }
  }
}

// Discrete moves of large particles, visiting only occupied cells: each run of consecutive
// particles along d is resolved once (it moves iff the cell beyond its front is free and
// empty); a particle that reaches an already resolved one adopts its answer. Cost is
// proportional to the particles plus n/64 words, not to the free cells.
std::size_t large_discrete_sparse(const World& world, Bitset& config, Direction d, bool sticky, std::size_t* lost) {
  const std::size_t nw = config.word_count();
  thread_local std::vector<std::uint64_t> decided, moves;
  thread_local std::vector<std::int32_t> run, movers;
  decided.assign(nw, 0);
  moves.assign(nw, 0);
  movers.clear();
  auto test = [](const std::vector<std::uint64_t>& b, std::size_t i) { return (b[i >> 6] >> (i & 63)) & 1u; };
  auto set = [](std::vector<std::uint64_t>& b, std::size_t i) { b[i >> 6] |= std::uint64_t{1} << (i & 63); };
  const std::uint64_t* w = config.words();
  for (std::size_t wi = 0; wi < nw; ++wi) {
    std::uint64_t bits = w[wi];
    while (bits) {
      const std::size_t c = (wi << 6) + static_cast<std::size_t>(std::countr_zero(bits));
      bits &= bits - 1;
      if (test(decided, c)) continue;
      run.clear();
      auto cur = static_cast<std::int32_t>(c);
      bool mv = false;
      while (true) {
        run.push_back(cur);
        const std::int32_t a = world.neighbour(cur, d);
        if (a == no_cell) break;
        const auto ua = static_cast<std::size_t>(a);
        if (!config.test(ua)) {
          mv = true;
          break;
        }
        if (test(decided, ua)) {
          mv = test(moves, ua);
          break;
        }
        cur = a;
      }
      for (const auto r : run) {
        set(decided, static_cast<std::size_t>(r));
        if (mv) {
          set(moves, static_cast<std::size_t>(r));
          movers.push_back(r);
        }
      }
    }
  }
  for (const auto r : movers) config.reset(static_cast<std::size_t>(r));
  std::size_t absorbed = 0;
  const Bitset& target = world.target_mask();
  const Bitset& exit = world.exit_mask();
  for (const auto r : movers) {
    const auto a = static_cast<std::size_t>(world.neighbour(r, d));
    if (exit.test(a)) {
      if (lost) ++*lost;
    } else if (sticky && target.test(a)) {
      ++absorbed;
    } else {
      config.set(a);
    }
  }
  return absorbed;
}


// Clears the occupied exit cells of `config` and adds their number to `lost`.
void drop_exits(const World& world, Bitset& config, std::size_t* lost) {
  if (lost) {
    Bitset on = config;
    on &= world.exit_mask();
    *lost += on.count();
  }
  config.and_not(world.exit_mask());
}

}  // namespace

std::int32_t lone_move(const World& world, MoveKind move, std::int32_t c, Direction d) {
  if (move == MoveKind::Discrete) {
    const auto nb = world.neighbour(c, d);
    return nb == no_cell ? c : nb;
  }
  // A slide ends at the first exit it reaches (the particle is lost there), as the
  // engine's slide table says; it never passes one.
  for (auto nb = world.neighbour(c, d); nb != no_cell; nb = world.neighbour(c, d)) {
    c = nb;
    if (world.is_exit(c)) break;
  }
  return c;
}

std::uint64_t engine_bytes(const World& world) {
  const auto grid = static_cast<std::uint64_t>(world.grid_size());
  const auto free = static_cast<std::uint64_t>(world.free_count());
  return 2 * static_cast<std::uint64_t>(world.dimensions()) * (grid / 8 + 8 * grid + 8 * free);
}

Engine::Engine(const World& world, Model model) : world_(&world), model_(model), has_exits_(!world.exits().empty()) {
  model_.sticky = sticky_targets(world, model);
  const auto n = static_cast<std::size_t>(world.grid_size());
  const std::int64_t w = world.width(), plane = std::int64_t{world.width()} * world.height();
  shift_ = {-w, w, -1, 1, -plane, plane};
  // Linear in the grid, but seconds on the largest worlds: the question's deadline is
  // polled every 2^20 cells walked (a no-op outside a scope; small engines never poll, so
  // one built to finish an answer after the deadline is built).
  std::size_t walked = 0;
  for (auto d : all_directions) {
    const auto k = static_cast<std::size_t>(d);
    movable_[k] = Bitset(n);
    stop_[k].assign(n, no_cell);
    seg_of_[k].assign(n, no_cell);
    for (auto i : world.free_cells())
      if (world.neighbour(i, d) != no_cell) movable_[k].set(static_cast<std::size_t>(i));
    // Segments: start at each front cell (no free neighbour ahead), walk backwards.
    for (auto i : world.free_cells()) {
      if (world.neighbour(i, d) != no_cell) continue;
      const auto id = static_cast<std::int32_t>(seg_begin_[k].size());
      seg_begin_[k].push_back(static_cast<std::int32_t>(seg_cells_[k].size()));
      // A slide stops at the first exit on its way (the particle is lost there).
      std::int32_t stop = i;
      for (std::int32_t c = i; c != no_cell; c = world.neighbour(c, opposite(d))) {
        if ((++walked & 0xFFFFF) == 0) check_budget_in_scope("building the motion tables");
        seg_cells_[k].push_back(c);
        seg_of_[k][static_cast<std::size_t>(c)] = id;
        if (world.is_exit(c)) stop = c;
        stop_[k][static_cast<std::size_t>(c)] = stop;
      }
    }
    seg_begin_[k].push_back(static_cast<std::int32_t>(seg_cells_[k].size()));
  }
}

Bitset Engine::start(std::size_t* delivered, std::size_t* lost) const {
  Bitset b = world_->initial();
  if (lost) *lost = 0;
  drop_exits(*world_, b, lost);
  std::size_t absorbed = 0;
  if (model_.sticky) {
    const auto before = b.count();
    b.and_not(world_->target_mask());
    absorbed = before - b.count();
  }
  if (delivered) *delivered = absorbed;
  return b;
}

std::size_t Engine::apply(Bitset& config, Direction d, std::size_t* lost) const {
  if (model_.large()) return apply_large(config, d, lost);
  if (model_.maximal())
    apply_small_maximal(config, d);
  else
    apply_small_discrete(config, d);
  if (has_exits_) drop_exits(*world_, config, lost);
  return 0;
}

std::size_t Engine::apply(Bitset& config, const Plan& plan, std::size_t* lost) const {
  std::size_t absorbed = 0;
  for (auto d : plan) absorbed += apply(config, d, lost);
  return absorbed;
}

std::size_t Engine::apply_counted(Bitset& config, std::vector<std::uint32_t>& count, Direction d,
                                  std::size_t* delivered) const {
  std::size_t lost = 0;
  if (model_.large()) {  // one particle per cell: counts stay 1
    const std::size_t got = apply(config, d, &lost);
    if (delivered) *delivered += got;
    std::fill(count.begin(), count.end(), 0);
    config.for_each([&](std::size_t i) { count[i] = 1; });
    return lost;
  }
  // Small particles move independently: follow each occupied cell, adding up counts.
  std::vector<std::uint32_t> next(count.size(), 0);
  config.for_each([&](std::size_t i) {
    const auto j = track(config, static_cast<std::int32_t>(i), d);
    if (j == no_cell)
      lost += count[i];
    else
      next[static_cast<std::size_t>(j)] += count[i];
  });
  apply(config, d);
  count = std::move(next);
  return lost;
}

void Engine::apply_small_discrete(Bitset& config, Direction d) const {
  const auto k = static_cast<std::size_t>(d);
  masked_shift(config.words(), movable_[k].words(), config.word_count(), shift_[k]);
}

void Engine::apply_small_maximal(Bitset& config, Direction d) const {
  const auto& stop = stop_[static_cast<std::size_t>(d)];
  // Destinations are written into a fresh bitset: a stop cell may precede its source.
  Bitset out(config.size());
  config.for_each([&](std::size_t i) { out.set(static_cast<std::size_t>(stop[i])); });
  config = std::move(out);
}

std::size_t Engine::apply_large(Bitset& config, Direction d, std::size_t* lost) const {
  if (!model_.maximal()) return large_discrete_sparse(*world_, config, d, model_.sticky, lost);
  const auto k = static_cast<std::size_t>(d);
  const auto& cells = seg_cells_[k];
  const auto& begin = seg_begin_[k];
  const bool sticky = model_.sticky;
  const Bitset& target = world_->target_mask();
  const Bitset& exit = world_->exit_mask();
  std::size_t absorbed = 0;
  const std::size_t segments = begin.size() - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const auto* c = cells.data() + begin[s];
    const auto len = static_cast<std::size_t>(begin[s + 1] - begin[s]);
    if (len < 2) continue;  // a lone cell cannot move anything
    // Maximal: pack at the far end; behind the frontmost absorbing cell (sticky target or
    // exit) every particle slides into the nearest one ahead of it.
    std::size_t dest = 0;
    enum { None, Deliver, Lose } absorbing = None;
    for (std::size_t p = 0; p < len; ++p) {
      const auto cell = static_cast<std::size_t>(c[p]);
      if (has_exits_ && exit.test(cell)) {
        absorbing = Lose;
        continue;
      }
      if (sticky && target.test(cell)) {
        absorbing = Deliver;
        continue;
      }
      if (!config.test(cell)) continue;
      config.reset(cell);
      if (absorbing == Deliver) {
        ++absorbed;
      } else if (absorbing == Lose) {
        if (lost) ++*lost;
      } else {
        config.set(static_cast<std::size_t>(c[dest++]));
      }
    }
  }
  return absorbed;
}

std::int32_t Engine::track(const Bitset& before, std::int32_t i, Direction d) const {
  if (!model_.large()) {
    std::int32_t j = model_.maximal() ? slide(i, d) : world_->neighbour(i, d);
    if (j == no_cell) j = i;
    return world_->is_exit(j) ? no_cell : j;
  }
  const auto k = static_cast<std::size_t>(d);
  const auto s = static_cast<std::size_t>(seg_of_[k][static_cast<std::size_t>(i)]);
  const auto* c = seg_cells_[k].data() + seg_begin_[k][s];
  const auto len = static_cast<std::size_t>(seg_begin_[k][s + 1] - seg_begin_[k][s]);
  const Bitset& target = world_->target_mask();
  const Bitset& exit = world_->exit_mask();
  auto absorbs = [&](std::int32_t cell) {
    const auto u = static_cast<std::size_t>(cell);
    return exit.test(u) || (model_.sticky && target.test(u));
  };
  if (model_.maximal()) {
    std::size_t dest = 0;
    for (std::size_t p = 0; p < len; ++p) {
      if (absorbs(c[p])) return no_cell;  // i is behind it
      if (c[p] == i) return c[dest];
      if (before.test(static_cast<std::size_t>(c[p]))) ++dest;
    }
    return i;
  }
  bool moving = false;
  for (std::size_t p = 0; p < len; ++p) {
    if (c[p] == i) {
      if (!moving) return i;
      return absorbs(c[p - 1]) ? no_cell : c[p - 1];
    }
    if (!before.test(static_cast<std::size_t>(c[p]))) moving = true;
  }
  return i;
}

bool Engine::collected(const Bitset& config) const {
  if (model_.sticky) return !config.any();
  const std::size_t count = config.count();
  if (count == 0) return !has_exits_;  // all lost is no collection
  if (count == 1) return true;
  if (!model_.large()) return false;
  // Large particles: one connected component of occupied cells.
  std::vector<std::int32_t> stack{static_cast<std::int32_t>(config.first())};
  Bitset seen(config.size());
  seen.set(static_cast<std::size_t>(stack.back()));
  std::size_t reached = 1;
  while (!stack.empty()) {
    const auto c = stack.back();
    stack.pop_back();
    for (auto dir : world_->directions()) {
      const auto j = world_->neighbour(c, dir);
      if (j == no_cell || !config.test(static_cast<std::size_t>(j)) || seen.test(static_cast<std::size_t>(j))) continue;
      seen.set(static_cast<std::size_t>(j));
      ++reached;
      stack.push_back(j);
    }
  }
  return reached == count;
}

}  // namespace tilt
