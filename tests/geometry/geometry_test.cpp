// Geometry (CGAL) against simple oracles: the free-space polygons of random worlds must have
// the free-cell count as area, the free/obstacle side count as perimeter, one polygon per
// component and as many holes as an independent flood fill finds 8-connected obstacle
// regions that do not reach the border. WKT rasterisation of random convex polygons must
// equal the corner test (a square lies in a convex polygon iff its four corners do), with
// exact coordinates (multiples of 1/4). Malformed WKT gives InputError.
#include <gtest/gtest.h>

#include <random>

#include "support/test_support.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/geometry/free_space.hpp"
#include "tilt/geometry/wkt.hpp"
#include "tilt/io/world_summary.hpp"

namespace tilt::geometry {
namespace {

// 8-connected obstacle regions (outside the grid counts as obstacle) not touching the border.
std::int64_t oracle_holes(const World& w) {
  const int W = w.width() + 2, H = w.height() + 2;
  auto obstacle = [&](int x, int y) {
    if (x <= 0 || y <= 0 || x >= W - 1 || y >= H - 1) return true;
    return !w.is_free(w.index(x - 1, y - 1));
  };
  std::vector<int> comp(static_cast<std::size_t>(W * H), -1);
  int id = 0;
  std::int64_t holes = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!obstacle(x, y) || comp[static_cast<std::size_t>(x + W * y)] >= 0) continue;
      bool border = false;
      std::vector<std::pair<int, int>> stack{{x, y}};
      comp[static_cast<std::size_t>(x + W * y)] = id;
      while (!stack.empty()) {
        auto [cx, cy] = stack.back();
        stack.pop_back();
        if (cx == 0 || cy == 0 || cx == W - 1 || cy == H - 1) border = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if (nx < 0 || ny < 0 || nx >= W || ny >= H || !obstacle(nx, ny)) continue;
            auto& c = comp[static_cast<std::size_t>(nx + W * ny)];
            if (c < 0) c = id, stack.emplace_back(nx, ny);
          }
      }
      holes += !border;
      ++id;
    }
  return holes;
}

TEST(FreeSpace, AreaPerimeterHolesMatchOracles) {
  const std::uint64_t seed = 1234;
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions opt;
  opt.max_width = 12;
  opt.max_height = 10;
  std::int64_t holes_seen = 0;
  for (int k = 0; k < 400; ++k) {
    opt.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.6)(rng);
    const World w = test::random_world(rng, opt);
    const auto g = free_space_geometry(w);
    ASSERT_TRUE(g);
    std::int64_t sides = 0;
    for (auto c : w.free_cells())
      for (auto d : {Direction::Up, Direction::Down, Direction::Left, Direction::Right}) sides += w.neighbour(c, d) == no_cell;
    EXPECT_EQ(g->area, w.free_count()) << "seed " << seed << " world " << k;
    EXPECT_EQ(g->perimeter, sides) << "seed " << seed << " world " << k;
    EXPECT_EQ(g->holes, oracle_holes(w)) << "seed " << seed << " world " << k;
    EXPECT_EQ(io::summarize(w).holes, g->holes) << "seed " << seed << " world " << k;  // the linear count
    holes_seen += g->holes;
    // One polygon per component, each with its own cell count as area.
    std::int64_t sum = 0;
    for (const auto& p : g->polygons) {
      EXPECT_GT(p.area, 0);
      EXPECT_GE(p.outer.points.size(), 4u);
      sum += p.area;
    }
    EXPECT_EQ(sum, w.free_count());
  }
  EXPECT_GT(holes_seen, 50);  // the random worlds do have holes
}

World parse(const std::vector<std::string>& rows) {
  const int H = static_cast<int>(rows.size()), W = static_cast<int>(rows[0].size());
  std::vector<CellKind> k;
  for (const auto& r : rows)
    for (char c : r) k.push_back(c == '#' ? CellKind::Obstacle : CellKind::Free);
  return World(W, H, 1, k);
}

