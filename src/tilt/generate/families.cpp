// The world families (see families.hpp). Each builder draws into a GridBuilder with its
// own Rng stream and returns the cropped world; generate() adds metadata and targets.
#include "tilt/generate/families.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_set>

#include "tilt/generate/grid_builder.hpp"
#include "tilt/generate/polyomino.hpp"
#include "tilt/generate/rng.hpp"

namespace tilt::generate {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

// Fisher-Yates with our own generator (std::shuffle's use of the engine is unspecified).
template <class T>
void shuffle(std::vector<T>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<std::size_t>(rng.below(i))]);
}

// Union-find for the spanning trees of rooms.
struct Dsu {
  std::vector<int> p;
  explicit Dsu(int n) : p(static_cast<std::size_t>(n)) {
    for (int i = 0; i < n; ++i) p[static_cast<std::size_t>(i)] = i;
  }
  int find(int x) {
    while (p[static_cast<std::size_t>(x)] != x) x = p[static_cast<std::size_t>(x)] = p[static_cast<std::size_t>(p[static_cast<std::size_t>(x)])];
    return x;
  }
  bool unite(int a, int b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    p[static_cast<std::size_t>(a)] = b;
    return true;
  }
};

std::string format_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::string_view to_string(TargetPlacement p) {
  switch (p) {
    case TargetPlacement::None: return "none";
    case TargetPlacement::Centre: return "centre";
    case TargetPlacement::Random: return "random";
    case TargetPlacement::Corner: return "corner";
  }
  return "none";
}

std::optional<TargetPlacement> parse_target_placement(std::string_view s) {
  if (s == "none") return TargetPlacement::None;
  if (s == "centre" || s == "center") return TargetPlacement::Centre;
  if (s == "random") return TargetPlacement::Random;
  if (s == "corner") return TargetPlacement::Corner;
  return std::nullopt;
}

World maze(int size, std::uint64_t seed, double loops) {
  require(size >= 1, "maze size must be at least 1");
  require(loops >= 0 && loops <= 1, "loop density must lie in [0, 1]");
  Rng rng(seed ^ 0x6d617a65ULL);
  const int g = 2 * size - 1;
  GridBuilder b(g, g);
  std::vector<char> seen(static_cast<std::size_t>(size) * size, 0);
  std::vector<std::pair<int, int>> stack{{0, 0}};
  seen[0] = 1;
  b.set(0, 0, CellKind::Free);
  static constexpr int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    std::array<int, 4> options{};
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      const int a = i + dx[k], c = j + dy[k];
      if (a >= 0 && c >= 0 && a < size && c < size && !seen[static_cast<std::size_t>(a) + static_cast<std::size_t>(size) * c])
        options[static_cast<std::size_t>(n++)] = k;
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int k = options[static_cast<std::size_t>(rng.below(static_cast<std::uint64_t>(n)))];
    const int a = i + dx[k], c = j + dy[k];
    seen[static_cast<std::size_t>(a) + static_cast<std::size_t>(size) * c] = 1;
    b.set(2 * i + dx[k], 2 * j + dy[k], CellKind::Free);
    b.set(2 * a, 2 * c, CellKind::Free);
    stack.emplace_back(a, c);
  }
  // spare walls (between two maze cells, still closed), in row-major order
  for (int y = 0; y < g; ++y)
    for (int x = 0; x < g; ++x)
      if ((x + y) % 2 == 1 && !b.is_free(x, y) && rng.chance(loops)) b.set(x, y, CellKind::Free);
  return b.to_world();
}

World comb(int size, std::uint64_t seed) {
  require(size >= 1, "comb size must be at least 1");
  Rng rng(seed ^ 0x636f6d62ULL);
  const int w = 2 * size - 1;
  GridBuilder b(w, size + 1);
  for (int x = 0; x < w; ++x) b.set(x, 0, CellKind::Free);
  for (int t = 0; t < size; ++t) {
    const int len = static_cast<int>(rng.between((size + 1) / 2, size));
    for (int y = 1; y <= len; ++y) b.set(2 * t, y, CellKind::Free);
  }
  return b.to_world();
}

