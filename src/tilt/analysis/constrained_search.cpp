// Collection under exits and sensitive cells (constrained_search.hpp): a breadth-first
// search whose states are configurations plus what the constraint still needs to know.
#include "tilt/analysis/constrained_search.hpp"

#include <algorithm>
#include <cstring>
#include <deque>
#include <unordered_map>
#include <unordered_set>

namespace tilt::analysis {

bool constrained(const World& world, const Goal& goal) {
  return !world.exits().empty() || (!world.sensitive_cells().empty() && !goal.ignore_sensitive);
}

std::size_t loss_allowance(const World& world, const Goal& goal) {
  const std::size_t n = world.particles().size();
  return n == 0 ? 0 : std::min(goal.allow_loss, n - 1);
}

namespace {

// A state's key: the configuration's words, the initial particles lost so far, and (only
// when counts matter) the count of every occupied cell in grid order.
struct Codec {
  std::size_t words;
  bool counts;
  std::string encode(const Bitset& config, std::uint64_t lost, const std::vector<std::uint32_t>& count) const {
    std::string key(words * 8 + 8, '\0');
    std::memcpy(key.data(), config.words(), words * 8);
    std::memcpy(key.data() + words * 8, &lost, 8);
    if (counts)
      config.for_each([&](std::size_t i) {
        key.append(reinterpret_cast<const char*>(&count[i]), 4);
      });
    return key;
  }
  void decode(const std::string& key, Bitset& config, std::uint64_t& lost, std::vector<std::uint32_t>& count) const {
    std::memcpy(config.words(), key.data(), words * 8);
    std::memcpy(&lost, key.data() + words * 8, 8);
    if (!counts) return;
    std::fill(count.begin(), count.end(), 0);
    std::size_t at = words * 8 + 8;
    config.for_each([&](std::size_t i) {
      std::memcpy(&count[i], key.data() + at, 4);
      at += 4;
    });
  }
};

}  // namespace

ConstrainedResult constrained_collect(const Engine& engine, const Goal& goal, const Limits& limits) {
  using S = ConstrainedResult::Status;
  const Deadline clock(limits.max_seconds);
  const World& w = engine.world();
  const bool small = !engine.model().large();
  const std::size_t k = loss_allowance(w, goal);
  const std::size_t n = w.particles().size();
  const bool avoid = !w.sensitive_cells().empty() && !goal.ignore_sensitive;
  // Small particles: with no loss allowed any lost cell is too many; with all but one
  // allowed the configuration must stay non-empty; in between the counts decide.
  const bool counts = small && k > 0 && k + 1 < n;
  ConstrainedResult r;
  std::size_t lost0 = 0;
  Bitset start = engine.start(nullptr, &lost0);
  if (lost0 > k) {
    r.status = S::Infeasible;
    for (auto p : w.particles())
      if (w.is_exit(p)) r.witness_cells.push_back(p);
    r.explanation = std::to_string(lost0) + " particle" + (lost0 == 1 ? "" : "s") +
                    " start on an exit and are lost before the first move (allowed: " + std::to_string(k) + ")";
    return r;
  }
  const Codec codec{start.word_count(), counts};
  std::vector<std::uint32_t> count(static_cast<std::size_t>(w.grid_size()), 0);
  start.for_each([&](std::size_t i) { count[i] = 1; });

  struct Node {
    std::uint32_t parent;
    Direction dir;
    std::uint32_t depth;
  };
  std::unordered_map<std::string, std::uint32_t> seen;
  std::vector<const std::string*> key_of;
  std::vector<Node> nodes;
  std::uint64_t key_bytes = 0;
  auto insert = [&](std::string key, std::uint32_t parent, Direction d, std::uint32_t depth) {
    auto [it, fresh] = seen.emplace(std::move(key), static_cast<std::uint32_t>(nodes.size()));
    if (!fresh) return;
    key_bytes += it->first.size();
    key_of.push_back(&it->first);
    nodes.push_back({parent, d, depth});
  };
  insert(codec.encode(start, small && !counts ? 0 : lost0, count), UINT32_MAX, Direction::Up, 0);
  const std::uint64_t memory_limit = limits.max_memory_mb * 1024 * 1024;
  auto finish = [&](S s, StopReason why) {
    r.status = s;
    r.stop_reason = why;
    r.nodes = nodes.size();
    r.memory_bytes = key_bytes + nodes.size() * (sizeof(Node) + 64);
    return r;
  };
  Bitset cur(start.size()), next(start.size()), on(start.size());
  std::vector<std::uint32_t> cur_count(count.size(), 0), next_count;
  for (std::uint32_t p = 0; p < nodes.size(); ++p) {
    const std::uint32_t depth = nodes[p].depth;
    r.lower_bound = depth;
    std::uint64_t lost = 0;
    codec.decode(*key_of[p], cur, lost, cur_count);
    bool done = engine.collected(cur);
    if (done && goal.cell) done = cur.count() == 1 && cur.test(static_cast<std::size_t>(*goal.cell));
    if (done) {
      for (std::uint32_t q = p; nodes[q].parent != UINT32_MAX; q = nodes[q].parent) r.plan.push_back(nodes[q].dir);
      std::reverse(r.plan.begin(), r.plan.end());
      r.lower_bound = r.plan.size();
      r.explanation = "shortest plan under the constraints (breadth-first)";
      return finish(S::Found, StopReason::None);
    }
    if (limits.max_horizon && depth >= limits.max_horizon) {
      r.lower_bound = depth + 1;
      r.explanation = "horizon limit reached";
      return finish(S::LimitReached, StopReason::Horizon);
    }
    if ((p & 255) == 0 && clock.expired()) return finish(S::LimitReached, StopReason::Time);
    for (auto d : w.directions()) {
      next = cur;
      std::uint64_t now = lost;
      if (counts) {
        next_count = cur_count;
        now += engine.apply_counted(next, next_count, d);
      } else {
        std::size_t cells = 0;
        engine.apply(next, d, &cells);
        if (small) {
          if ((k == 0 && cells > 0) || !next.any()) continue;
        } else {
          now += cells;
        }
      }
      if (now > k) continue;
      if (avoid) {
        on = next;
        on &= w.sensitive_mask();
        if (on.any()) continue;
      }
      if (limits.max_nodes && nodes.size() >= limits.max_nodes) return finish(S::LimitReached, StopReason::Nodes);
      if (memory_limit && key_bytes + nodes.size() * (sizeof(Node) + 64) > memory_limit)
        return finish(S::LimitReached, StopReason::Memory);
      if (nodes.size() >= UINT32_MAX - 1) return finish(S::LimitReached, StopReason::StoreFull);
      insert(codec.encode(next, now, counts ? next_count : cur_count), p, d, depth + 1);
    }
  }
  std::string what = "losing more than " + std::to_string(k) + " particle" + (k == 1 ? "" : "s");
  if (avoid) what += " or resting on a sensitive cell";
  r.explanation = "every configuration reachable without " + what + " was searched; none is collected";
  return finish(S::Infeasible, StopReason::None);
}

std::optional<std::pair<std::int32_t, std::int32_t>> unmergeable_pair(const Engine& engine, const Goal& goal,
                                                                      std::size_t max_pairs) {
  const World& w = engine.world();
  if (engine.model().large() || loss_allowance(w, goal) > 0) return std::nullopt;
  const bool avoid = !w.sensitive_cells().empty() && !goal.ignore_sensitive;
  const Bitset start = engine.start();
  std::vector<std::int32_t> cells;
  start.for_each([&](std::size_t i) { cells.push_back(static_cast<std::int32_t>(i)); });
  if (cells.size() < 2) return std::nullopt;
  // Where a lone particle goes, or no_cell when the command is forbidden for it.
  auto step = [&](std::int32_t c, Direction d) {
    const std::int32_t t = engine.track(start, c, d);  // small particles: independent of the others
    if (t == no_cell || (avoid && w.is_sensitive(t))) return no_cell;
    return t;
  };
  const auto g = static_cast<std::uint64_t>(w.grid_size());
  std::size_t checked = 0;
  std::uint64_t work = 0;
  for (std::size_t b = 1; b < cells.size() && checked < max_pairs; ++b, ++checked) {
    // Breadth-first over ordered pairs of cells, from (cells[0], cells[b]).
    std::unordered_set<std::uint64_t> seen{cells[0] * g + static_cast<std::uint64_t>(cells[b])};
    std::deque<std::pair<std::int32_t, std::int32_t>> queue{{cells[0], cells[b]}};
    bool merged = false;
    while (!queue.empty() && !merged) {
      const auto [x, y] = queue.front();
      queue.pop_front();
      if (++work > 50'000'000) return std::nullopt;  // too big to settle here; the search decides
      for (auto d : w.directions()) {
        const auto tx = step(x, d), ty = step(y, d);
        if (tx == no_cell || ty == no_cell) continue;
        if (tx == ty) {
          merged = true;
          break;
        }
        if (seen.insert(static_cast<std::uint64_t>(tx) * g + static_cast<std::uint64_t>(ty)).second) queue.emplace_back(tx, ty);
      }
    }
    if (!merged) return std::make_pair(cells[0], cells[b]);
  }
  return std::nullopt;
}

}  // namespace tilt::analysis