TEST(FreeSpace, RingHasOneHoleAndDiagonalPinchHasNone) {
  const auto ring = free_space_geometry(parse({"...", ".#.", "..."}));
  ASSERT_TRUE(ring);
  EXPECT_EQ(ring->holes, 1);
  EXPECT_EQ(ring->area, 8);
  EXPECT_EQ(ring->perimeter, 16);
  ASSERT_EQ(ring->polygons.size(), 1u);
  EXPECT_EQ(ring->polygons[0].outer.points.size(), 4u);  // collinear points removed
  ASSERT_EQ(ring->polygons[0].holes.size(), 1u);
  // The obstacle at (1,1) touches the border obstacle (2,0) at a corner only:
  // obstacles are 8-connected, so it is not a hole.
  const auto pinch = free_space_geometry(parse({"..#.", ".#..", "....", "...."}));
  ASSERT_TRUE(pinch);
  EXPECT_EQ(pinch->holes, 0);
  EXPECT_EQ(pinch->area, 14);
  // Two free cells touching at a corner are two components, two polygons.
  const auto diag = free_space_geometry(parse({".#", "#."}));
  ASSERT_TRUE(diag);
  EXPECT_EQ(diag->polygons.size(), 2u);
  EXPECT_EQ(diag->holes, 0);
}

TEST(FreeSpace, ThreeDWorldHasNoPolygons) {
  World w(2, 2, 2, std::vector<CellKind>(8, CellKind::Free));
  EXPECT_FALSE(free_space_geometry(w).has_value());
}

TEST(Wkt, SquareWithHoleAndTriangle) {
  WktInfo info;
  const World sq = rasterize_wkt("POLYGON((0 0,4 0,4 4,0 4,0 0),(1 1,2 1,2 2,1 2,1 1))", "sq", 1.0, &info);
  EXPECT_EQ(sq.width(), 4);
  EXPECT_EQ(sq.height(), 4);
  EXPECT_EQ(sq.free_count(), 15);
  EXPECT_FALSE(sq.is_free(sq.index(1, 2)));  // the hole y in [1,2] is row 4-2 = 2
  EXPECT_EQ(info.holes, 1);
  EXPECT_DOUBLE_EQ(info.area, 15.0);
  // x + y <= 4: squares touching the hypotenuse at a corner are inside (boundary included).
  const World tri = rasterize_wkt("polygon ((0 0, 4 0, 0 4, 0 0))", "tri", 1.0);
  EXPECT_EQ(tri.free_count(), 6);
  // Multi-line text and MULTIPOLYGON.
  const World two = rasterize_wkt("MULTIPOLYGON(((0 0,1 0,1 1,0 1,0 0)),\n((3 0,4 0,4 1,3 1,3 0)))", "mp", 0.5);
  EXPECT_EQ(two.width(), 8);
  EXPECT_EQ(two.height(), 2);
  EXPECT_EQ(two.free_count(), 8);
}

