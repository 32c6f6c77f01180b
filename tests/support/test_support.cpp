#include "support/test_support.hpp"

#include "tilt/core/input_error.hpp"

#include <algorithm>
#include <queue>
#include <vector>

namespace tilt::test {

World random_world(std::mt19937_64& rng, const RandomWorldOptions& o) {
  std::uniform_int_distribution<int> wd(1, o.max_width), hd(1, o.max_height), ld(1, o.max_layers);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  while (true) {
    const int w = wd(rng), h = hd(rng), l = ld(rng);
    const auto n = static_cast<std::size_t>(w * h * l);
    std::vector<CellKind> kinds(n);
    for (auto& k : kinds) k = u(rng) < o.obstacle_density ? CellKind::Obstacle : CellKind::Free;
    if (o.connected) {
      // Keep the largest 6/4-connected component.
      std::vector<int> comp(n, -1);
      int best = -1, best_size = 0, id = 0;
      World probe(w, h, l, kinds);
      for (auto start : probe.free_cells()) {
        if (comp[static_cast<std::size_t>(start)] >= 0) continue;
        int size = 0;
        std::vector<std::int32_t> stack{start};
        comp[static_cast<std::size_t>(start)] = id;
        while (!stack.empty()) {
          auto c = stack.back();
          stack.pop_back();
          ++size;
          for (auto d : all_directions) {
            auto j = probe.neighbour(c, d);
            if (j != no_cell && comp[static_cast<std::size_t>(j)] < 0) {
              comp[static_cast<std::size_t>(j)] = id;
              stack.push_back(j);
            }
          }
        }
        if (size > best_size) best_size = size, best = id;
        ++id;
      }
      for (std::size_t i = 0; i < n; ++i)
        if (comp[i] != best) kinds[i] = CellKind::Obstacle;
    }
    std::vector<std::int32_t> free;
    for (std::size_t i = 0; i < n; ++i)
      if (kinds[i] != CellKind::Obstacle) free.push_back(static_cast<std::int32_t>(i));
    if (free.empty()) continue;
    for (auto i : free)
      if (u(rng) < o.target_density) kinds[static_cast<std::size_t>(i)] = CellKind::Target;
    // Drawn only when asked for, so that older tests keep their random sequences.
    auto mark = [&](double density, CellKind kind) {
      if (density <= 0) return;
      for (auto i : free)
        if (kinds[static_cast<std::size_t>(i)] == CellKind::Free && u(rng) < density) kinds[static_cast<std::size_t>(i)] = kind;
    };
    mark(o.exit_density, CellKind::Exit);
    mark(o.sensitive_density, CellKind::Sensitive);
    std::vector<std::int32_t> particles;
    for (auto i : free)
      if (u(rng) < o.particle_density) particles.push_back(i);
    if (particles.empty()) particles.push_back(free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)]);
    World world(w, h, l, std::move(kinds), std::move(particles));
    if (o.max_layers > 1) world.set_dimensions(3);
    return world;
  }
}

Plan random_plan(std::mt19937_64& rng, const World& world, std::size_t length) {
  const auto dirs = world.directions();
  std::uniform_int_distribution<std::size_t> pick(0, dirs.size() - 1);
  Plan plan(length);
  for (auto& d : plan) d = dirs[pick(rng)];
  return plan;
}

std::optional<std::filesystem::path> shared_path(const std::string& relative) {
  std::filesystem::path p = std::filesystem::path(TILT_SHARED_DIR) / relative;
  if (std::filesystem::exists(p)) return p;
  return std::nullopt;
}

int reachable_free_cells(const World& w) {
  if (w.free_count() == 0) return 0;
  std::vector<char> seen(static_cast<std::size_t>(w.grid_size()), 0);
  std::queue<std::int32_t> q;
  q.push(w.free_cells()[0]);
  seen[static_cast<std::size_t>(w.free_cells()[0])] = 1;
  int n = 0;
  while (!q.empty()) {
    const auto i = q.front();
    q.pop();
    ++n;
    for (auto d : w.directions()) {
      const auto j = w.neighbour(i, d);
      if (j != no_cell && !seen[static_cast<std::size_t>(j)]) {
        seen[static_cast<std::size_t>(j)] = 1;
        q.push(j);
      }
    }
  }
  return n;
}

std::string input_error_file(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.file();
  }
  return "(no InputError)";
}

}  // namespace tilt::test