World spiral(int size, std::uint64_t seed) {
  require(size >= 1, "spiral size must be at least 1");
  GridBuilder b(size, size);
  static constexpr int dx[4] = {1, 0, -1, 0}, dy[4] = {0, 1, 0, -1};  // r d l u: clockwise
  int x = 0, y = 0, dir = 0;
  b.set(0, 0, CellKind::Free);
  auto can_step = [&](int d) {
    const int nx = x + dx[d], ny = y + dy[d];
    if (!b.inside(nx, ny) || b.is_free(nx, ny)) return false;
    for (int k = 0; k < 4; ++k)  // the new cell may touch only the current one
      if ((nx + dx[k] != x || ny + dy[k] != y) && b.is_free(nx + dx[k], ny + dy[k])) return false;
    return true;
  };
  while (true) {
    if (!can_step(dir)) {
      dir = (dir + 1) % 4;
      if (!can_step(dir)) break;
    }
    x += dx[dir], y += dy[dir];
    b.set(x, y, CellKind::Free);
  }
  // one of the 8 symmetries of the square
  const int sym = static_cast<int>(Rng(seed ^ 0x73706972ULL).below(8));
  GridBuilder out(size, size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      int u = (sym & 1) ? size - 1 - i : i, v = (sym & 2) ? size - 1 - j : j;
      if (sym & 4) std::swap(u, v);
      out.set(u, v, b.at(i, j));
    }
  return out.to_world();
}

World rooms(int size, std::uint64_t seed, double loops) {
  require(size >= 1, "rooms size must be at least 1");
  require(loops >= 0 && loops <= 1, "loop density must lie in [0, 1]");
  Rng rng(seed ^ 0x726f6f6dULL);
  constexpr int room = 4, pitch = room + 1;
  const int g = pitch * size - 1;
  GridBuilder b(g, g);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)
      for (int y = 0; y < room; ++y)
        for (int x = 0; x < room; ++x) b.set(pitch * i + x, pitch * j + y, CellKind::Free);
  struct Door { int a, b; bool horizontal; int i, j; };
  std::vector<Door> doors;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      if (i + 1 < size) doors.push_back({i + size * j, i + 1 + size * j, true, i, j});
      if (j + 1 < size) doors.push_back({i + size * j, i + size * (j + 1), false, i, j});
    }
  shuffle(doors, rng);
  Dsu dsu(size * size);
  for (const auto& d : doors) {
    const bool tree = dsu.unite(d.a, d.b);
    const int offset = static_cast<int>(rng.below(room));
    if (!tree && !rng.chance(loops)) continue;
    if (d.horizontal) b.set(pitch * d.i + room, pitch * d.j + offset, CellKind::Free);
    else b.set(pitch * d.i + offset, pitch * d.j + room, CellKind::Free);
  }
  return b.to_world();
}

