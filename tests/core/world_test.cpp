#include <gtest/gtest.h>

#include <atomic>

#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/limits.hpp"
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

// Building a world and its motion tables is linear in the grid but seconds on the largest
// worlds (a 4000 x 4000 square: ~5 s), so both poll the question's budget (issue 24): under
// a budget whose stop flag is raised they end with LimitReached; outside any budget the
// same world is built.
TEST(World, BuildingPollsTheBudgetInScope) {
  const std::vector<CellKind> kinds(std::size_t{1} << 21, CellKind::Free);  // 2048 x 1024
  const std::atomic<bool> stop{true};
  const Budget stopped({}, &stop);
  {
    const Budget::Scope scope(stopped);
    try {
      const World w(2048, 1024, 1, kinds);
      ADD_FAILURE() << "the world was built although the budget had ended";
    } catch (const LimitReached& e) {
      EXPECT_EQ(e.reason, StopReason::Stopped);
    }
  }
  const World w(2048, 1024, 1, kinds);
  {
    const Budget::Scope scope(stopped);
    try {
      const Engine e(w, Model{});
      ADD_FAILURE() << "the motion tables were built although the budget had ended";
    } catch (const LimitReached& e) {
      EXPECT_EQ(e.reason, StopReason::Stopped);
    }
  }
  const Engine e(w, Model{});
  EXPECT_EQ(e.start().count(), w.free_count());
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
