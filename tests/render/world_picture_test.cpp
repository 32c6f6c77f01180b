// World pictures and replay frames: multiplicities against the engine and the reference
// simulator, PNG pixels at known cells (read back with cairo), well-formed SVG, PDF.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <random>

#include "ascii_world.hpp"
#include "checkers/reference_simulator.hpp"
#include "color_distance.hpp"
#include "image_check.hpp"
#include "temp_dir.hpp"
#include "support/test_support.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/render/frames.hpp"
#include "tilt/render/world_picture.hpp"

namespace fs = std::filesystem;
using namespace tilt;
using namespace tilt::render;
using tilt::render::test::ascii_world;
using tilt::render::test::Image;

namespace {
fs::path temp_file(const std::string& name) { return tilt::render::test::scratch_dir("tilt_render_wp") / name; }
const std::vector<Model> all_models = {
    {MoveKind::Discrete, ParticleSize::Small, false}, {MoveKind::Maximal, ParticleSize::Small, false},
    {MoveKind::Discrete, ParticleSize::Large, false}, {MoveKind::Maximal, ParticleSize::Large, false},
    {MoveKind::Discrete, ParticleSize::Large, true},  {MoveKind::Maximal, ParticleSize::Large, true}};
}  // namespace

// The multiplicities sum to the particles not yet delivered, the occupied cells equal the
// fast engine's configuration, and for small particles each count equals the number of
// initial particles the independent reference simulator puts there.
TEST(Replayer, MultiplicitiesMatchEngineAndReference) {
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    std::mt19937_64 rng(seed);
    tilt::test::RandomWorldOptions opt;
    opt.particle_density = 0.6;
    opt.target_density = seed % 3 == 0 ? 0.1 : 0.0;
    World w = tilt::test::random_world(rng, opt);
    Plan plan = tilt::test::random_plan(rng, w, 12);
    for (const Model& m : all_models) {
      Engine e(w, m);
      Replayer r(e);
      Bitset c = e.start();
      std::size_t total = w.particles().size();
      for (std::size_t k = 0; k <= plan.size(); ++k) {
        if (k > 0) {
          r.step(plan[k - 1]);
          e.apply(c, plan[k - 1]);
        }
        Frame f = r.frame();
        ASSERT_EQ(f.config, c) << "seed " << seed << " step " << k;
        std::size_t sum = 0;
        for (auto [i, n] : f.occupied) {
          ASSERT_TRUE(c.test(static_cast<std::size_t>(i)));
          ASSERT_GE(n, 1);
          if (m.large()) {
            ASSERT_EQ(n, 1);
          }
          sum += static_cast<std::size_t>(n);
        }
        ASSERT_EQ(sum + f.delivered, total) << "seed " << seed << " step " << k;
      }
      // Reference: the independent simulator keeps every particle; count them per cell.
      checkers::ReferenceSimulator ref(w, m);
      ref.apply(plan);
      std::map<std::int32_t, int> expect;
      for (const auto& p : ref.particles())
        if (!p.delivered) ++expect[w.index(p.cell)];
      Frame f = r.frame();
      std::map<std::int32_t, int> got(f.occupied.begin(), f.occupied.end());
      ASSERT_EQ(got, expect) << "seed " << seed;
      ASSERT_EQ(f.delivered, ref.delivered()) << "seed " << seed;
    }
  }
}

TEST(FrameSteps, StartEveryKAndEnd) {
  EXPECT_EQ(frame_steps(10, 4), (std::vector<std::size_t>{0, 4, 8, 10}));
  EXPECT_EQ(frame_steps(8, 4), (std::vector<std::size_t>{0, 4, 8}));
  EXPECT_EQ(frame_steps(5, 0), (std::vector<std::size_t>{0, 5}));
  EXPECT_EQ(frame_steps(0, 3), (std::vector<std::size_t>{0}));
}

TEST(UniqueCounts, FollowsThePlan) {
  World w = ascii_world({"#####", "#...#", "#...#", "#####"});
  Engine e(w, Model{});
  Plan p = parse_plan("ull", 2);
  EXPECT_EQ(unique_counts(e, p), (std::vector<std::size_t>{6, 3, 2, 1}));
}