World vascular(int size, std::uint64_t seed) {
  require(size >= 5, "vascular size must be at least 5");
  Rng rng(seed ^ 0x7661736cULL);
  const double s = size;
  // attractors inside a leaf-shaped region: an ellipse filling the box
  struct P { double x, y; };
  std::vector<P> attractors;
  const std::size_t wanted = std::max<std::size_t>(16, static_cast<std::size_t>(s * s / 5));
  while (attractors.size() < wanted) {
    const P p{rng.uniform() * (s - 1), rng.uniform() * (s - 1)};
    const double ex = (p.x - (s - 1) / 2) / ((s - 1) / 2), ey = (p.y - (s - 1) / 2) / ((s - 1) / 2);
    if (ex * ex + ey * ey <= 1.0) attractors.push_back(p);
  }
  const double step = 2.0, kill = 2.5, influence = std::max(6.0, s / 4);
  std::vector<P> nodes{{(s - 1) / 2, s - 1}};
  std::vector<int> parent{-1};
  auto add_node = [&](P p, int par) {
    nodes.push_back(p);
    parent.push_back(par);
  };
  std::unordered_set<std::uint64_t> node_cells;
  auto cell_key = [](const P& p) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::lround(p.x))) << 32) |
           static_cast<std::uint32_t>(std::lround(p.y));
  };
  node_cells.insert(cell_key(nodes[0]));
  // Nearest node of each attractor within `influence` (ties: the smaller index), found
  // incrementally: nodes are only ever added, so the nearest one so far is remembered per
  // attractor and each round compares only the nodes added in the round before ("fresh",
  // bucketed on a fine grid) within the remembered distance. The same nodes, pulls and
  // kills as the search over the 3 x 3 influence-sized buckets of every node each round,
  // which cost attractors x nodes per round (vascular(512) took ~20 CPU s, 1024 minutes).
  const double fine = 8.0;
  const int nf = static_cast<int>(std::ceil(s / fine)) + 1;
  std::vector<std::vector<int>> fresh_bucket(static_cast<std::size_t>(nf) * nf);
  std::vector<std::size_t> used;  // buckets holding fresh nodes
  std::vector<int> fresh;
  auto fine_of = [&](double v) { return std::clamp(static_cast<int>(std::floor(v / fine)), 0, nf - 1); };
  auto set_fresh = [&](std::size_t from) {
    for (auto u : used) fresh_bucket[u].clear();
    used.clear();
    fresh.clear();
    for (std::size_t k = from; k < nodes.size(); ++k) {
      const auto u = static_cast<std::size_t>(fine_of(nodes[k].x)) + static_cast<std::size_t>(nf) * fine_of(nodes[k].y);
      if (fresh_bucket[u].empty()) used.push_back(u);
      fresh_bucket[u].push_back(static_cast<int>(k));
      fresh.push_back(static_cast<int>(k));
    }
  };
  // Calls f(k) for every fresh node that may lie within distance r of p (a superset).
  auto for_fresh_near = [&](const P& p, double r, auto&& f) {
    const int x0 = fine_of(p.x - r), x1 = fine_of(p.x + r), y0 = fine_of(p.y - r), y1 = fine_of(p.y + r);
    if (static_cast<std::size_t>(x1 - x0 + 1) * static_cast<std::size_t>(y1 - y0 + 1) >= fresh.size()) {
      for (int k : fresh) f(k);
      return;
    }
    for (int yy = y0; yy <= y1; ++yy)
      for (int xx = x0; xx <= x1; ++xx)
        for (int k : fresh_bucket[static_cast<std::size_t>(xx) + static_cast<std::size_t>(nf) * yy]) f(k);
  };
  std::vector<int> near_node(attractors.size(), -1);
  std::vector<double> near_d(attractors.size(), influence * influence);
  set_fresh(0);
  for (int round = 0; round < 8 * size && !attractors.empty(); ++round) {
    std::vector<P> pull(nodes.size(), P{0, 0});
    std::vector<int> count(nodes.size(), 0);
    bool any = false;
    for (std::size_t i = 0; i < attractors.size(); ++i) {
      const P& a = attractors[i];
      int best = near_node[i];
      double bd = near_d[i];
      for_fresh_near(a, std::sqrt(bd), [&](int k) {
        const double d = (nodes[static_cast<std::size_t>(k)].x - a.x) * (nodes[static_cast<std::size_t>(k)].x - a.x) +
                         (nodes[static_cast<std::size_t>(k)].y - a.y) * (nodes[static_cast<std::size_t>(k)].y - a.y);
        if (d < bd || (d == bd && k < best)) bd = d, best = k;
      });
      near_node[i] = best;
      near_d[i] = bd;
      if (best < 0) continue;
      const double len = std::sqrt(bd);
      if (len > 0) {
        pull[static_cast<std::size_t>(best)].x += (a.x - nodes[static_cast<std::size_t>(best)].x) / len;
        pull[static_cast<std::size_t>(best)].y += (a.y - nodes[static_cast<std::size_t>(best)].y) / len;
      }
      ++count[static_cast<std::size_t>(best)];
      any = true;
    }
    const std::size_t before = nodes.size();
    if (!any) {
      // nothing in reach yet: grow the newest node straight up (the trunk)
      const P& last = nodes.back();
      if (last.y - step < 0) break;
      add_node(P{last.x, last.y - step}, static_cast<int>(nodes.size()) - 1);
      node_cells.insert(cell_key(nodes.back()));
    } else {
      for (std::size_t k = 0; k < before; ++k) {
        if (count[k] == 0) continue;
        const double len = std::hypot(pull[k].x, pull[k].y);
        if (len < 1e-9) continue;
        P q{nodes[k].x + step * pull[k].x / len, nodes[k].y + step * pull[k].y / len};
        q.x = std::clamp(q.x, 0.0, s - 1), q.y = std::clamp(q.y, 0.0, s - 1);
        if (!node_cells.insert(cell_key(q)).second) continue;
        add_node(q, static_cast<int>(k));
      }
    }
    // remove attractors that a node added in this round has reached
    set_fresh(before);
    std::vector<P> left;
    std::vector<int> left_node;
    std::vector<double> left_d;
    for (std::size_t i = 0; i < attractors.size(); ++i) {
      const P& a = attractors[i];
      bool reached = false;
      for_fresh_near(a, kill, [&](int k) {
        reached = reached || std::hypot(nodes[static_cast<std::size_t>(k)].x - a.x, nodes[static_cast<std::size_t>(k)].y - a.y) < kill;
      });
      if (reached) continue;
      left.push_back(a);
      left_node.push_back(near_node[i]);
      left_d.push_back(near_d[i]);
    }
    if (nodes.size() == before) break;  // no growth possible any more
    attractors.swap(left);
    near_node.swap(left_node);
    near_d.swap(left_d);
  }
  GridBuilder b(size, size);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    int x = static_cast<int>(std::lround(nodes[k].x)), y = static_cast<int>(std::lround(nodes[k].y));
    b.set(x, y, CellKind::Free);
    if (parent[k] < 0) continue;
    const P& p = nodes[static_cast<std::size_t>(parent[k])];
    const int px = static_cast<int>(std::lround(p.x)), py = static_cast<int>(std::lround(p.y));
    // 4-connected staircase from the parent to the node
    int cx = px, cy = py;
    const int ax = std::abs(x - px), ay = std::abs(y - py);
    for (int i = 0, j = 0; i < ax || j < ay;) {
      if (j == ay || (i < ax && (2 * i + 1) * ay < (2 * j + 1) * ax)) {
        cx += x > px ? 1 : -1;
        ++i;
      } else {
        cy += y > py ? 1 : -1;
        ++j;
      }
      b.set(cx, cy, CellKind::Free);
    }
  }
  b.keep_largest_component();
  return b.to_world();
}

