// Tests for the world families: connectivity, exact cell counts where the family fixes
// them, particles on every free non-target cell, determinism for a seed, metadata.
#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/generate/grid_builder.hpp"

namespace {

using tilt::World;
namespace gen = tilt::generate;

int degree(const World& w, std::int32_t i) {
  int d = 0;
  for (auto dir : w.directions()) d += w.neighbour(i, dir) != tilt::no_cell;
  return d;
}

std::string picture(const World& w) {
  std::string s;
  for (int y = 0; y < w.height(); ++y) {
    for (int x = 0; x < w.width(); ++x) {
      const auto i = w.index(x, y);
      s += w.is_target(i) ? 'T' : w.is_free(i) ? '.' : '#';
    }
    s += '\n';
  }
  return s;
}

void expect_well_formed(const World& w) {
  ASSERT_GT(w.free_count(), 0);
  EXPECT_EQ(tilt::test::reachable_free_cells(w), w.free_count()) << picture(w);
  std::vector<std::int32_t> expected;
  for (auto i : w.free_cells())
    if (!w.is_target(i)) expected.push_back(i);
  EXPECT_EQ(w.particles(), expected);
}

TEST(Families, AllWellFormedAndDeterministic) {
  for (const auto& f : gen::family_names()) {
    for (int size : {5, 8, 13, 21}) {
      for (std::uint64_t seed : {0ULL, 1ULL, 99ULL}) {
        SCOPED_TRACE(testing::Message() << f << " size " << size << " seed " << seed);
        const World a = gen::generate(f, size, seed);
        const World b = gen::generate(f, size, seed);
        expect_well_formed(a);
        EXPECT_EQ(picture(a), picture(b));
        ASSERT_GE(a.metadata().size(), 3u);
        EXPECT_EQ(a.metadata()[0], (std::pair<std::string, std::string>{"family", f}));
        EXPECT_EQ(a.metadata()[1].second, std::to_string(size));
        EXPECT_EQ(a.metadata()[2].second, std::to_string(seed));
      }
    }
  }
}

TEST(Families, SeedsGiveDifferentWorlds) {
  for (const std::string f : {"polyomino", "maze", "comb", "rooms", "vascular", "square"}) {
    SCOPED_TRACE(f);
    int different = 0;
    const std::string first = picture(gen::generate(f, 12, 0));
    for (std::uint64_t s = 1; s <= 8; ++s) different += picture(gen::generate(f, 12, s)) != first;
    EXPECT_GE(different, 7);
  }
}

TEST(Maze, PerfectMazeIsATreeWithExactCellCount) {
  for (int size : {1, 2, 7, 30}) {
    const World w = gen::maze(size, 5, 0.0);
    EXPECT_EQ(w.width(), 2 * size - 1);
    EXPECT_EQ(w.free_count(), 2 * size * size - 1);  // size² rooms + size²-1 passages
    expect_well_formed(w);
    std::int64_t edges = 0;
    for (auto i : w.free_cells()) edges += degree(w, i);
    EXPECT_EQ(edges / 2, w.free_count() - 1) << "a spanning tree has F-1 edges";
  }
  // loops add cells, all loops gives the full lattice of cells without the wall crossings
  EXPECT_GT(gen::maze(20, 5, 0.3).free_count(), gen::maze(20, 5, 0.0).free_count());
  EXPECT_EQ(gen::maze(6, 5, 1.0).free_count(), 11 * 11 - 25);
}

TEST(Comb, ToothLengthsInRange) {
  for (int size : {1, 4, 9, 40}) {
    const World w = gen::comb(size, 3);
    EXPECT_EQ(w.width(), 2 * size - 1);
    std::int64_t teeth = 0;
    for (int t = 0; t < size; ++t) {
      int len = 0;
      while (len + 1 < w.height() && w.is_free(w.index(2 * t, len + 1))) ++len;
      EXPECT_GE(len, (size + 1) / 2);
      EXPECT_LE(len, size);
      teeth += len;
    }
    EXPECT_EQ(w.free_count(), 2 * size - 1 + teeth);
  }
}

TEST(Spiral, IsASimplePath) {
  for (int size : {1, 2, 3, 5, 10, 31}) {
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      const World w = gen::spiral(size, seed);
      expect_well_formed(w);
      int ends = 0;
      for (auto i : w.free_cells()) {
        const int d = degree(w, i);
        EXPECT_LE(d, 2) << picture(w);
        ends += d <= 1;
      }
      EXPECT_EQ(ends, w.free_count() == 1 ? 1 : 2) << picture(w);
      if (size >= 3) {
        EXPECT_GE(w.free_count(), size * size / 2 - size) << picture(w);
      }
    }
  }
}

