// Lower bounds at scale (see scale_bounds.hpp for why each one is a lower bound).
#include "tilt/plan/scale_bounds.hpp"

#include <algorithm>
#include <limits>

#include "tilt/plan/merge_words.hpp"

namespace tilt::plan {
namespace {

// Fewest commands that take a lone small particle from s to each grid cell (-1: never).
void lone_distances(const Engine& engine, std::int32_t s, std::vector<std::int32_t>& dist,
                    std::vector<std::int32_t>& queue) {
  std::fill(dist.begin(), dist.end(), -1);
  queue.clear();
  dist[static_cast<std::size_t>(s)] = 0;
  queue.push_back(s);
  const auto dirs = engine.world().directions();
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto c = queue[head];
    const auto next = dist[static_cast<std::size_t>(c)] + 1;
    for (auto d : dirs) {
      const auto j = engine.lone_move(c, d);
      if (dist[static_cast<std::size_t>(j)] >= 0) continue;
      dist[static_cast<std::size_t>(j)] = next;
      queue.push_back(j);
    }
  }
}

// Open-addressing set of 64-bit keys (key 0 is never stored: pair keys have a < b).
class KeySet {
 public:
  explicit KeySet(std::size_t capacity) {
    std::size_t size = 16;
    while (size < 2 * capacity) size <<= 1;
    slots_.assign(size, 0);
  }
  /// Inserts; false when present already.
  bool insert(std::uint64_t key) {
    std::size_t i = static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> 20) & (slots_.size() - 1);
    while (slots_[i]) {
      if (slots_[i] == key) return false;
      i = (i + 1) & (slots_.size() - 1);
    }
    slots_[i] = key;
    return true;
  }

 private:
  std::vector<std::uint64_t> slots_;
};

}  // namespace

ScaleBound scale_lower_bound(const Engine& engine, const Bitset& start, const Limits& limits,
                             const ScaleBoundOptions& options) {
  const Deadline deadline(limits.max_seconds);
  const World& world = engine.world();
  ScaleBound out;
  const auto particles = start.indices();
  if (particles.size() < 2) return out;
  const auto n = static_cast<std::size_t>(world.grid_size());
  std::vector<std::int32_t> dist(n), queue;
  queue.reserve(static_cast<std::size_t>(world.free_count()));
  constexpr std::int32_t inf = std::numeric_limits<std::int32_t>::max();

  // Farthest-point sampling: the first sample is the particle farthest from the first one,
  // each next one the particle farthest from all samples so far.
  std::vector<std::int32_t> gather(n, 0);  // max over samples of dist(sample, m); inf: unreachable
  std::vector<std::int32_t> nearest(particles.size(), inf);
  lone_distances(engine, static_cast<std::int32_t>(particles.front()), dist, queue);
  std::int32_t next = static_cast<std::int32_t>(particles.front());
  for (std::size_t p = 0, best = 0; p < particles.size(); ++p) {
    const auto v = dist[particles[p]];
    if (v < 0) return out;  // another component: no plan, no bound to give
    if (static_cast<std::size_t>(v) > best) best = static_cast<std::size_t>(v), next = static_cast<std::int32_t>(particles[p]);
  }
  const std::size_t samples = std::max<std::size_t>(2, options.samples);
  for (std::size_t k = 0; k < samples; ++k) {
    if (deadline.expired() && k >= 2) break;
    out.sample.push_back(next);
    lone_distances(engine, next, dist, queue);
    for (std::size_t m = 0; m < n; ++m) gather[m] = dist[m] < 0 ? inf : std::max(gather[m], dist[m]);
    std::int32_t far = -1;
    for (std::size_t p = 0; p < particles.size(); ++p) {
      const auto v = dist[particles[p]] < 0 ? inf : dist[particles[p]];
      nearest[p] = std::min(nearest[p], v);
      if (nearest[p] > far) far = nearest[p], next = static_cast<std::int32_t>(particles[p]);
    }
    if (far <= 0) break;  // every particle is a sample
  }
  std::int32_t radius = inf;
  for (auto m : world.free_cells()) radius = std::min(radius, gather[static_cast<std::size_t>(m)]);
  out.radius = radius == inf ? 0 : static_cast<std::uint64_t>(radius);

  // Merge distance of the first two samples (the farthest pair found), by a bounded
  // breadth-first search over unordered pairs, level by level.
  out.pair_a = std::min(out.sample[0], out.sample[1]);
  out.pair_b = std::max(out.sample[0], out.sample[1]);
  const auto key = [&](std::int32_t x, std::int32_t y) {
    if (x > y) std::swap(x, y);
    return static_cast<std::uint64_t>(x) * n + static_cast<std::uint64_t>(y);
  };
  const auto f = static_cast<std::uint64_t>(world.free_count());
  KeySet seen(static_cast<std::size_t>(std::min(options.pair_nodes, f * (f - 1) / 2 + 1)));  // all pairs fit
  std::vector<std::uint64_t> level{key(out.pair_a, out.pair_b)}, following;
  seen.insert(level.front());
  out.pair_states = 1;
  std::uint64_t done = 0;  // levels fully expanded without a merge
  bool full = false, stopped = false;
  const auto dirs = world.directions();
  while (!level.empty() && !stopped) {
    following.clear();
    for (std::size_t i = 0; i < level.size(); ++i) {
      if ((i & 4095) == 0 && deadline.expired()) {
        stopped = true;
        break;
      }
      const auto x = static_cast<std::int32_t>(level[i] / n), y = static_cast<std::int32_t>(level[i] % n);
      for (auto d : dirs) {
        const auto nx = engine.lone_move(x, d), ny = engine.lone_move(y, d);
        if (nx == ny) {
          out.pair_depth = done + 1;
          out.pair_exact = true;
          out.value = std::max(out.radius, out.pair_depth);
          return out;
        }
        if (full) continue;  // over budget: finish the level only to prove it holds no merge
        const auto k = key(nx, ny);
        if (!seen.insert(k)) continue;
        following.push_back(k);
        if (++out.pair_states >= options.pair_nodes) full = true;
      }
    }
    if (stopped) break;
    ++done;
    if (full) break;
    level.swap(following);
  }
  // An exhausted search without a merge means the pair never merges (then no plan exists).
  out.pair_depth = done + 1;
  out.value = std::max(out.radius, out.pair_depth);
  return out;
}

}  // namespace tilt::plan
