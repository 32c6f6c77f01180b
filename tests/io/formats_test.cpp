// Readers and writers: hand-checked examples, and round trips on seeded random worlds
// (2D and 3D, targets, partial particles, designated particles).
#include <gtest/gtest.h>

#include <sstream>

#include "support/test_support.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt {
namespace {

bool same_world(const World& a, const World& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.layers() != b.layers() ||
      a.dimensions() != b.dimensions())
    return false;
  for (std::int32_t i = 0; i < a.grid_size(); ++i)
    if (a.kind(i) != b.kind(i)) return false;
  return a.particles() == b.particles() && a.designated() == b.designated() && a.metadata() == b.metadata();
}

TEST(TiltFormat, ReadsTheSpecExample) {
  const World w = io::parse_tilt("; comment line\n#####\n#.o.#\n#T*.#\n#####\n", "x.tilt");
  EXPECT_EQ(w.width(), 5);
  EXPECT_EQ(w.height(), 4);  // the comment is not a row
  EXPECT_EQ(w.free_count(), 6);
  ASSERT_EQ(w.particles().size(), 2u);
  EXPECT_EQ(w.cell(w.particles()[0]), (Cell{2, 1, 0}));
  EXPECT_EQ(w.cell(w.particles()[1]), (Cell{2, 2, 0}));
  ASSERT_EQ(w.targets().size(), 2u);
  EXPECT_EQ(w.cell(w.targets()[0]), (Cell{1, 2, 0}));
  EXPECT_EQ(w.metadata().size(), 1u);  // "; comment line" reads as key "comment", value "line"
}

TEST(TiltFormat, RaggedRowsCrAndTrailingSpacesAndDefaultParticles) {
  const World w = io::parse_tilt("..\r\n.   \r\n\n...\n\n\n", "r.tilt");
  EXPECT_EQ(w.width(), 3);
  EXPECT_EQ(w.height(), 4);  // the empty third line is a row of obstacles; trailing empty lines are not rows
  EXPECT_EQ(w.free_count(), 6);
  EXPECT_EQ(w.particles().size(), 6u);  // no o/* marks: every free cell full
  EXPECT_FALSE(w.is_free(w.index(2, 0)));
  EXPECT_FALSE(w.is_free(w.index(0, 2)));
}

TEST(TiltFormat, LayersDeliverAndMetadata) {
  const World w = io::parse_tilt("; deliver 1,0,1\n; source hand drawn\n.#\n..\n---\n.o\n#.\n", "l.tilt");
  EXPECT_EQ(w.layers(), 2);
  EXPECT_EQ(w.dimensions(), 3);
  ASSERT_TRUE(w.designated());
  EXPECT_EQ(w.cell(*w.designated()), (Cell{1, 0, 1}));
  ASSERT_EQ(w.metadata().size(), 1u);
  EXPECT_EQ(w.metadata()[0].first, "source");
  EXPECT_EQ(w.metadata()[0].second, "hand drawn");
  // A value that is only blanks (a carriage return among tabs) is no value: round trips keep
  // the world (fuzz_tilt finding, fuzz/seeds/fuzz_tilt/finding_comment_value_cr.tilt).
  const World cr = io::parse_tilt(";ee\t  \t\r \t\t\n...\n; note a\t\r\t\n", "cr.tilt");
  ASSERT_EQ(cr.metadata().size(), 1u);
  EXPECT_EQ(cr.metadata()[0].second, "a");
  EXPECT_EQ(io::format_tilt(io::parse_tilt(io::format_tilt(cr), "again.tilt")), io::format_tilt(cr));
  const World one = io::parse_tilt("; dimensions 3\n..\n", "d.tilt");
  EXPECT_EQ(one.dimensions(), 3);
  EXPECT_EQ(one.directions().size(), 6u);
}

