// PairGraph against a brute-force oracle: for every pair of free cells, a forward BFS over
// two-particle configurations with the fast engine until the particles merge. Exact
// distances are required (planners walk them forward), so the test compares every pair on
// >= 200 seeded random worlds (2D and 3D, both move kinds), and extracts a merge word by
// walking distances down, checked with the independent plan validator.
#include <gtest/gtest.h>

#include <deque>
#include <random>
#include <unordered_map>

#include "checkers/plan_validator.hpp"
#include "support/test_support.hpp"
#include "tilt/analysis/pair_graph.hpp"
#include "tilt/core/components.hpp"
#include "tilt/core/engine.hpp"

namespace tilt::analysis {
namespace {

// Shortest number of commands merging the particles at a and b, or -1.
std::int32_t brute_distance(const Engine& engine, std::int32_t a, std::int32_t b) {
  if (a == b) return 0;
  const World& w = engine.world();
  Bitset start(static_cast<std::size_t>(w.grid_size()));
  start.set(static_cast<std::size_t>(a));
  start.set(static_cast<std::size_t>(b));
  std::unordered_map<Bitset, std::int32_t> seen{{start, 0}};
  std::deque<Bitset> queue{start};
  while (!queue.empty()) {
    Bitset cur = queue.front();
    queue.pop_front();
    const auto dist = seen[cur];
    for (auto d : w.directions()) {
      Bitset next = cur;
      engine.apply(next, d);
      if (next.count() == 1) return dist + 1;
      if (seen.emplace(next, dist + 1).second) queue.push_back(next);
    }
  }
  return -1;
}

TEST(PairGraph, DistancesEqualBruteForceOnRandomWorlds) {
  const std::uint64_t seed = 20260315;
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions opt;
  int worlds = 0;
  for (int k = 0; k < 240; ++k) {
    opt.max_width = 7;
    opt.max_height = 7;
    opt.max_layers = (k % 5 == 4) ? 3 : 1;
    if (opt.max_layers > 1) opt.max_width = opt.max_height = 4;
    opt.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.55)(rng);
    opt.connected = (k % 3 != 0);
    const World world = test::random_world(rng, opt);
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal}) {
      const Engine engine(world, Model{move, ParticleSize::Small, false});
      const auto g = build_pair_graph(world, move, Limits{});
      ASSERT_TRUE(g.has_value());
      const Components comp = free_components(world);
      std::int32_t max_d = 0;
      std::uint64_t bad = 0, mergeable = 0;
      const auto& free = world.free_cells();
      for (std::size_t i = 0; i < free.size(); ++i)
        for (std::size_t j = i; j < free.size(); ++j) {
          const auto expect = brute_distance(engine, free[i], free[j]);
          ASSERT_EQ(g->distance(free[i], free[j]), expect)
              << "seed " << seed << " world " << k << " move " << to_string(move) << " cells "
              << free[i] << "," << free[j];
          ASSERT_EQ(g->distance(free[j], free[i]), expect);
          max_d = std::max(max_d, expect);
          if (i != j && expect >= 0) ++mergeable;
          if (i != j && expect < 0 && comp.dense_component[i] == comp.dense_component[j]) ++bad;
        }
      EXPECT_EQ(g->max_distance(), max_d) << "seed " << seed << " world " << k;
      EXPECT_EQ(g->mergeable_pairs(), mergeable);
      EXPECT_EQ(g->unmergeable_pairs(), bad);
      EXPECT_EQ(g->all_mergeable(), bad == 0);
      EXPECT_EQ(g->pairs(), free.size() * (free.size() - 1) / 2);
      EXPECT_EQ(g->memory_bytes(), g->pairs() * 2);
      if (g->unmergeable_witness()) {
        const auto [a, b] = *g->unmergeable_witness();
        EXPECT_EQ(brute_distance(engine, a, b), -1);
        EXPECT_EQ(comp.of(world, a), comp.of(world, b));
      }
      ++worlds;
    }
  }
  EXPECT_GE(worlds, 400);  // 240 worlds x 2 move kinds
}