// Pixel colours at known cells: obstacle dark, free white, target green, particle blue.
TEST(WorldPicture, PngPixelsAtKnownCells) {
  World w = ascii_world({"######", "#o..T#", "#.##.#", "######"});
  PictureOptions o;
  o.cell_size = 20;
  auto path = temp_file("world.png");
  draw_world(path.string(), w, Model{}, o);
  Image img = tilt::render::test::read_png(path.string());
  ASSERT_TRUE(img.ok);
  auto [pw, ph] = world_picture_size(w, Model{}, o);
  EXPECT_EQ(img.width, static_cast<int>(std::ceil(pw)));
  EXPECT_EQ(img.height, static_cast<int>(std::ceil(ph)));
  // Locate the grid by its top-left obstacle cell.
  auto [gx, gy] = tilt::render::test::find_block(img, 0x404040, 20);
  ASSERT_GE(gx, 0);
  double x0 = gx, y0 = gy;
  auto centre = [&](int cx, int cy) { return img.at(int(x0 + cx * 20 + 10), int(y0 + cy * 20 + 10)); };
  auto corner = [&](int cx, int cy) { return img.at(int(x0 + cx * 20 + 2), int(y0 + cy * 20 + 2)); };
  EXPECT_LT(Image::r(centre(0, 0)), 100);  // obstacle
  EXPECT_LT(Image::r(centre(2, 2)), 100);  // inner obstacle
  EXPECT_EQ(centre(2, 1) & 0xffffff, 0xffffffu);  // free, empty
  auto t = centre(4, 1);                          // target: green dominates
  EXPECT_GT(Image::g(t), Image::r(t) + 30);
  auto p = centre(1, 1);  // particle: blue dominates
  EXPECT_GT(Image::b(p), Image::r(p) + 60);
  EXPECT_EQ(corner(1, 1) & 0xffffff, 0xffffffu);  // the dot does not fill its cell
}

// A merged cell's dot is bigger than a single particle's and carries its count.
TEST(WorldPicture, FramesShowMergedParticles) {
  World w = ascii_world({"#####", "#...#", "#...#", "#####"});
  Engine e(w, Model{});
  Plan plan = parse_plan("ull", 2);
  auto frames = replay_frames(e, plan, frame_steps(plan.size(), 3));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames.back().occupied, (std::vector<std::pair<std::int32_t, std::int32_t>>{{w.index(1, 1), 6}}));
  PictureOptions o;
  o.cell_size = 24;
  o.columns = 2;
  auto path = temp_file("frames.png");
  draw_frames(path.string(), w, Model{}, frames, o);
  Image img = tilt::render::test::read_png(path.string());
  ASSERT_TRUE(img.ok);
  auto [pw, ph] = frames_picture_size(w, Model{}, 2, o);
  EXPECT_EQ(img.width, static_cast<int>(std::ceil(pw)));
  // Count blue pixels per panel: panel 0 has 6 small dots, panel 1 one big dot with a label.
  // Each panel's grid: its column 0 label is centred under the middle of column 0, its row 0
  // label beside the middle of row 0.
  std::vector<std::pair<double, double>> grid;
  for (const AxisLabel& a : frames_axis_labels(w, Model{}, 2, o))
    if (a.column && a.value == 0) grid.push_back({(a.x0 + a.x1) / 2 - 12, 0});
  ASSERT_EQ(grid.size(), 2u);
  auto [gx, gy] = tilt::render::test::find_block(img, 0x404040, 24);
  ASSERT_NEAR(gx, grid[0].first, 1);
  const double panel_w = 5 * 24;
  auto blue_in = [&](int k) {
    int n = 0;
    for (int y = gy; y < gy + 4 * 24; ++y)  // 4 rows of cells
      for (int x = int(grid[k].first); x < int(grid[k].first + panel_w); ++x) {
        auto p = img.at(x, y);
        if (Image::b(p) > 120 && Image::r(p) < 80) ++n;
      }
    return n;
  };
  int b0 = blue_in(0), b2 = blue_in(1);
  EXPECT_GT(b0, 0);
  EXPECT_GT(b2, 0);
  EXPECT_LT(b2, b0);  // one dot (minus its white digit) against six
}