TEST(Rooms, TreeOfRoomsHasExactCellCount) {
  for (int size : {1, 2, 5}) {
    const World w = gen::rooms(size, 2, 0.0);
    EXPECT_EQ(w.free_count(), 16 * size * size + size * size - 1);
    expect_well_formed(w);
  }
  const World all = gen::rooms(4, 2, 1.0);
  EXPECT_EQ(all.free_count(), 16 * 16 + 2 * 4 * 3);
}

TEST(FilledSquare, TargetAtCentre) {
  for (int size : {1, 3, 4, 9}) {
    const World w = gen::filled_square(size);
    const int k = size | 1;
    EXPECT_EQ(w.free_count(), k * k);
    ASSERT_EQ(w.targets().size(), 1u);
    EXPECT_EQ(w.targets()[0], w.index(k / 2, k / 2));
    EXPECT_EQ(static_cast<int>(w.particles().size()), k * k - 1);
  }
}

TEST(Square, EmptySquareAndLargestComponent) {
  EXPECT_EQ(gen::square(17, 1, 0.0).free_count(), 17 * 17);
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const World w = gen::square(30, seed, 0.4);
    expect_well_formed(w);
    EXPECT_LE(w.width(), 30);
  }
}

TEST(Vascular, BranchingTreeFillsBox) {
  for (int size : {5, 20, 60}) {
    const World w = gen::vascular(size, 4);
    expect_well_formed(w);
    EXPECT_LE(w.width(), size);
    EXPECT_LE(w.height(), size);
    if (size >= 20) {
      EXPECT_GE(w.width(), size / 2) << picture(w);
      EXPECT_LT(w.free_count(), size * size / 2) << "veins, not a blob\n" << picture(w);
      int branch_points = 0;
      for (auto i : w.free_cells()) branch_points += degree(w, i) >= 3;
      EXPECT_GE(branch_points, 3) << picture(w);
    }
  }
}

TEST(WithTarget, Placements) {
  const World w = gen::square(9, 0, 0.0);
  EXPECT_EQ(gen::with_target(w, gen::TargetPlacement::Centre, 0).targets(), std::vector<std::int32_t>{w.index(4, 4)});
  EXPECT_EQ(gen::with_target(w, gen::TargetPlacement::Corner, 0).targets(), std::vector<std::int32_t>{w.index(0, 0)});
  const World r = gen::with_target(w, gen::TargetPlacement::Random, 7);
  ASSERT_EQ(r.targets().size(), 1u);
  EXPECT_EQ(r.particles().size(), 80u);
  EXPECT_EQ(gen::with_target(w, gen::TargetPlacement::None, 0).targets().size(), 0u);
  gen::FamilyOptions o;
  o.target = gen::TargetPlacement::Corner;
  EXPECT_EQ(gen::generate("filled_square", 5, 0, o).targets(), std::vector<std::int32_t>{0});
}

TEST(Families, BadArguments) {
  EXPECT_THROW(gen::generate("nope", 5, 0), std::invalid_argument);
  EXPECT_THROW(gen::generate("maze", 0, 0), std::invalid_argument);
  EXPECT_THROW(gen::generate("vascular", 4, 0), std::invalid_argument);
  EXPECT_THROW(gen::maze(5, 0, 1.5), std::invalid_argument);
  EXPECT_THROW(gen::square(5, 0, 1.0), std::invalid_argument);
  EXPECT_THROW(gen::generate("vascular", 100000, 0), std::invalid_argument);  // refused before any work
  EXPECT_THROW(gen::generate("rooms", 500, 0), std::invalid_argument);
}

}  // namespace