// Random convex polygons with coordinates in multiples of 1/4: the rasterisation must equal
// the corner test.
TEST(Wkt, ConvexPolygonsMatchCornerTest) {
  const std::uint64_t seed = 777;
  std::mt19937_64 rng(seed);
  for (int k = 0; k < 150; ++k) {
    // Convex hull (monotone chain) of random points.
    std::vector<std::pair<double, double>> pts;
    const int n = std::uniform_int_distribution<int>(3, 9)(rng);
    for (int i = 0; i < n; ++i)
      pts.emplace_back(std::uniform_int_distribution<int>(0, 40)(rng) / 4.0, std::uniform_int_distribution<int>(0, 40)(rng) / 4.0);
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    auto cross = [](auto o, auto a, auto b) {
      return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
    };
    std::vector<std::pair<double, double>> hull(2 * pts.size());
    std::size_t h = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      while (h >= 2 && cross(hull[h - 2], hull[h - 1], pts[i]) <= 0) --h;
      hull[h++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = h + 1; i-- > 0;) {
      while (h >= t && cross(hull[h - 2], hull[h - 1], pts[i]) <= 0) --h;
      hull[h++] = pts[i];
    }
    hull.resize(h - 1);
    if (hull.size() < 3) continue;
    std::string wkt = "POLYGON((";
    for (const auto& p : hull) wkt += std::to_string(p.first) + " " + std::to_string(p.second) + ",";
    wkt += std::to_string(hull[0].first) + " " + std::to_string(hull[0].second) + "))";
    const double s = std::uniform_int_distribution<int>(1, 6)(rng) / 4.0;
    double minx = 1e9, maxx = -1e9, miny = 1e9, maxy = -1e9;
    for (const auto& p : hull)
      minx = std::min(minx, p.first), maxx = std::max(maxx, p.first), miny = std::min(miny, p.second),
      maxy = std::max(maxy, p.second);
    auto inside = [&](double x, double y) {  // counter-clockwise hull: left of or on every edge
      for (std::size_t i = 0; i < hull.size(); ++i)
        if (cross(hull[i], hull[(i + 1) % hull.size()], std::pair{x, y}) < 0) return false;
      return true;
    };
    auto expect_free = [&](int c, int r) {
      const double x0 = minx + c * s, x1 = x0 + s, y1 = maxy - r * s, y0 = y1 - s;
      return inside(x0, y0) && inside(x1, y0) && inside(x0, y1) && inside(x1, y1);
    };
    const int W = static_cast<int>(std::ceil((maxx - minx) / s)), H = static_cast<int>(std::ceil((maxy - miny) / s));
    int expected_free = 0;
    for (int r = 0; r < H; ++r)
      for (int c = 0; c < W; ++c) expected_free += expect_free(c, r);
    // A polygon too thin for one cell is refused ("no free cell"), never written as a world
    // without a free cell; the corner test must agree that no square fits.
    if (expected_free == 0) {
      EXPECT_THROW((void)rasterize_wkt(wkt, "convex", s), InputError) << wkt << " cell size " << s;
      continue;
    }
    const World w = rasterize_wkt(wkt, "convex", s);
    ASSERT_EQ(w.width(), W);
    ASSERT_EQ(w.height(), H);
    for (int r = 0; r < w.height(); ++r)
      for (int c = 0; c < w.width(); ++c)
        ASSERT_EQ(w.is_free(w.index(c, r)), expect_free(c, r)) << "seed " << seed << " polygon " << k << " " << wkt
                                                                << " cell size " << s << " cell " << c << "," << r;
  }
}