TEST(TiltFormat, ErrorsAreLocated) {
  try {
    io::parse_tilt("...\n.?.\n", "e.tilt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.located(), "e.tilt:2:2: unknown character '?' (expected # . o T * E X or ; comment)");
  }
  EXPECT_THROW(io::parse_tilt("", "e.tilt"), InputError);
  EXPECT_THROW(io::parse_tilt("###\n", "e.tilt"), InputError);
}

TEST(TiltFormat, RoundTripsRandomWorlds) {
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.max_layers = seed % 3 == 0 ? 3 : 1;
    o.particle_density = seed % 2 ? 1.0 : 0.4;
    o.target_density = seed % 4 == 1 ? 0.2 : 0.0;
    o.exit_density = seed % 6 == 2 ? 0.15 : 0.0;
    o.sensitive_density = seed % 6 == 2 ? 0.15 : 0.0;
    World w = test::random_world(rng, o);
    // .tilt marks no particle on an exit or sensitive cell: keep the others (or the default).
    if (o.exit_density > 0 && w.particles() != w.default_particles()) {
      std::vector<std::int32_t> keep;
      for (auto p : w.particles())
        if (!w.is_exit(p) && !w.is_sensitive(p)) keep.push_back(p);
      if (keep.empty()) keep = w.default_particles();
      if (keep.empty()) continue;
      w.set_particles(keep);
    }
    if (seed % 5 == 0) w.set_designated(w.particles().front());
    if (seed % 7 == 0) w.add_metadata("seed", std::to_string(seed));
    const std::string text = io::format_tilt(w);
    const World back = io::parse_tilt(text, "rt.tilt");
    ASSERT_TRUE(same_world(w, back)) << "seed " << seed << "\n" << text;
    EXPECT_EQ(io::format_tilt(back), text) << "seed " << seed;
  }
}

TEST(TiltFormat, ExitsAndSensitiveCells) {
  // No o/*: every free cell except the exit holds a particle (sensitive cells included).
  const World w = io::parse_tilt("#####\n#..E#\n#X.T#\n#####\n", "e.tilt");
  ASSERT_EQ(w.exits().size(), 1u);
  EXPECT_EQ(w.cell(w.exits()[0]), (Cell{3, 1, 0}));
  EXPECT_TRUE(w.is_exit(w.index(3, 1)));
  ASSERT_EQ(w.sensitive_cells().size(), 1u);
  EXPECT_TRUE(w.is_sensitive(w.index(1, 2)));
  EXPECT_TRUE(w.is_free(w.index(1, 2)));
  EXPECT_EQ(w.free_count(), 6);
  EXPECT_EQ(w.particles().size(), 5u);
  EXPECT_EQ(w.particles(), w.default_particles());
  EXPECT_EQ(io::format_tilt(w), "#####\n#..E#\n#X.T#\n#####\n");
  // Marked particles: exits and sensitive cells keep their letters.
  const World m = io::parse_tilt("o.E\nX..\n", "m.tilt");
  EXPECT_EQ(m.particles().size(), 1u);
  EXPECT_EQ(io::format_tilt(m), "o.E\nX..\n");
  // The paper's default with a particle on an exit: lost before the first move.
  const Engine e(m, Model{});
  World full = m;
  full.set_particles(full.free_cells());
  std::size_t lost = 0;
  EXPECT_EQ(e.start(nullptr, &lost).count(), 1u);
  EXPECT_EQ(lost, 0u);
  const Engine ef(full, Model{});
  EXPECT_EQ(ef.start(nullptr, &lost).count(), 5u);
  EXPECT_EQ(lost, 1u);
}

TEST(MapFormat, ReadsHeaderCrlfAndSwampWater) {
  const std::string text = "type octile\r\nheight 2\r\nwidth 4\r\nmap\r\n.G@O\r\nTSW.\r\n";
  const World w = io::parse_map(text, "m.map");
  EXPECT_EQ(w.width(), 4);
  EXPECT_EQ(w.height(), 2);
  EXPECT_EQ(w.free_count(), 5);  // . G S W .
  EXPECT_EQ(w.particles().size(), 5u);
  const World b = io::parse_map(text, "m.map", true);
  EXPECT_EQ(b.free_count(), 3);  // S and W blocked
  // width before height is accepted too
  EXPECT_EQ(io::parse_map("type octile\nwidth 3\nheight 1\nmap\n.@.\n", "m.map").free_count(), 2);
  // Leading zeros are not digits of size (issue 24: "height 0000000002" was called absurd).
  const World z = io::parse_map("type octile\nheight 0000000002\nwidth 02\nmap\n..\n..\n", "z.map");
  EXPECT_EQ(z.height(), 2);
  EXPECT_EQ(z.width(), 2);
  EXPECT_EQ(io::parse_pnm("P1\n0002 01\n0 1\n", "z.pbm").width(), 2);
}

TEST(MapFormat, RoundTrips2DFreeSpace) {
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    std::mt19937_64 rng(seed);
    const World w = test::random_world(rng, {});
    const World back = io::parse_map(io::format_map(w), "rt.map");
    ASSERT_EQ(back.width(), w.width());
    ASSERT_EQ(back.free_cells(), w.free_cells()) << "seed " << seed;
  }
}

