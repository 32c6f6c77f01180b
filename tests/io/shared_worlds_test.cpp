// The real worlds in ../shared/worlds (skipped when absent): every file loads, and the
// facts the README states hold (Boston 28 components, maze512 131,071 free cells, the
// leaf map 8,493 free cells in one component). The leaf PNG: see docs/formats.md.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/test_support.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/io/world_summary.hpp"

namespace tilt {
namespace {

namespace fs = std::filesystem;

TEST(SharedWorlds, EveryFileLoads) {
  const auto dir = test::shared_path("worlds");
  if (!dir) GTEST_SKIP() << "../shared/worlds not present";
  int loaded = 0;
  for (const auto& e : fs::recursive_directory_iterator(*dir)) {
    const auto ext = e.path().extension().string();
    if (ext != ".map" && ext != ".png" && ext != ".tilt" && ext != ".pgm" && ext != ".pbm") continue;
    const World w = io::read_world(e.path().string());
    EXPECT_GT(w.free_count(), 0) << e.path();
    EXPECT_EQ(w.particles().size(), static_cast<std::size_t>(w.free_count())) << e.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 36);  // 21 becker + 2 leaf + 13 movingai
}

TEST(SharedWorlds, ReadmeFacts) {
  const auto boston = test::shared_path("worlds/movingai/Boston_0_256.map");
  const auto maze = test::shared_path("worlds/movingai/maze512-1-0.map");
  const auto leaf = test::shared_path("worlds/leaf/leafBW_8493.map");
  if (!boston || !maze || !leaf) GTEST_SKIP() << "../shared/worlds not present";
  const World b = io::read_world(boston->string());
  EXPECT_EQ(io::summarize(b).components, 28);
  const World m = io::read_world(maze->string());
  EXPECT_EQ(m.free_count(), 131071);
  const auto ms = io::summarize(m);
  EXPECT_TRUE(ms.diameter_exact);
  EXPECT_EQ(ms.components, 1);
  const World l = io::read_world(leaf->string());
  EXPECT_EQ(l.free_count(), 8493);
  EXPECT_EQ(l.width(), 133);
  EXPECT_EQ(l.height(), 148);
  EXPECT_EQ(io::summarize(l).components, 1);
  // Swamp and water: bootybay has S/W cells, so blocking them removes free cells.
  const auto booty = test::shared_path("worlds/movingai/bootybay.map");
  if (booty) {
    io::ReadOptions o;
    o.swamp_water_blocked = true;
    EXPECT_LT(io::read_world(booty->string(), o).free_count(), io::read_world(booty->string()).free_count());
  }
}

// The leaf PNG is the paper's own 133 x 148 image: thresholded at 50 % it is exactly the
// 8,493-cell world of leafBW_8493.map, cell for cell (docs/formats.md "The leaf").
TEST(SharedWorlds, LeafPngIsTheMap) {
  const auto png = test::shared_path("worlds/leaf/leafBW.png");
  const auto map = test::shared_path("worlds/leaf/leafBW_8493.map");
  if (!png || !map) GTEST_SKIP() << "../shared/worlds/leaf not present";
  const World leaf = io::read_world(png->string());
  const World ref = io::read_world(map->string());
  EXPECT_EQ(leaf.width(), 133);
  EXPECT_EQ(leaf.height(), 148);
  EXPECT_EQ(leaf.free_count(), 8493);
  ASSERT_EQ(leaf.grid_size(), ref.grid_size());
  int differ = 0;
  for (std::int32_t i = 0; i < ref.grid_size(); ++i) differ += leaf.is_free(i) != ref.is_free(i);
  EXPECT_EQ(differ, 0);
}

// leafBWbig.png: a whole leaf's vein network, 660 x 800, 203,603 free cells at 50 %.
TEST(SharedWorlds, BigLeafPng) {
  const auto png = test::shared_path("worlds/leaf/leafBWbig.png");
  if (!png) GTEST_SKIP() << "../shared/worlds/leaf/leafBWbig.png not present";
  const World leaf = io::read_world(png->string());
  EXPECT_EQ(leaf.width(), 660);
  EXPECT_EQ(leaf.height(), 800);
  EXPECT_EQ(leaf.free_count(), 203603);
}

}  // namespace
}  // namespace tilt