TEST(WorldPicture, SvgIsWellFormedAndPdfStartsRight) {
  World w = ascii_world({"#######", "#o...T#", "#.###.#", "#..o..#", "#######"});
  Model large{MoveKind::Discrete, ParticleSize::Large, true};
  Engine e(w, large);
  Plan plan = parse_plan("rrrru", 2);
  PictureOptions o;
  o.title = "a <title> & more";
  o.highlights.push_back({"witness & co", {w.index(2, 3), w.index(3, 3)}, std::nullopt, false});
  o.highlights.push_back({"frame", {w.index(5, 2)}, std::nullopt, true});
  auto frames = replay_frames(e, plan, frame_steps(plan.size(), 2));
  auto svg = temp_file("frames.svg");
  draw_frames(svg.string(), w, large, frames, o);
  std::string text = tilt::render::test::slurp(svg.string());
  EXPECT_EQ(tilt::render::test::xml_problem(text), "");
  auto pdf = temp_file("world.pdf");
  draw_world(pdf.string(), w, large, o);
  EXPECT_EQ(tilt::render::test::slurp(pdf.string()).substr(0, 5), "%PDF-");
}

TEST(WorldPicture, ThreeDimensionalLayersSideBySide) {
  std::vector<CellKind> kinds(3 * 3 * 2, CellKind::Free);
  World w(3, 3, 2, kinds);
  PictureOptions o;
  o.cell_size = 10;
  auto [pw, ph] = frames_picture_size(w, Model{}, 1, o);
  EXPECT_GE(pw, 2 * 3 * 10 + 8);
  auto path = temp_file("w3.png");
  draw_world(path.string(), w, Model{}, o);
  EXPECT_TRUE(tilt::render::test::read_png(path.string()).ok);
}

namespace {
// A room of w x h cells (obstacle border); `particle` = the one particle's cell, or every
// free cell full when absent.
World room(int w, int h, std::optional<std::pair<int, int>> particle = std::nullopt) {
  std::vector<std::string> rows(static_cast<std::size_t>(h), "#" + std::string(static_cast<std::size_t>(w - 2), '.') + "#");
  rows.front() = rows.back() = std::string(static_cast<std::size_t>(w), '#');
  if (particle) rows[static_cast<std::size_t>(particle->second)][static_cast<std::size_t>(particle->first)] = 'o';
  return ascii_world(rows);
}

int particle_pixels(const Image& a, const Image& b) {  // blue or orange in a, different in b
  int n = 0;
  for (std::size_t k = 0; k < a.pixels.size(); ++k) {
    const auto p = a.pixels[k];
    const bool blue = Image::b(p) > Image::r(p) + 60, orange = Image::r(p) > Image::b(p) + 100 && Image::g(p) > 80;
    if ((blue || orange) && p != b.pixels[k]) ++n;
  }
  return n;
}

// Pixels that the particles of the last frame add to a picture of all frames.
int last_frame_particle_pixels(const World& w, const Model& m, std::vector<Frame> frames, const PictureOptions& o) {
  auto with = temp_file("last_with.png"), without = temp_file("last_without.png");
  draw_frames(with.string(), w, m, frames, o);
  frames.back().occupied.clear();
  draw_frames(without.string(), w, m, frames, o);
  Image a = tilt::render::test::read_png(with.string()), b = tilt::render::test::read_png(without.string());
  EXPECT_TRUE(a.ok && b.ok && a.pixels.size() == b.pixels.size());
  return a.ok && b.ok && a.pixels.size() == b.pixels.size() ? particle_pixels(a, b) : 0;
}
}  // namespace

// Issue 17: on the leaf (133 x 148, 24 frames: cells of 1-3 units) the particles vanished
// after step 0. The one merged particle left at the end must cover a mark of many pixels.
TEST(WorldPicture, LastParticleVisibleAtTheLeafScale) {
  World w = room(133, 148);
  const Model maximal{MoveKind::Maximal, ParticleSize::Small, false};
  Engine e(w, maximal);
  Plan plan = parse_plan("ulurdrdlulurdrdlulurdrdl", 2);  // all merged after "ul"
  auto frames = replay_frames(e, plan, frame_steps(plan.size(), 1));
  ASSERT_EQ(frames.back().unique(), 1u);
  PictureOptions o;
  ASSERT_LE(effective_cell_size(w, frames.size(), o), 3.0);
  EXPECT_GE(last_frame_particle_pixels(w, maximal, frames, o), 20);
}

