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

// The leaf PNG is 660 x 800; the .map is the 1:1 crop at (224, 272) of size 133 x 148 with
// hand edits (a blocked border ring and bridges that make it one component). These are the
// measured facts docs/formats.md states; the test keeps them true.
TEST(SharedWorlds, LeafPngCropAgainstTheMap) {
  const auto png = test::shared_path("worlds/leaf/leafBW.png");
  const auto map = test::shared_path("worlds/leaf/leafBW_8493.map");
  if (!png || !map) GTEST_SKIP() << "../shared/worlds/leaf not present";
  const World full = io::read_world(png->string());
  EXPECT_EQ(full.width(), 660);
  EXPECT_EQ(full.height(), 800);
  io::ReadOptions o;
  o.crop_x = 224;
  o.crop_y = 272;
  o.crop_width = 133;
  o.crop_height = 148;
  const World crop = io::read_world(png->string(), o);
  const World ref = io::read_world(map->string());
  ASSERT_EQ(crop.width(), ref.width());
  ASSERT_EQ(crop.height(), ref.height());
  int differ = 0, border = 0;
  for (std::int32_t i = 0; i < ref.grid_size(); ++i) {
    if (crop.is_free(i) == ref.is_free(i)) continue;
    ++differ;
    const Cell c = ref.cell(i);
    if (c.x == 0 || c.y == 0 || c.x == ref.width() - 1 || c.y == ref.height() - 1) ++border;
  }
  EXPECT_EQ(crop.free_count(), 8384);
  EXPECT_EQ(differ, 681);
  EXPECT_EQ(border, 219);
  // No other 133 x 148 window at scale 1 comes close (the search is in docs/formats.md);
  // shifting by one pixel already disagrees on thousands of cells.
  o.crop_x = 225;
  const World shifted = io::read_world(png->string(), o);
  int differ_shifted = 0;
  for (std::int32_t i = 0; i < ref.grid_size(); ++i) differ_shifted += shifted.is_free(i) != ref.is_free(i);
  EXPECT_GT(differ_shifted, 3000);
}

}  // namespace
}  // namespace tilt
