#include <gtest/gtest.h>

#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/world.hpp"

namespace tilt {
namespace {

// 4x3 world, obstacle at (1,1):
//  ....
//  .#..
//  ....
World small_world() {
  std::vector<CellKind> k(12, CellKind::Free);
  k[5] = CellKind::Obstacle;
  return World(4, 3, 1, k);
}

TEST(World, DenseIndexAndNeighbours) {
  const World w = small_world();
  EXPECT_EQ(w.free_count(), 11);
  EXPECT_EQ(w.particles().size(), 11u);
  EXPECT_EQ(w.dense(5), no_cell);
  EXPECT_EQ(w.dense(6), 5);
  EXPECT_EQ(w.neighbour(1, Direction::Down), no_cell);  // (1,0) above the obstacle
  EXPECT_EQ(w.neighbour(0, Direction::Right), 1);
  EXPECT_EQ(w.neighbour(3, Direction::Right), no_cell);  // grid edge
  EXPECT_EQ(w.neighbour(0, Direction::Up), no_cell);
  EXPECT_EQ(w.directions().size(), 4u);
  EXPECT_EQ(w.cell(6), (Cell{2, 1, 0}));
}

TEST(Engine, SmallDiscreteMergesAgainstWall) {
  const World w = small_world();
  const Engine e(w, Model{});
  Bitset c = e.start();
  e.apply(c, parse_plan("lll", 2));
  // Rows 0 and 2 pile into column 0; row 1 stops at the obstacle: (0,1) and (2,1).
  EXPECT_EQ(c.count(), 4u);
  e.apply(c, parse_plan("uu", 2));
  EXPECT_EQ(c.count(), 2u);  // (0,0) and (2,0)
  EXPECT_FALSE(e.collected(c));
  e.apply(c, parse_plan("ll", 2));
  EXPECT_EQ(c.count(), 1u);
  EXPECT_TRUE(e.collected(c));
}

TEST(Engine, LargeMaximalPacksSegments) {
  const World w = small_world();
  const Engine e(w, Model{MoveKind::Maximal, ParticleSize::Large, false});
  Bitset c = e.start();
  e.apply(c, Direction::Left);
  EXPECT_EQ(c.count(), 11u);  // full world: nothing can move
}

TEST(Plan, ParseRejectsUnknownLetter) {
  try {
    parse_plan("udx", 2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.col(), 3);
    EXPECT_NE(std::string(e.what()).find("unknown move letter 'x'"), std::string::npos);
  }
  EXPECT_THROW(parse_plan("uf", 2), InputError);
  EXPECT_EQ(parse_plan("u d\nl r", 2).size(), 4u);
}

}  // namespace
}  // namespace tilt
