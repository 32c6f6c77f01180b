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
  // Locate the grid: the panel is centred horizontally, 8 units from the top.
  double x0 = (pw - 6 * 20) / 2, y0 = 8;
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
  double panel_w = 5 * 24, gap = 14, x0 = (pw - (2 * panel_w + gap)) / 2;
  auto blue_in = [&](int k) {
    int n = 0;
    for (int y = 8 + 18; y < 8 + 18 + 4 * 24; ++y)  // margin + caption, 4 rows of cells
      for (int x = int(x0 + k * (panel_w + gap)); x < int(x0 + k * (panel_w + gap) + panel_w); ++x) {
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
    auto [pw, ph] = world_picture_size(w, m, o);
    const double x0 = (pw - 10 * 20) / 2, y0 = 8;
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
      if (k < 4)
        for (Vision v : cvd) EXPECT_GE(distance(h, small[4 + j], v), 20) << "highlights " << j << " and " << k << ", vision " << int(v);
    }
  }
}