// The same for a large particle (no merging: the smallest mark) at one unit per cell.
TEST(WorldPicture, LargeParticleVisibleAtOneUnitPerCell) {
  World w = room(60, 40, std::pair{30, 20});
  Model large{MoveKind::Maximal, ParticleSize::Large, false};
  Engine e(w, large);
  auto frames = replay_frames(e, parse_plan("ul", 2), {0, 1, 2});
  PictureOptions o;
  o.cell_size = 1;
  EXPECT_GE(last_frame_particle_pixels(w, large, frames, o), 10);
}

// Issue 17: highlight colours collided with the large-particle and target colours. Read the
// colours back from pictures (cell centres at 20 units per cell) and require each highlight
// set, as drawn over a free cell, to stand apart from the particles (small and large), the
// target, obstacles and free cells for normal and colour-blind vision, and from the other
// sets (all six for normal vision; the first four also for colour-blind vision).
TEST(WorldPicture, HighlightColoursStandApart) {
  using tilt::render::test::distance;
  using tilt::render::test::Srgb;
  using tilt::render::test::Vision;
  World w = ascii_world({"##########", "#o.......#", "#........#", "#T.......#", "##########"});
  PictureOptions o;
  o.cell_size = 20;
  for (int k = 0; k < 6; ++k) o.highlights.push_back({"set " + std::to_string(k), {w.index(2 + k, 2)}, std::nullopt, false});
  auto sample = [&](const Model& m, std::vector<std::pair<int, int>> cells) {
    auto path = temp_file("palette.png");
    draw_world(path.string(), w, m, o);
    Image img = tilt::render::test::read_png(path.string());
    EXPECT_TRUE(img.ok);
    auto [x0, y0] = tilt::render::test::find_block(img, 0x404040, 20);
    EXPECT_GE(x0, 0);
    std::vector<Srgb> out;
    for (auto [x, y] : cells) {
      const auto p = img.at(int(x0 + x * 20 + 10), int(y0 + y * 20 + 10));
      out.push_back({double(Image::r(p)), double(Image::g(p)), double(Image::b(p))});
    }
    return out;
  };
  std::vector<std::pair<int, int>> at{{1, 1}, {1, 3}, {0, 0}, {5, 1}};  // particle, target, obstacle, free
  for (int k = 0; k < 6; ++k) at.push_back({2 + k, 2});
  auto small = sample(Model{}, at);
  auto large = sample(Model{MoveKind::Discrete, ParticleSize::Large, false}, {{1, 1}});
  std::vector<std::pair<std::string, Srgb>> world{
      {"small particle", small[0]}, {"large particle", large[0]}, {"target", small[1]}, {"obstacle", small[2]}, {"free", small[3]}};
  const Vision cvd[] = {Vision::Protan, Vision::Deutan, Vision::Tritan};
  for (int k = 0; k < 6; ++k) {
    const Srgb h = small[4 + k];
    for (const auto& [name, c] : world) {
      EXPECT_GE(distance(h, c), 35) << "highlight " << k << " against " << name;
      for (Vision v : cvd) EXPECT_GE(distance(h, c, v), 20) << "highlight " << k << " against " << name << ", vision " << int(v);
    }
    for (int j = 0; j < k; ++j) {
      EXPECT_GE(distance(h, small[4 + j]), 30) << "highlights " << j << " and " << k;
      if (k < 4) {
        for (Vision v : cvd) EXPECT_GE(distance(h, small[4 + j], v), 20) << "highlights " << j << " and " << k << ", vision " << int(v);
      }
    }
  }
}

// Issue 17: frames had no coordinates, so a witness cell from `analyze` could not be found.
// Read back: the strip left of the grid carries row numbers, the one under it the column
// ticks, for a world and for frames.
TEST(WorldPicture, GridHasCoordinateInk) {
  World w = ascii_world({"##############", "#o...........#", "#............#", "#............#", "#............#",
                         "#............#", "#............#", "#............#", "##############"});
  PictureOptions o;
  o.cell_size = 12;
  for (bool frames : {false, true}) {
    auto path = temp_file(frames ? "coords_frames.png" : "coords_world.png");
    if (frames) {
      Engine e(w, Model{});
      draw_frames(path.string(), w, Model{}, replay_frames(e, parse_plan("ul", 2), {0, 2}), o);
    } else {
      draw_world(path.string(), w, Model{}, o);
    }
    Image img = tilt::render::test::read_png(path.string());
    ASSERT_TRUE(img.ok);
    auto [gx, gy] = tilt::render::test::find_block(img, 0x404040, 12);
    ASSERT_GE(gx, 0);
    auto ink = [&](int x0, int x1, int y0, int y1) {
      int n = 0;
      for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x)
          if (Image::r(img.at(x, y)) < 160) ++n;
      return n;
    };
    EXPECT_GT(ink(gx - 16, gx - 1, gy, gy + 9 * 12), 20) << (frames ? "frames" : "world") << ": no row numbers";
    // Column numbers: their tick marks, just under the grid (the legend starts lower).
    EXPECT_GE(ink(gx, gx + 14 * 12, gy + 9 * 12 + 1, gy + 9 * 12 + 3), 6)
        << (frames ? "frames" : "world") << ": no column ticks";
  }
}

