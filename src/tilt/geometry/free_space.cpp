// Boundary tracing of the polyomino, then CGAL polygons: every free-cell side that faces an
// obstacle (or the grid border) becomes a directed unit edge, going counter-clockwise around
// its cell as drawn (and in math coordinates (x, -y)), so the free space lies to the left
// of every edge. Linking edges at their vertices gives closed cycles; at
// a pinch vertex (two outgoing edges) the edge of the same cell is taken (see the header).
// Each cycle becomes a CGAL::Polygon_2 (math coordinates, y negated); positive orientation
// = outer boundary, negative = hole; cycles are grouped by the component of their cells
// into CGAL::Polygon_with_holes_2, whose area CGAL computes exactly (integer coordinates).
#include "tilt/geometry/free_space.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace tilt::geometry {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polygon = CGAL::Polygon_2<K>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<K>;

struct Edge {
  std::int64_t from, to;  // vertex ids vx + (W+1)*vy
  std::int32_t cell;      // grid index of the free cell on its left (math)
};

// Edge-connected components of free cells in one layer (a plain flood fill).
std::vector<std::int32_t> components(const World& w) {
  std::vector<std::int32_t> comp(static_cast<std::size_t>(w.grid_size()), -1);
  std::int32_t id = 0;
  for (auto s : w.free_cells()) {
    if (comp[static_cast<std::size_t>(s)] >= 0) continue;
    std::vector<std::int32_t> stack{s};
    comp[static_cast<std::size_t>(s)] = id;
    while (!stack.empty()) {
      const auto c = stack.back();
      stack.pop_back();
      for (auto d : {Direction::Up, Direction::Down, Direction::Left, Direction::Right}) {
        const auto n = w.neighbour(c, d);
        if (n != no_cell && comp[static_cast<std::size_t>(n)] < 0) {
          comp[static_cast<std::size_t>(n)] = id;
          stack.push_back(n);
        }
      }
    }
    ++id;
  }
  return comp;
}

}  // namespace

std::optional<FreeSpaceGeometry> free_space_geometry(const World& world) {
  if (world.dimensions() == 3) return std::nullopt;
  const std::int64_t W = world.width(), V = W + 1;
  auto vid = [&](std::int64_t x, std::int64_t y) { return x + V * y; };
  std::vector<Edge> edges;
  for (auto c : world.free_cells()) {
    const Cell p = world.cell(c);
    const std::int64_t x = p.x, y = p.y;
    // Counter-clockwise around the cell as drawn (top side leftwards, left side downwards,
    // ...), which is counter-clockwise in math coordinates (x, -y): free space on the left.
    if (world.neighbour(c, Direction::Up) == no_cell) edges.push_back({vid(x + 1, y), vid(x, y), c});
    if (world.neighbour(c, Direction::Left) == no_cell) edges.push_back({vid(x, y), vid(x, y + 1), c});
    if (world.neighbour(c, Direction::Down) == no_cell) edges.push_back({vid(x, y + 1), vid(x + 1, y + 1), c});
    if (world.neighbour(c, Direction::Right) == no_cell) edges.push_back({vid(x + 1, y + 1), vid(x + 1, y), c});
  }
  // Outgoing edges per vertex (at most two: a pinch vertex).
  std::unordered_map<std::int64_t, std::vector<std::size_t>> out;
  out.reserve(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) out[edges[e].from].push_back(e);
  std::vector<bool> used(edges.size(), false);
  const auto comp = components(world);

  struct Cycle {
    Ring ring;
    Polygon poly;
    std::int32_t component;
  };
  std::vector<Cycle> cycles;
  for (std::size_t start = 0; start < edges.size(); ++start) {
    if (used[start]) continue;
    std::vector<std::array<std::int32_t, 2>> pts;
    std::size_t e = start;
    while (!used[e]) {
      used[e] = true;
      pts.push_back({static_cast<std::int32_t>(edges[e].from % V), static_cast<std::int32_t>(edges[e].from / V)});
      const auto& cand = out[edges[e].to];
      std::size_t next = cand.front();
      if (cand.size() > 1)
        for (auto c : cand)
          if (edges[c].cell == edges[e].cell) next = c;
      e = next;
    }
    // Drop collinear vertices.
    Ring ring;
    const std::size_t n = pts.size();
    for (std::size_t k = 0; k < n; ++k) {
      const auto& a = pts[(k + n - 1) % n];
      const auto& b = pts[k];
      const auto& c = pts[(k + 1) % n];
      const bool collinear = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) == 0 &&
                             (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) > 0;
      if (!collinear) ring.points.push_back(b);
    }
    Polygon poly;
    for (const auto& p : ring.points) poly.push_back(K::Point_2(p[0], -p[1]));
    cycles.push_back({std::move(ring), std::move(poly), comp[static_cast<std::size_t>(edges[start].cell)]});
  }

  // Group: one outer boundary per component, the rest are its holes.
  const auto ncomp = world.free_cells().empty()
                         ? 0
                         : *std::max_element(comp.begin(), comp.end()) + 1;
  std::vector<std::optional<PolygonWithHoles>> pwh(static_cast<std::size_t>(ncomp));
  FreeSpaceGeometry g;
  g.polygons.resize(static_cast<std::size_t>(ncomp));
  std::vector<bool> seen(static_cast<std::size_t>(ncomp), false);
  for (auto c : world.free_cells()) {  // increasing grid index: the first is the smallest
    const auto k = static_cast<std::size_t>(comp[static_cast<std::size_t>(c)]);
    if (!seen[k]) g.polygons[k].first_cell = c, seen[k] = true;
  }
  // Outer boundaries first (positive signed area), then holes. The sign of the area is
  // used instead of Polygon_2::orientation(), which assumes a simple polygon; an outer
  // boundary that touches itself at a pinch vertex is only weakly simple.
  for (auto& cy : cycles)
    if (cy.poly.area() > 0) {
      auto& fp = g.polygons[static_cast<std::size_t>(cy.component)];
      fp.outer = cy.ring;
      pwh[static_cast<std::size_t>(cy.component)] = PolygonWithHoles(cy.poly);
    }
  for (auto& cy : cycles)
    if (cy.poly.area() < 0) {
      auto& fp = g.polygons[static_cast<std::size_t>(cy.component)];
      fp.holes.push_back(cy.ring);
      pwh[static_cast<std::size_t>(cy.component)]->add_hole(cy.poly);
    }
  for (std::size_t k = 0; k < g.polygons.size(); ++k) {
    const auto& p = *pwh[k];
    double area = p.outer_boundary().area(), length = 0;
    auto add_length = [&](const Polygon& poly) {
      for (auto e = poly.edges_begin(); e != poly.edges_end(); ++e) length += std::sqrt(CGAL::to_double(e->squared_length()));
    };
    add_length(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) {
      area += h->area();  // negative: holes are clockwise
      add_length(*h);
    }
    g.polygons[k].area = std::llround(area);
    g.polygons[k].perimeter = std::llround(length);
    g.area += g.polygons[k].area;
    g.perimeter += g.polygons[k].perimeter;
    g.holes += static_cast<std::int64_t>(p.number_of_holes());
  }
  return g;
}

}  // namespace tilt::geometry