World filled_square(int size) {
  require(size >= 1, "filled square size must be at least 1");
  const int k = size | 1;
  GridBuilder b(k, k);
  for (int y = 0; y < k; ++y)
    for (int x = 0; x < k; ++x) b.set(x, y, CellKind::Free);
  b.set(k / 2, k / 2, CellKind::Target);
  return b.to_world();
}

World square(int size, std::uint64_t seed, double density) {
  require(size >= 1, "square size must be at least 1");
  require(density >= 0 && density < 1, "obstacle density must lie in [0, 1)");
  Rng rng(seed ^ 0x73717561ULL);
  GridBuilder b(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) b.set(x, y, rng.chance(density) ? CellKind::Obstacle : CellKind::Free);
  if (b.free_count() == 0) b.set(size / 2, size / 2, CellKind::Free);
  b.keep_largest_component();
  return b.to_world();
}

World with_target(const World& world, TargetPlacement placement, std::uint64_t seed) {
  if (placement == TargetPlacement::None) return world;
  const auto& free = world.free_cells();
  std::int32_t chosen = free.front();
  if (placement == TargetPlacement::Random) {
    chosen = free[static_cast<std::size_t>(Rng(seed ^ 0x74617267ULL).below(free.size()))];
  } else {
    std::int64_t best = -1;
    for (auto i : free) {
      const Cell c = world.cell(i);
      std::int64_t score;
      if (placement == TargetPlacement::Centre) {
        const std::int64_t ux = 2 * c.x - (world.width() - 1), uy = 2 * c.y - (world.height() - 1);
        score = ux * ux + uy * uy;
      } else {
        score = c.x + c.y;
      }
      if (best < 0 || score < best) best = score, chosen = i;
    }
  }
  std::vector<CellKind> kinds(static_cast<std::size_t>(world.grid_size()));
  for (std::int32_t i = 0; i < world.grid_size(); ++i) kinds[static_cast<std::size_t>(i)] = world.kind(i);
  kinds[static_cast<std::size_t>(chosen)] = CellKind::Target;
  std::vector<std::int32_t> particles;
  for (auto p : world.particles())
    if (p != chosen) particles.push_back(p);
  World out(world.width(), world.height(), world.layers(), std::move(kinds), std::move(particles));
  if (world.dimensions() == 3) out.set_dimensions(3);
  for (const auto& [k, v] : world.metadata()) out.add_metadata(k, v);
  return out;
}