namespace {
// The label boxes lie inside the canvas, do not overlap, number every step-th column and row
// from 0 with the same step, and the PNG has ink inside each box.
void check_axis_labels(const std::vector<AxisLabel>& labels, const World& w, double pw, double ph, const Image& img,
                       const std::string& what) {
  ASSERT_FALSE(labels.empty()) << what;
  int step = 0;
  for (const AxisLabel& a : labels)
    if (a.value > 0) step = step == 0 ? a.value : std::min(step, a.value);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const AxisLabel& a = labels[i];
    EXPECT_EQ(a.text, std::to_string(a.value)) << what;
    EXPECT_LT(a.value, a.column ? w.width() : w.height()) << what;
    if (step > 0) {
      EXPECT_EQ(a.value % step, 0) << what << " label " << a.text;
    }
    EXPECT_GE(a.x0, 0) << what << " label " << a.text;
    EXPECT_GE(a.y0, 0) << what << " label " << a.text;
    EXPECT_LE(a.x1, pw) << what << " label " << a.text;
    EXPECT_LE(a.y1, ph) << what << " label " << a.text;
    for (std::size_t j = 0; j < i; ++j) {
      const AxisLabel& b = labels[j];
      const bool apart = a.x1 <= b.x0 || b.x1 <= a.x0 || a.y1 <= b.y0 || b.y1 <= a.y0;
      EXPECT_TRUE(apart) << what << ": labels " << a.text << " and " << b.text << " overlap";
    }
    int ink = 0;
    for (int y = int(a.y0); y < int(std::ceil(a.y1)) && y < img.height; ++y)
      for (int x = int(a.x0); x < int(std::ceil(a.x1)) && x < img.width; ++x)
        if (Image::r(img.at(x, y)) < 160) ++ink;
    EXPECT_GT(ink, 2) << what << ": no ink in the box of label " << a.text;
  }
}
}  // namespace

// On the leaf's scale (24 frames of 133 x 148, cells of 1 unit) and on a small world at
// 30 units per cell the labels fit the canvas and each other.
TEST(WorldPicture, AxisLabelsInsideTheCanvas) {
  World leaf = room(133, 148);
  const Model maximal{MoveKind::Maximal, ParticleSize::Small, false};
  Engine e(leaf, maximal);
  auto frames = replay_frames(e, parse_plan("ulurdrdlulurdrdlulurdrdl", 2), frame_steps(24, 1));
  PictureOptions o;
  auto path = temp_file("leaf_axes.png");
  draw_frames(path.string(), leaf, maximal, frames, o);
  auto [pw, ph] = frames_picture_size(leaf, maximal, frames.size(), o);
  auto labels = frames_axis_labels(leaf, maximal, frames.size(), o);
  EXPECT_GE(labels.size(), 25u * 4);  // at least 0 and one more on both axes of every panel
  check_axis_labels(labels, leaf, pw, ph, tilt::render::test::read_png(path.string()), "leaf frames");

  World small = ascii_world({"#####", "#o..#", "#####"});
  PictureOptions big;
  big.cell_size = 30;
  auto spath = temp_file("small_axes.png");
  draw_world(spath.string(), small, Model{}, big);
  auto [sw, sh] = world_picture_size(small, Model{}, big);
  auto slabels = world_axis_labels(small, Model{}, big);
  EXPECT_EQ(slabels.size(), 5u + 3u);  // every column and row
  check_axis_labels(slabels, small, sw, sh, tilt::render::test::read_png(spath.string()), "small world");

  PictureOptions none;
  none.axes = false;
  EXPECT_TRUE(world_axis_labels(small, Model{}, none).empty());
}