TEST(Wkt, BadInputThrowsInputError) {
  EXPECT_THROW(rasterize_wkt("LINESTRING(0 0, 1 1)", "x", 1.0), InputError);
  EXPECT_THROW(rasterize_wkt("POLYGON((0 0, 1 0, 1", "x", 1.0), InputError);
  EXPECT_THROW(rasterize_wkt("", "x", 1.0), InputError);
  EXPECT_THROW(rasterize_wkt("POLYGON((0 0,1 0,2 0,0 0))", "x", 1.0), InputError);  // zero area
  EXPECT_THROW(rasterize_wkt("POLYGON((0 0,1 0,1 1,0 0))", "x", 0.0), InputError);
  EXPECT_THROW(rasterize_wkt("POLYGON((0 0,1 0,1 1,0 0))", "x", -1.0), InputError);
  EXPECT_THROW(rasterize_wkt("POLYGON((0 0,100000 0,100000 100000,0 0))", "x", 1.0), InputError);  // grid too big
  // Issue 24: invalid polygons, and a cell size that leaves no free cell.
  auto message = [](const std::string& wkt, double s) {
    try {
      (void)rasterize_wkt(wkt, "p.wkt", s);
    } catch (const InputError& e) {
      return e.located();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("POLYGON((0 0,10 0,10 10,4 -2,0 10,0 0))", 1.0),
            "p.wkt:1:1: invalid polygon: its outer ring intersects itself (not a simple polygon)");
  EXPECT_EQ(message("POLYGON((0 0,10 0,10 10,0 10,0 0),(2 2,8 2,2 8,8 8,2 2))", 1.0),
            "p.wkt:1:1: invalid polygon: hole 1 intersects itself (not a simple polygon)");
  EXPECT_EQ(message("POLYGON((0 0,10 0,10 10,0 10,0 0),(5 5,15 5,15 6,5 6,5 5))", 1.0),
            "p.wkt:1:1: invalid polygon: a hole crosses or touches the outer ring or another hole along an edge");
  EXPECT_EQ(message("POLYGON((0 0,10 0,10 10,0 10,0 0),(2 2,5 2,5 5,2 5,2 2),(4 4,7 4,7 7,4 7,4 4))", 1.0),
            "p.wkt:1:1: invalid polygon: a hole crosses or touches the outer ring or another hole along an edge");
  EXPECT_EQ(message("MULTIPOLYGON(((0 0,1 0,1 1,0 0)),((0 0,10 0,10 10,0 10,0 0),(20 20,21 20,21 21,20 21,20 20)))", 1.0),
            "p.wkt:1:1: invalid polygon 2: hole 1 lies outside the outer ring");
  const std::string nested = "p.wkt:1:1: invalid polygon: hole 2 lies inside hole 1 (holes may not nest; an island in a hole is a polygon of its own in a MULTIPOLYGON)";
  EXPECT_EQ(message("POLYGON((0 0,10 0,10 10,0 10,0 0),(1 1,9 1,9 9,1 9,1 1),(3 3,6 3,6 6,3 6,3 3))", 1.0), nested);
  EXPECT_EQ(message("POLYGON((0 0,10 0,10 10,0 10,0 0),(1 1,5 1,9 1,9 5,9 9,5 9,1 9,1 5,1 1),(5 1,9 5,5 9,1 5,5 1))", 1.0), nested)
      << "a hole touching the other only at its corners";
  EXPECT_EQ(message("POLYGON((0 0,10 0,10 10,0 10,0 0),(3 3,6 3,6 6,3 6,3 3),(1 1,9 1,9 9,1 9,1 1))", 1.0),
            "p.wkt:1:1: invalid polygon: hole 1 lies inside hole 2 (holes may not nest; an island in a hole is a polygon of its own in a MULTIPOLYGON)");
  // An island in a hole, written as OGC asks: a second polygon.
  EXPECT_EQ(rasterize_wkt("MULTIPOLYGON(((0 0,10 0,10 10,0 10,0 0),(1 1,9 1,9 9,1 9,1 1)),((3 3,6 3,6 6,3 6,3 3)))", "p.wkt", 1.0).free_count(), 36 + 9);
  EXPECT_EQ(message("POLYGON((0 0,1 0,1 1,0 1,0 0))", 5.0).rfind("p.wkt:1:1: cell size 5 gives a 1 x 1 grid with no free cell", 0), 0u);
  // Still valid: repeated points, a hole sharing a vertex with the outer ring, either orientation.
  EXPECT_EQ(rasterize_wkt("POLYGON((0 0,0 0,4 0,4 4,0 4,0 0))", "p.wkt", 1.0).free_count(), 16);
  EXPECT_EQ(rasterize_wkt("POLYGON((0 0,0 4,4 4,4 0,0 0),(0 0,2 1,1 2,0 0))", "p.wkt", 1.0).free_count(), 12);
  EXPECT_EQ(rasterize_wkt("POLYGON((0 0,4 0,4 4,0 4,0 0),(1 1,1 3,3 3,3 1,1 1))", "p.wkt", 1.0).free_count(), 12);
  try {
    rasterize_wkt("CIRCLE(1)", "shape.wkt", 1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.located().rfind("shape.wkt:1:1: ", 0), 0u) << e.located();
  }
}

}  // namespace
}  // namespace tilt::geometry
