// Components and the iFUB diameter against simple oracles (flood fill, all-pairs BFS) on
// seeded random worlds, 2D and 3D, connected or not, plus hand-checked shapes.
#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/io/world_summary.hpp"

namespace tilt {
namespace {

std::int64_t count_components(const World& w) {
  std::vector<char> seen(static_cast<std::size_t>(w.grid_size()), 0);
  std::int64_t n = 0;
  for (auto s : w.free_cells()) {
    if (seen[static_cast<std::size_t>(s)]) continue;
    ++n;
    std::vector<std::int32_t> st{s};
    seen[static_cast<std::size_t>(s)] = 1;
    while (!st.empty()) {
      auto c = st.back();
      st.pop_back();
      for (auto d : all_directions) {
        auto j = w.neighbour(c, d);
        if (j != no_cell && !seen[static_cast<std::size_t>(j)]) {
          seen[static_cast<std::size_t>(j)] = 1;
          st.push_back(j);
        }
      }
    }
  }
  return n;
}

TEST(Summary, HandCheckedShapes) {
  // A 7-cell corridor: diameter 6. A 4 x 3 room: 3 + 2 = 5. A U shape around a wall.
  EXPECT_EQ(io::summarize(io::parse_tilt(".......\n", "c")).diameter, 6);
  EXPECT_EQ(io::summarize(io::parse_tilt("....\n....\n....\n", "r")).diameter, 5);
  const auto u = io::summarize(io::parse_tilt("...\n.#.\n.#.\n", "u"));
  EXPECT_EQ(u.diameter, 6);  // (0,2) -> (0,0) -> (2,0) -> (2,2)
  EXPECT_TRUE(u.diameter_exact);
  EXPECT_EQ(u.components, 1);
  const auto two = io::summarize(io::parse_tilt("..#....\n", "t"));
  EXPECT_EQ(two.components, 2);
  EXPECT_EQ(two.largest_component, 4);
  EXPECT_EQ(two.diameter, 3);
  EXPECT_EQ(io::summarize(io::parse_tilt(".\n", "one")).diameter, 0);
}

TEST(Summary, MatchesAllPairsOnRandomWorlds) {
  for (std::uint64_t seed = 1; seed <= 600; ++seed) {
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.max_width = seed % 3 == 0 ? 30 : 12;
    o.max_height = seed % 3 == 0 ? 30 : 12;
    o.max_layers = seed % 4 == 0 ? 4 : 1;
    o.obstacle_density = 0.1 + 0.05 * static_cast<double>(seed % 9);
    o.connected = seed % 2 == 0;
    const World w = test::random_world(rng, o);
    const auto s = io::summarize(w);
    ASSERT_TRUE(s.diameter_exact) << "seed " << seed;
    ASSERT_EQ(s.diameter, io::diameter_all_pairs(w)) << "seed " << seed;
    ASSERT_EQ(s.diameter_upper, s.diameter) << "seed " << seed;
    ASSERT_EQ(s.components, count_components(w)) << "seed " << seed;
  }
}

TEST(Summary, BudgetGivesProvenBounds) {
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.max_width = 25;
    o.max_height = 25;
    o.obstacle_density = 0.35;
    const World w = test::random_world(rng, o);
    const auto truth = io::diameter_all_pairs(w);
    const auto s = io::summarize(w, 1);  // stop as soon as possible
    ASSERT_LE(s.diameter, truth) << "seed " << seed;
    ASSERT_GE(s.diameter_upper, truth) << "seed " << seed;
    ASSERT_EQ(s.diameter_exact, s.diameter == s.diameter_upper) << "seed " << seed;
  }
}

}  // namespace
}  // namespace tilt