const std::vector<std::string>& family_names() {
  static const std::vector<std::string> names = {"polyomino", "maze",     "comb",          "spiral",
                                                 "rooms",     "vascular", "filled_square", "square"};
  return names;
}

bool is_family(std::string_view name) {
  const auto& n = family_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

World generate(std::string_view family, int size, std::uint64_t seed, const FamilyOptions& options) {
  {
    // grid cells the family would allocate, checked before any work is done
    const std::int64_t s = size;
    const std::int64_t cells = family == "maze"    ? (2 * s - 1) * (2 * s - 1)
                               : family == "comb"  ? (2 * s - 1) * (s + 1)
                               : family == "rooms" ? (5 * s - 1) * (5 * s - 1)
                               : family == "polyomino" ? 4 * s
                                                   : s * s;
    if (size > max_family_size || cells > max_family_cells)
      throw std::invalid_argument("size " + std::to_string(size) + " is too large for family '" + std::string(family) +
                                  "' (at most " + std::to_string(max_family_cells) + " grid cells)");
  }
  World w = [&]() -> World {
    if (family == "polyomino") return random_polyomino(size, seed);
    if (family == "maze") return maze(size, seed, options.loops);
    if (family == "comb") return comb(size, seed);
    if (family == "spiral") return spiral(size, seed);
    if (family == "rooms") return rooms(size, seed, options.loops);
    if (family == "vascular") return vascular(size, seed);
    if (family == "filled_square") return filled_square(size);
    if (family == "square") return square(size, seed, options.density);
    throw std::invalid_argument("unknown family '" + std::string(family) + "'");
  }();
  w.add_metadata("family", std::string(family));
  w.add_metadata("size", std::to_string(size));
  w.add_metadata("seed", std::to_string(seed));
  if (family == "maze" || family == "rooms") w.add_metadata("loops", format_double(options.loops));
  if (family == "square") w.add_metadata("density", format_double(options.density));
  if (options.target) {
    if (family == "filled_square" && *options.target != TargetPlacement::Centre) {
      // move the target: clear the centre one first
      std::vector<CellKind> kinds(static_cast<std::size_t>(w.grid_size()));
      for (std::int32_t i = 0; i < w.grid_size(); ++i)
        kinds[static_cast<std::size_t>(i)] = w.is_free(i) ? CellKind::Free : CellKind::Obstacle;
      World plain(w.width(), w.height(), 1, std::move(kinds));
      for (const auto& [k, v] : w.metadata()) plain.add_metadata(k, v);
      w = std::move(plain);
    }
    if (!(family == "filled_square" && *options.target == TargetPlacement::Centre)) {
      w = with_target(w, *options.target, seed);
      w.add_metadata("target", std::string(to_string(*options.target)));
    }
  }
  return w;
}

}  // namespace tilt::generate
