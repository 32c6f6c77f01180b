// WKT reading (CGAL::IO::read_polygon_WKT / read_multi_polygon_WKT, which parse one line,
// so the text is joined into one line first) and exact rasterisation (see wkt.hpp for the
// rule). For every polygon: each edge marks the cells whose open square it meets (exact
// segment/square intersection with Epeck: the clipped part's midpoint lies strictly
// inside); every unmarked cell whose centre is inside the polygon (bounded side of the
// outer ring, not inside or on a hole) is free.
#include "tilt/geometry/wkt.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/WKT.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Surface_sweep_2_algorithms.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "tilt/core/input_error.hpp"
#include "tilt/io/file_io.hpp"

namespace tilt::geometry {
namespace {

using Ki = CGAL::Exact_predicates_inexact_constructions_kernel;
using Ke = CGAL::Exact_predicates_exact_constructions_kernel;
using PolyI = CGAL::Polygon_with_holes_2<Ki>;
using RingE = CGAL::Polygon_2<Ke>;

struct PolyE {
  RingE outer;
  std::vector<RingE> holes;
};

// Repeated consecutive points (valid WKT) are dropped, so that only a real self-contact
// makes a ring not simple.
RingE to_exact(const CGAL::Polygon_2<Ki>& r) {
  RingE out;
  for (auto v = r.vertices_begin(); v != r.vertices_end(); ++v) {
    const Ke::Point_2 p(v->x(), v->y());
    if (out.is_empty() || p != *std::prev(out.vertices_end())) out.push_back(p);
  }
  while (out.size() > 1 && *out.vertices_begin() == *std::prev(out.vertices_end())) out.erase(std::prev(out.vertices_end()));
  return out;
}

// Holes may not nest (OGC): the cells of a hole inside a hole would be neither the
// polygon's nor the inner hole's. With no two rings crossing (checked first), hole j lies
// inside hole k when one of its vertices off k's boundary does; only pairs whose bounding
// boxes meet are tested (CGAL's box intersection), so many disjoint holes cost n log n.
std::string nested_holes(const std::vector<RingE>& holes) {
  using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 2, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;
  std::vector<Box> boxes;
  for (std::size_t k = 0; k < holes.size(); ++k) boxes.emplace_back(holes[k].bbox(), k);
  std::string why;
  const auto inside = [&](std::size_t j, std::size_t k) {  // hole j inside hole k?
    const auto side = [&](const Ke::Point_2& q) {
      return CGAL::bounded_side_2(holes[k].vertices_begin(), holes[k].vertices_end(), q);
    };
    for (auto v = holes[j].vertices_begin(); v != holes[j].vertices_end(); ++v)
      if (const auto s = side(*v); s != CGAL::ON_BOUNDARY) return s == CGAL::ON_BOUNDED_SIDE;
    // Every vertex on k's boundary (a ring touching k only at its corners): an edge decides.
    for (auto e = holes[j].edges_begin(); e != holes[j].edges_end(); ++e)
      if (const auto s = side(CGAL::midpoint(e->source(), e->target())); s != CGAL::ON_BOUNDARY)
        return s == CGAL::ON_BOUNDED_SIDE;
    return false;  // the same ring as k: the edge check has refused it already
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    if (!why.empty()) return;
    for (const auto& [j, k] : {std::pair{a.handle(), b.handle()}, std::pair{b.handle(), a.handle()}})
      if (inside(j, k)) {
        why = "hole " + std::to_string(j + 1) + " lies inside hole " + std::to_string(k + 1) +
              " (holes may not nest; an island in a hole is a polygon of its own in a MULTIPOLYGON)";
        return;
      }
  });
  return why;
}

// OGC validity as far as rasterising needs it (see wkt.hpp): every ring simple, no two
// rings crossing, overlapping or touching inside an edge, every hole inside its outer ring,
// no hole inside another.
// The sweep (CGAL::do_curves_intersect) reports intersections in the edges' interiors only,
// so rings may still share a vertex.
std::string invalidity(const PolyE& p) {
  if (!p.outer.is_simple()) return "its outer ring intersects itself (not a simple polygon)";
  for (std::size_t k = 0; k < p.holes.size(); ++k)
    if (!p.holes[k].is_simple()) return "hole " + std::to_string(k + 1) + " intersects itself (not a simple polygon)";
  if (p.holes.empty()) return {};
  std::vector<Ke::Segment_2> edges(p.outer.edges_begin(), p.outer.edges_end());
  for (const auto& h : p.holes) edges.insert(edges.end(), h.edges_begin(), h.edges_end());
  if (CGAL::do_curves_intersect(edges.begin(), edges.end()))
    return "a hole crosses or touches the outer ring or another hole along an edge";
  for (std::size_t k = 0; k < p.holes.size(); ++k)
    for (auto v = p.holes[k].vertices_begin(); v != p.holes[k].vertices_end(); ++v) {
      const auto side = CGAL::bounded_side_2(p.outer.vertices_begin(), p.outer.vertices_end(), *v);
      if (side == CGAL::ON_BOUNDARY) continue;  // a shared vertex: decide on another one
      if (side == CGAL::ON_UNBOUNDED_SIDE) return "hole " + std::to_string(k + 1) + " lies outside the outer ring";
      break;
    }
  return nested_holes(p.holes);
}

// A number for an error line: integers without decimals, others with up to 6 significant digits.
std::string number(double v) {
  std::ostringstream os;
  os.precision(v == std::floor(v) && std::abs(v) < 1e15 ? 15 : 6);
  os << v;
  return os.str();
}

bool finite_ring(const CGAL::Polygon_2<Ki>& r) {
  for (auto v = r.vertices_begin(); v != r.vertices_end(); ++v)
    if (!std::isfinite(v->x()) || !std::isfinite(v->y())) return false;
  return true;
}

}  // namespace