TEST(Images, ReadsPbmAndPgmVariants) {
  // 3 x 2 image; free pixels: (0,0) (2,0) (1,1).
  const World p1 = io::parse_pnm("P1\n# comment\n3 2\n0 1 0\n1 0 1\n", "a.pbm");
  const World p1b = io::parse_pnm("P1 3 2 010101", "a.pbm");  // no separators needed
  const std::string p4 = std::string("P4\n3 2\n") + static_cast<char>(0x40) + static_cast<char>(0xA0);
  const World p4w = io::parse_pnm(p4, "a.pbm");
  const World p2 = io::parse_pnm("P2\n3 2\n10\n6 5 10\n0 9 5\n", "a.pgm");  // > 5 is free
  const std::string p5 = std::string("P5 3 2 255\n") + "\xff\x10\xff" + std::string("\x00\xff\x7f", 3);
  const World p5w = io::parse_pnm(p5, "a.pgm");
  for (const World* w : {&p1, &p1b, &p4w, &p2, &p5w}) {
    ASSERT_EQ(w->width(), 3);
    ASSERT_EQ(w->height(), 2);
    std::vector<std::int32_t> want{w->index(0, 0), w->index(2, 0), w->index(1, 1)};
    EXPECT_EQ(w->free_cells(), want);
  }
}

TEST(Images, ThresholdCropResizeAndLargestComponent) {
  // 4 x 4 PGM: left half 200, right half 100; threshold 0.5 of 255 = 127.5.
  const std::string pgm = "P2 4 4 255\n200 200 100 100\n200 200 100 100\n200 200 100 100\n200 200 100 100\n";
  EXPECT_EQ(io::parse_pnm(pgm, "t.pgm").free_count(), 8);
  io::ReadOptions o;
  o.threshold = 0.3;
  EXPECT_EQ(io::parse_pnm(pgm, "t.pgm", o).free_count(), 16);
  io::ReadOptions r;
  r.resize_width = 2;
  r.resize_height = 2;
  const World small = io::parse_pnm(pgm, "t.pgm", r);
  EXPECT_EQ(small.free_count(), 2);
  EXPECT_TRUE(small.is_free(small.index(0, 0)));
  EXPECT_FALSE(small.is_free(small.index(1, 0)));
  // Box average over 4 x 1 -> 1 x 1: mean 150 > 127.5 -> free; nearest picks pixel 2 (100).
  io::ReadOptions avg;
  avg.resize_width = 1;
  avg.resize_height = 1;
  avg.resample = io::Resample::Average;
  EXPECT_EQ(io::parse_pnm(pgm, "t.pgm", avg).free_count(), 1);
  avg.resample = io::Resample::Nearest;
  EXPECT_THROW(io::parse_pnm(pgm, "t.pgm", avg), InputError);  // no free cell
  io::ReadOptions c;
  c.crop_x = 1;
  c.crop_y = 1;
  c.crop_width = 2;
  c.crop_height = 3;
  const World cw = io::parse_pnm(pgm, "t.pgm", c);
  EXPECT_EQ(cw.width(), 2);
  EXPECT_EQ(cw.height(), 3);
  EXPECT_EQ(cw.free_count(), 3);  // column x=1 of the image
  // Largest component: two rooms of 3 and 2 cells.
  io::ReadOptions lc;
  lc.largest_component = true;
  const World big = io::parse_world("...#..\n", "l.tilt", lc);
  EXPECT_EQ(big.free_count(), 3);
  EXPECT_EQ(big.particles().size(), 3u);
}

