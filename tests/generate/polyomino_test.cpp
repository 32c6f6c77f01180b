// Tests for the random polyomino generator: exact cell count, 4-connectivity, every free
// cell a particle, determinism for a seed and variety across seeds.
#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "tilt/generate/polyomino.hpp"

namespace {

using tilt::World;

std::vector<tilt::CellKind> kinds(const World& w) {
  std::vector<tilt::CellKind> k;
  for (std::int32_t i = 0; i < w.grid_size(); ++i) k.push_back(w.kind(i));
  return k;
}

TEST(RandomPolyomino, ExactCountConnectedFull) {
  for (int cells : {1, 2, 3, 7, 20, 64, 300, 2000}) {
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      SCOPED_TRACE(testing::Message() << "cells " << cells << " seed " << seed);
      const World w = tilt::generate::random_polyomino(cells, seed);
      EXPECT_EQ(w.free_count(), cells);
      EXPECT_EQ(tilt::test::reachable_free_cells(w), cells);
      EXPECT_EQ(w.particles(), w.free_cells());
      EXPECT_EQ(w.layers(), 1);
      // bounding box is tight: every border row and column has a free cell
      bool top = false, bottom = false, left = false, right = false;
      for (auto i : w.free_cells()) {
        const auto c = w.cell(i);
        top |= c.y == 0, bottom |= c.y == w.height() - 1;
        left |= c.x == 0, right |= c.x == w.width() - 1;
      }
      EXPECT_TRUE(top && bottom && left && right);
    }
  }
}

TEST(RandomPolyomino, DeterministicForSeedAndVariesAcrossSeeds) {
  const World a = tilt::generate::random_polyomino(100, 42);
  const World b = tilt::generate::random_polyomino(100, 42);
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  EXPECT_EQ(kinds(a), kinds(b));
  int different = 0;
  for (std::uint64_t s = 0; s < 10; ++s) {
    const World c = tilt::generate::random_polyomino(100, s);
    if (c.width() != a.width() || c.height() != a.height() || kinds(c) != kinds(a)) ++different;
  }
  EXPECT_GE(different, 9);
}

TEST(RandomPolyomino, CompactBoundingBox) {
  // Eden growth is roughly round: 2000 cells fit in a box much smaller than a line.
  const World w = tilt::generate::random_polyomino(2000, 7);
  EXPECT_LT(w.width() * w.height(), 4 * 2000);
  EXPECT_LT(std::max(w.width(), w.height()), 120);
}

TEST(RandomPolyomino, RejectsEmpty) {
  EXPECT_THROW(tilt::generate::random_polyomino(0, 1), std::invalid_argument);
}

}  // namespace