namespace tilt::analysis {

GoalGuard::GoalGuard(const Engine& engine, const Goal& goal)
    : engine_(&engine),
      goal_(goal),
      k_(loss_allowance(engine.world(), goal)),
      avoid_(!engine.world().sensitive_cells().empty() && !goal.ignore_sensitive),
      counts_(false),
      small_(!engine.model().large()) {
  const std::size_t n = engine.world().particles().size();
  counts_ = small_ && k_ > 0 && k_ + 1 < n;
}

std::optional<GoalGuard::State> GoalGuard::start() const {
  std::size_t lost0 = 0;
  State s;
  s.config = engine_->start(nullptr, &lost0);
  if (lost0 > k_) return std::nullopt;
  s.lost = lost0;
  if (counts_) {
    s.count.assign(static_cast<std::size_t>(engine_->world().grid_size()), 0);
    s.config.for_each([&](std::size_t i) { s.count[i] = 1; });
  }
  return s;
}

bool GoalGuard::step(State& s, Direction d) const {
  Bitset next = s.config;
  std::uint64_t now = s.lost;
  std::vector<std::uint32_t> count;
  if (counts_) {
    count = s.count;
    now += engine_->apply_counted(next, count, d);
  } else {
    std::size_t cells = 0;
    engine_->apply(next, d, &cells);
    // Small particles without counts: none lost allowed, or any as long as one remains.
    if (small_ && k_ == 0 && cells > 0) return false;
    now += small_ ? 0 : cells;
  }
  if (now > k_) return false;
  if (!engine_->sticky() && !next.any()) return false;
  if (avoid_) {
    Bitset on = next;
    on &= engine_->world().sensitive_mask();
    if (on.any()) return false;
  }
  s.config = std::move(next);
  s.lost = now;
  if (counts_) s.count = std::move(count);
  return true;
}

bool GoalGuard::collected(const State& s) const {
  if (!engine_->collected(s.config)) return false;
  return !goal_.cell || (s.config.count() == 1 && s.config.test(static_cast<std::size_t>(*goal_.cell)));
}

std::string GoalGuard::key(const State& s) const {
  const std::size_t words = s.config.word_count();
  std::string key(words * 8 + 8, '\0');
  std::memcpy(key.data(), s.config.words(), words * 8);
  const std::uint64_t lost = small_ && !counts_ ? 0 : s.lost;
  std::memcpy(key.data() + words * 8, &lost, 8);
  if (counts_) s.config.for_each([&](std::size_t i) { key.append(reinterpret_cast<const char*>(&s.count[i]), 4); });
  return key;
}

std::int32_t GoalGuard::lone_step(std::int32_t c, Direction d) const {
  static const Bitset none;
  const std::int32_t t = engine_->track(none, c, d);  // small particles: independent of the others
  if (t == no_cell || (avoid_ && engine_->world().is_sensitive(t))) return no_cell;
  return t;
}

std::optional<ConstrainedPairs> ConstrainedPairs::build(const GoalGuard& guard, const Limits& limits) {
  const World& w = guard.engine().world();
  const auto n = static_cast<std::size_t>(w.free_count());
  if (guard.engine().model().large() || w.free_count() > max_cells) return std::nullopt;
  const std::uint64_t bytes = n * n * sizeof(std::uint16_t) + n * 6 * 8;
  if (limits.max_memory_mb && bytes > limits.max_memory_mb * 1024 * 1024) return std::nullopt;
  const Deadline clock(limits.max_seconds);
  ConstrainedPairs p;
  p.guard_ = &guard;
  p.n_ = n;
  p.table_.assign(n * n, UINT16_MAX);
  // Images (dense, or -1) and preimage lists per direction.
  const auto dirs = w.directions();
  std::vector<std::vector<std::int32_t>> img(dirs.size(), std::vector<std::int32_t>(n, -1));
  std::vector<std::vector<std::vector<std::int32_t>>> pre(dirs.size(), std::vector<std::vector<std::int32_t>>(n));
  for (std::size_t k = 0; k < dirs.size(); ++k)
    for (std::size_t i = 0; i < n; ++i) {
      const auto t = guard.lone_step(w.free_cells()[i], dirs[k]);
      if (t == no_cell) continue;
      img[k][i] = w.dense(t);
      pre[k][static_cast<std::size_t>(img[k][i])].push_back(static_cast<std::int32_t>(i));
    }
  std::vector<std::pair<std::int32_t, std::int32_t>> frontier, next;
  for (std::size_t i = 0; i < n; ++i) {
    p.table_[i * n + i] = 0;
    frontier.emplace_back(static_cast<std::int32_t>(i), static_cast<std::int32_t>(i));
  }
  for (std::uint32_t level = 1; !frontier.empty(); ++level) {
    if (clock.expired() || level >= UINT16_MAX) return std::nullopt;
    next.clear();
    for (const auto& [u, v] : frontier)
      for (std::size_t k = 0; k < dirs.size(); ++k)
        for (auto a : pre[k][static_cast<std::size_t>(u)])
          for (auto b : pre[k][static_cast<std::size_t>(v)]) {
            if (a == b) continue;
            auto& e = p.table_[static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b)];
            if (e != UINT16_MAX) continue;
            e = static_cast<std::uint16_t>(level);
            p.table_[static_cast<std::size_t>(b) * n + static_cast<std::size_t>(a)] = static_cast<std::uint16_t>(level);
            next.emplace_back(a, b);
          }
    frontier.swap(next);
  }
  return p;
}

std::int32_t ConstrainedPairs::distance(std::int32_t a, std::int32_t b) const {
  const World& w = guard_->engine().world();
  const auto v = table_[static_cast<std::size_t>(w.dense(a)) * n_ + static_cast<std::size_t>(w.dense(b))];
  return v == UINT16_MAX ? -1 : static_cast<std::int32_t>(v);
}

Plan ConstrainedPairs::merge_word(std::int32_t a, std::int32_t b) const {
  Plan word;
  std::int32_t dist = distance(a, b);
  if (dist <= 0) return word;
  const auto dirs = guard_->engine().world().directions();
  while (a != b) {
    bool moved = false;
    for (auto d : dirs) {
      const auto x = guard_->lone_step(a, d), y = guard_->lone_step(b, d);
      if (x == no_cell || y == no_cell || distance(x, y) != dist - 1) continue;
      word.push_back(d);
      a = x, b = y, --dist;
      moved = true;
      break;
    }
    if (!moved) return {};  // cannot happen: a distance is one more than some successor's
  }
  return word;
}

}  // namespace tilt::analysis