World rasterize_wkt(std::string_view text, const std::string& name, double cell_size, WktInfo* info, std::int64_t max_cells) {
  auto fail = [&](const std::string& msg) { return InputError(name, 1, 1, msg); };
  if (!(cell_size > 0) || !std::isfinite(cell_size)) throw InputError("--cell-size", 0, 0, "cell size must be a positive number");
  // One line, type keyword in upper case.
  std::string line(text);
  for (auto& ch : line)
    if (ch == '\n' || ch == '\r' || ch == '\t') ch = ' ';
  const auto first = line.find_first_not_of(' ');
  if (first == std::string::npos) throw fail("empty WKT input (expected POLYGON or MULTIPOLYGON)");
  line.erase(0, first);
  std::size_t k = 0;
  while (k < line.size() && std::isalpha(static_cast<unsigned char>(line[k]))) {
    line[k] = static_cast<char>(std::toupper(static_cast<unsigned char>(line[k])));
    ++k;
  }
  const std::string type = line.substr(0, k);
  // CGAL 5.5's WKT reader reads the first point of an empty ring "()" without checking (a
  // crash found by fuzz_wkt): reject empty parentheses before handing the text to it.
  for (auto i = line.find('('); i != std::string::npos; i = line.find('(', i + 1)) {
    const auto j = line.find_first_not_of(' ', i + 1);
    if (j == std::string::npos || line[j] == ')') throw fail("an empty polygon or ring '()'");
  }
  std::vector<PolyI> polys;
  std::istringstream in(line);
  if (type == "POLYGON") {
    PolyI p;
    if (!CGAL::IO::read_polygon_WKT(in, p)) throw fail("malformed WKT POLYGON");
    polys.push_back(std::move(p));
  } else if (type == "MULTIPOLYGON") {
    if (!CGAL::IO::read_multi_polygon_WKT(in, polys)) throw fail("malformed WKT MULTIPOLYGON");
  } else {
    throw fail("expected a WKT POLYGON or MULTIPOLYGON, found '" + type.substr(0, 20) + "'");
  }
  if (polys.empty()) throw fail("the WKT holds no polygon");

  WktInfo wi;
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  bool any = false;
  std::vector<PolyE> exact;
  for (const auto& p : polys) {
    const auto& o = p.outer_boundary();
    if (o.size() < 3) throw fail("a polygon's outer ring has fewer than 3 distinct points");
    if (!finite_ring(o)) throw fail("a coordinate is not a finite number");
    if (o.area() == 0) throw fail("a polygon has zero area");
    PolyE pe{to_exact(o), {}};
    double area = std::abs(o.area());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) {
      if (h->size() < 3) throw fail("a hole has fewer than 3 distinct points");
      if (!finite_ring(*h)) throw fail("a coordinate is not a finite number");
      pe.holes.push_back(to_exact(*h));
      area -= std::abs(h->area());
      ++wi.holes;
    }
    if (const auto why = invalidity(pe); !why.empty())
      throw fail("invalid polygon" + (polys.size() > 1 ? " " + std::to_string(wi.polygons + 1) : std::string()) + ": " + why);
    exact.push_back(std::move(pe));
    wi.area += area;
    ++wi.polygons;
    const auto bb = o.bbox();
    if (!any) {
      min_x = bb.xmin(), min_y = bb.ymin(), max_x = bb.xmax(), max_y = bb.ymax();
      any = true;
    } else {
      min_x = std::min(min_x, bb.xmin()), min_y = std::min(min_y, bb.ymin());
      max_x = std::max(max_x, bb.xmax()), max_y = std::max(max_y, bb.ymax());
    }
  }
  wi.min_x = min_x, wi.min_y = min_y, wi.max_x = max_x, wi.max_y = max_y;
  const double w = max_x - min_x, h = max_y - min_y;
  if (!std::isfinite(w) || !std::isfinite(h))
    throw fail("the polygons span " + number(w) + " x " + number(h) + ": coordinates too large for a grid");
  const double cols = std::ceil(w / cell_size), rows = std::ceil(h / cell_size);
  if (cols < 1 || rows < 1) throw fail("cell size " + number(cell_size) + " gives an empty grid");
  const std::int64_t limit = std::min<std::int64_t>(max_cells, max_grid_cells);
  if (cols * rows > static_cast<double>(limit)) {
    // The smallest cell size whose grid fits, by bisection: the cell count never grows with
    // the size, one cell of size max(w, h) always fits and one of max(w, h) / (2 limit) never
    // does. (A search stepping up from sqrt(w h / limit) spun for ever once w h overflowed.)
    auto fits = [&](double t) { return std::ceil(w / t) * std::ceil(h / t) <= static_cast<double>(limit); };
    double lo = std::max(w, h) / (2.0 * static_cast<double>(limit)), hi = std::max(w, h);
    for (int k = 0; k < 200 && hi - lo > hi * 1e-12; ++k) (fits(lo + (hi - lo) / 2) ? hi : lo) = lo + (hi - lo) / 2;
    // Rounded up to 3 significant digits (still fits: larger cells, fewer of them).
    const double step = std::pow(10.0, std::floor(std::log10(hi)) - 2);
    double s = std::ceil(hi / step) * step;
    if (!fits(s)) s = hi;
    throw fail("cell size " + number(cell_size) + " gives a " + number(cols) + " x " + number(rows) + " grid, over the " +
               std::to_string(limit) + "-cell limit for WKT input; a cell size of at least " + number(s) + " fits");
  }
  const int W = static_cast<int>(cols), H = static_cast<int>(rows);
  const Ke::FT x0(min_x), y1(max_y), S(cell_size);
  auto square = [&](int c, int r) {
    return Ke::Iso_rectangle_2(Ke::Point_2(x0 + S * c, y1 - S * (r + 1)), Ke::Point_2(x0 + S * (c + 1), y1 - S * r));
  };
  std::vector<CellKind> kinds(static_cast<std::size_t>(W) * static_cast<std::size_t>(H), CellKind::Obstacle);
  std::vector<char> crossed(kinds.size());
  for (const auto& pe : exact) {
    std::fill(crossed.begin(), crossed.end(), 0);
    auto mark_ring = [&](const RingE& ring) {
      for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e) {
        if (e->is_degenerate()) continue;
        const double ax = CGAL::to_double(e->source().x()), ay = CGAL::to_double(e->source().y());
        const double bx = CGAL::to_double(e->target().x()), by = CGAL::to_double(e->target().y());
        const int c0 = std::max(0, static_cast<int>(std::floor((std::min(ax, bx) - min_x) / cell_size)) - 1);
        const int c1 = std::min(W - 1, static_cast<int>(std::floor((std::max(ax, bx) - min_x) / cell_size)) + 1);
        for (int c = c0; c <= c1; ++c) {
          // Candidate rows: the segment's y-range over this column (doubles, one row slack).
          const double cx0 = min_x + cell_size * c, cx1 = cx0 + cell_size;
          double ylo = std::min(ay, by), yhi = std::max(ay, by);
          if (bx != ax) {
            const double t0 = std::clamp((cx0 - ax) / (bx - ax), 0.0, 1.0), t1 = std::clamp((cx1 - ax) / (bx - ax), 0.0, 1.0);
            const double ya = ay + (by - ay) * t0, yb = ay + (by - ay) * t1;
            ylo = std::min(ya, yb), yhi = std::max(ya, yb);
          }
          const int r0 = std::max(0, static_cast<int>(std::floor((max_y - yhi) / cell_size)) - 1);
          const int r1 = std::min(H - 1, static_cast<int>(std::floor((max_y - ylo) / cell_size)) + 1);
          for (int r = r0; r <= r1; ++r) {
            char& flag = crossed[static_cast<std::size_t>(c) + static_cast<std::size_t>(W) * static_cast<std::size_t>(r)];
            if (flag) continue;
            const auto sq = square(c, r);
            const auto hit = CGAL::intersection(*e, sq);
            if (!hit) continue;
            if (const auto* seg = boost::get<Ke::Segment_2>(&*hit)) {
              if (sq.bounded_side(CGAL::midpoint(seg->source(), seg->target())) == CGAL::ON_BOUNDED_SIDE) flag = 1;
            }
          }
        }
      }
    };
    mark_ring(pe.outer);
    for (const auto& h : pe.holes) mark_ring(h);
    // Centre tests, one exact test per run of uncrossed cells in a row: between the centres
    // of two horizontally adjacent uncrossed cells the boundary can only pass through the
    // point of their shared side at centre height (anywhere else on that segment it would
    // meet an open square, which marks the cell), and only along that vertical side, i.e.
    // along an edge whose two vertices lie exactly on that grid line. So the inside test is
    // repeated only at the start of a run and after a grid line holding a vertex; before,
    // every cell built and tested its own exact centre (0.6 us per cell, 11 s for a
    // 4000 x 4000 grid from a 40-byte file; found by fuzz_wkt running at 70 inputs/s).
    std::vector<char> vertex_line(static_cast<std::size_t>(W) + 1, 0);
    auto mark_vertex_lines = [&](const RingE& ring) {
      for (auto v = ring.vertices_begin(); v != ring.vertices_end(); ++v) {
        const double t = std::floor((CGAL::to_double(v->x()) - min_x) / cell_size);
        for (double k = std::max(0.0, t - 1); k <= std::min(static_cast<double>(W), t + 1); ++k)
          if (v->x() == x0 + S * static_cast<int>(k)) vertex_line[static_cast<std::size_t>(k)] = 1;
      }
    };
    mark_vertex_lines(pe.outer);
    for (const auto& h : pe.holes) mark_vertex_lines(h);
    auto centre_inside = [&](int c, int r) {
      const Ke::Point_2 centre(x0 + S * c + S / 2, y1 - S * r - S / 2);
      if (CGAL::bounded_side_2(pe.outer.vertices_begin(), pe.outer.vertices_end(), centre) != CGAL::ON_BOUNDED_SIDE)
        return false;
      for (const auto& h : pe.holes)
        if (CGAL::bounded_side_2(h.vertices_begin(), h.vertices_end(), centre) != CGAL::ON_UNBOUNDED_SIDE) return false;
      return true;
    };
    for (int r = 0; r < H; ++r) {
      bool known = false, inside = false;
      for (int c = 0; c < W; ++c) {
        const auto idx = static_cast<std::size_t>(c) + static_cast<std::size_t>(W) * static_cast<std::size_t>(r);
        if (crossed[idx]) {
          known = false;
          continue;
        }
        if (!known || vertex_line[static_cast<std::size_t>(c)]) inside = centre_inside(c, r), known = true;
        if (inside) kinds[idx] = CellKind::Free;
      }
    }
  }
  // A cell larger than the polygons' parts leaves no square inside them: say so here rather
  // than write a world with no free cell that every reader refuses.
  if (std::find(kinds.begin(), kinds.end(), CellKind::Free) == kinds.end())
    throw fail("cell size " + number(cell_size) + " gives a " + number(cols) + " x " + number(rows) +
               " grid with no free cell: no cell square lies inside a polygon (the polygons span " + number(w) + " x " +
               number(h) + "; use a smaller cell size)");
  if (info) *info = wi;
  return World(W, H, 1, std::move(kinds));
}

World read_wkt_world(const std::string& path, double cell_size, WktInfo* info, std::int64_t max_cells) {
  return rasterize_wkt(io::read_input(path, max_wkt_bytes), path, cell_size, info, max_cells);
}

}  // namespace tilt::geometry