TEST(Images, WritersRoundTrip) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.max_width = 19;  // not a multiple of 8: exercises P4 row padding
    const World w = test::random_world(rng, o);
    for (const auto& bytes : {io::format_pbm(w), io::format_pgm(w)}) {
      const World back = io::parse_pnm(bytes, "rt.pnm");
      ASSERT_EQ(back.free_cells(), w.free_cells()) << "seed " << seed;
    }
  }
}

TEST(Images, PngFromMemory) {
  // A 2 x 1 8-bit grey PNG: pixels 0 and 255 (IHDR, one zlib IDAT, IEND).
  const unsigned char png[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
      0x00, 0x02, 0x00, 0x00, 0x00, 0x01, 0x08, 0x00, 0x00, 0x00, 0x00, 0xd1, 0x49, 0x20, 0x56, 0x00, 0x00, 0x00,
      0x0b, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60, 0xf8, 0x0f, 0x00, 0x01, 0x02, 0x01, 0x00, 0x42, 0xbe,
      0xbc, 0x68, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  const World w = io::parse_png(std::string_view(reinterpret_cast<const char*>(png), sizeof png), "a.png");
  EXPECT_EQ(w.width(), 2);
  EXPECT_EQ(w.free_cells(), std::vector<std::int32_t>{1});
  EXPECT_THROW(io::parse_png("\x89PNG\r\n\x1a\nxx", "b.png"), InputError);
}

TEST(Synchro, SuccessorsAreTheEngineOnSingletons) {
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.max_layers = seed % 2 ? 1 : 3;
    const World w = test::random_world(rng, o);
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal}) {
      const Engine e(w, Model{move, ParticleSize::Small, false});
      std::istringstream in(io::format_synchro(w, move));
      std::size_t k = 0, n = 0;
      in >> k >> n;
      ASSERT_EQ(k, w.directions().size());
      ASSERT_EQ(n, static_cast<std::size_t>(w.free_count()));
      for (const auto i : w.free_cells()) {
        for (const auto d : w.directions()) {
          std::int64_t s = -1;
          in >> s;
          Bitset b(static_cast<std::size_t>(w.grid_size()));
          b.set(static_cast<std::size_t>(i));
          e.apply(b, d);
          ASSERT_EQ(s, w.dense(static_cast<std::int32_t>(b.first()))) << "seed " << seed;
        }
      }
    }
  }
}

TEST(Detection, ByContentThenExtension) {
  EXPECT_EQ(io::parse_world("type octile\nheight 1\nwidth 2\nmap\n..\n", "noext").free_count(), 2);
  EXPECT_EQ(io::parse_world("P1 2 1 01", "noext").free_count(), 1);
  EXPECT_EQ(io::parse_world("o.\n", "noext").particles().size(), 1u);
  EXPECT_EQ(io::format_from_extension("a/b.PNG"), io::Format::Png);
  EXPECT_EQ(io::format_from_extension("x.aut"), io::Format::Synchro);
  EXPECT_FALSE(io::format_from_extension("x"));
}

}  // namespace
}  // namespace tilt