// Walking distances down with the engine yields a merge word of exactly distance(a, b)
// commands; the validator (own simulator) confirms it merges the two particles.
TEST(PairGraph, DistancesYieldValidMergeWords) {
  const std::uint64_t seed = 77;
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions opt;
  opt.max_width = 10;
  opt.max_height = 10;
  opt.connected = true;
  int checked = 0;
  for (int k = 0; k < 60; ++k) {
    opt.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.5)(rng);
    World world = test::random_world(rng, opt);
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal}) {
      const Model model{move, ParticleSize::Small, false};
      const Engine engine(world, model);
      const auto g = build_pair_graph(world, move, Limits{});
      ASSERT_TRUE(g);
      const auto& free = world.free_cells();
      std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
      for (int t = 0; t < 10; ++t) {
        const std::int32_t a0 = free[pick(rng)], b0 = free[pick(rng)];
        std::int32_t a = a0, b = b0;
        const auto d0 = g->distance(a, b);
        if (d0 < 0) continue;
        Plan plan;
        while (a != b) {
          bool stepped = false;
          for (auto d : world.directions()) {
            Bitset one(static_cast<std::size_t>(world.grid_size()));
            const auto na = engine.track(one, a, d), nb = engine.track(one, b, d);
            if (g->distance(na, nb) == g->distance(a, b) - 1) {
              plan.push_back(d);
              a = na;
              b = nb;
              stepped = true;
              break;
            }
          }
          ASSERT_TRUE(stepped) << "seed " << seed << " world " << k << ": no descending command";
        }
        EXPECT_EQ(static_cast<std::int32_t>(plan.size()), d0);
        ++checked;
        world.set_particles({a0, b0});
        const auto v = checkers::validate(world, model, plan, Goal{});
        EXPECT_TRUE(v.ok) << "seed " << seed << " world " << k << ": " << v.reason;
      }
    }
  }
  EXPECT_GE(checked, 300);
}

TEST(PairGraph, MemoryLimitStopsBeforeAllocating) {
  // 200 x 200 open room: 40,000 cells, ~800 M pairs, 1.6 GB table: a 64 MiB limit stops it.
  std::vector<CellKind> kinds(200 * 200, CellKind::Free);
  const World world(200, 200, 1, kinds);
  Limits limits;
  limits.max_memory_mb = 64;
  EXPECT_FALSE(build_pair_graph(world, MoveKind::Maximal, limits).has_value());
}

// A tight memory limit caps the BFS frontier lists; the levels that overflow them are found
// by scanning the table instead. The distances must not change.
TEST(PairGraph, FrontierOverflowFallsBackToScanningWithSameDistances) {
  const std::uint64_t seed = 4242;
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions opt;
  opt.max_width = opt.max_height = 45;
  opt.obstacle_density = 0.15;
  opt.connected = true;
  std::int32_t scanned = 0;
  for (int k = 0; k < 2; ++k) {
    World world = test::random_world(rng, opt);
    while (world.free_count() < 1200) world = test::random_world(rng, opt);
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal}) {
      const auto full = build_pair_graph(world, move, Limits{});
      Limits tight;
      tight.max_memory_mb = PairGraph::table_bytes(world.free_count()) / (1 << 20) + 2;
      const auto lean = build_pair_graph(world, move, tight);
      ASSERT_TRUE(full && lean) << "seed " << seed;
      const auto n = world.free_count();
      std::uint64_t diffs = 0;
      for (std::int32_t j = 0; j < n; ++j)
        for (std::int32_t i = 0; i < j; ++i) diffs += full->distance_dense(i, j) != lean->distance_dense(i, j);
      EXPECT_EQ(diffs, 0u) << "seed " << seed << " world " << k;
      EXPECT_EQ(full->max_distance(), lean->max_distance());
      EXPECT_EQ(full->scanned_levels(), 0);
      scanned += lean->scanned_levels();
    }
  }
  EXPECT_GT(scanned, 0);  // the fallback really ran
}

TEST(PairGraph, SingleCellAndEmptyPairs) {
  const World world(1, 1, 1, {CellKind::Free});
  const auto g = build_pair_graph(world, MoveKind::Discrete, Limits{});
  ASSERT_TRUE(g);
  EXPECT_EQ(g->pairs(), 0u);
  EXPECT_EQ(g->distance(0, 0), 0);
  EXPECT_TRUE(g->all_mergeable());
  EXPECT_EQ(g->max_distance(), 0);
}

}  // namespace
}  // namespace tilt::analysis
