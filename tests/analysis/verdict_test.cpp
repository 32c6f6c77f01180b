// Verdicts against a brute-force oracle: a breadth-first search over every configuration
// reachable from the particles, driven by the independent reference simulator (never the
// fast engine, never the analysis code). >= 300 random small worlds (<= 12 free cells, 2D
// and 3D) with random partial particle sets, all four models (large particles also with
// sticky targets). Every verdict must be decisive here and equal the oracle; witnesses and
// plans are checked too. The theorem "small particles with discrete moves are collectable
// in every bounded connected world" is checked on larger random connected worlds: with
// theory_first off it must come out of the pair graph (reason all_pairs_mergeable), not
// from a search. The theory-first verdicts (Theorems 1 and 4) are compared with the
// search-based ones and with the oracle on every random world.
#include <gtest/gtest.h>

#include <random>
#include <iostream>
#include <map>
#include <set>

#include "checkers/plan_validator.hpp"
#include "checkers/reference_simulator.hpp"
#include "support/brute_force.hpp"
#include "support/test_support.hpp"
#include "tilt/analysis/transition_graph.hpp"
#include "tilt/analysis/verdict.hpp"
#include "tilt/core/components.hpp"

namespace tilt::analysis {
namespace {

using test::brute_collectable;

World small_random_world(std::mt19937_64& rng, int k) {
  test::RandomWorldOptions opt;
  const bool three_d = k % 6 == 5;
  opt.max_width = three_d ? 3 : 6;
  opt.max_height = three_d ? 3 : 5;
  opt.max_layers = three_d ? 2 : 1;
  opt.connected = k % 4 != 0;
  opt.target_density = (k % 3 == 0) ? 0.15 : 0.0;
  while (true) {
    opt.obstacle_density = std::uniform_real_distribution<double>(0.1, 0.6)(rng);
    
    World w = test::random_world(rng, opt);
    if (w.free_count() > 12) continue;
    // A random particle set of 2..n particles (all cells every fifth world).
    std::vector<std::int32_t> cells = w.free_cells();
    if (cells.size() >= 2 && k % 5 != 0) {
      std::shuffle(cells.begin(), cells.end(), rng);
      cells.resize(std::uniform_int_distribution<std::size_t>(2, cells.size())(rng));
    }
    w.set_particles(cells);
    return w;
  }
}

TEST(Verdict, EqualsBruteForceOnRandomSmallWorlds) {
  const std::uint64_t seed = 31337;
  std::mt19937_64 rng(seed);
  int worlds = 0, yes = 0, no = 0;
  std::map<std::string, int> reasons;
  for (int k = 0; k < 1500; ++k) {
    const World world = small_random_world(rng, k);
    ++worlds;
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal})
      for (auto size : {ParticleSize::Small, ParticleSize::Large})
        for (bool sticky : {false, true}) {
          if (sticky && (size == ParticleSize::Small || world.targets().empty())) continue;
          const Model model{move, size, sticky};
          const Analysis a = analyze(world, model, Limits{}, AnalyzeOptions{.theory_first = false});
          const Analysis t = analyze(world, model, Limits{});
          const bool expect = brute_collectable(world, model);
          const std::string where = "seed " + std::to_string(seed) + " world " + std::to_string(k) + " " +
                                    std::string(to_string(move)) + "/" + std::string(to_string(size)) +
                                    (sticky ? "/sticky" : "") + " reason " + std::string(to_string(a.reason));
          ASSERT_NE(a.verdict, Verdict::Unknown) << where;
          ASSERT_EQ(a.verdict == Verdict::Collectable, expect) << where;
          ASSERT_EQ(t.verdict, a.verdict) << where << " theory-first reason " << to_string(t.reason);
          ++reasons[std::string(to_string(a.reason))];
          ++reasons["theory:" + std::string(to_string(t.reason))];
          (expect ? yes : no)++;
          if (a.plan) {
            const auto v = checkers::validate(world, model, *a.plan, Goal{});
            EXPECT_TRUE(v.ok) << where << ": " << v.reason;
          }
          if (a.reason == Reason::Disconnected) {
            ASSERT_EQ(a.witness_cells.size(), 2u) << where;
            const Components c = free_components(world);
            EXPECT_NE(c.of(world, a.witness_cells[0]), c.of(world, a.witness_cells[1])) << where;
          }
          if (a.reason == Reason::UnmergeablePair || a.reason == Reason::Trapped) {
            // The two witness particles alone can never be merged.
            ASSERT_EQ(a.witness_cells.size(), 2u) << where;
            World two = world;
            two.set_particles(a.witness_cells);
            EXPECT_FALSE(brute_collectable(two, model)) << where;
          }
        }
  }
  std::cout << "[ summary  ] " << worlds << " worlds, " << yes << " collectable, " << no << " not;";
  for (const auto& [r, c] : reasons) std::cout << " " << r << "=" << c;
  std::cout << "\n";
  EXPECT_GE(worlds, 300);
  EXPECT_GT(yes, 100);
  EXPECT_GT(no, 100);
  // The random worlds exercise every criterion.
  for (const char* r : {"already_collected", "disconnected", "trapped", "unmergeable_pair", "all_pairs_mergeable",
                        "found", "exhausted", "theory:discrete_connected", "theory:sticky_delivery"})
    EXPECT_TRUE(reasons.count(r)) << "no random world was decided by " << r;
}

// Maximal moves on somewhat larger worlds (13..30 free cells), where traps and
// unmergeable pairs are common; small particles only (their reachable sets stay small).
TEST(Verdict, SmallMaximalEqualsBruteForceOnMediumWorlds) {
  const std::uint64_t seed = 8080;
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions opt;
  opt.max_width = 8;
  opt.max_height = 7;
  std::map<std::string, int> reasons;
  int worlds = 0;
  while (worlds < 150) {
    opt.obstacle_density = std::uniform_real_distribution<double>(0.2, 0.5)(rng);
    opt.connected = worlds % 2 == 0;
    World world = test::random_world(rng, opt);
    if (world.free_count() < 13 || world.free_count() > 30) continue;
    std::vector<std::int32_t> cells = world.free_cells();
    if (worlds % 3 != 0) {
      std::shuffle(cells.begin(), cells.end(), rng);
      cells.resize(std::uniform_int_distribution<std::size_t>(2, 6)(rng));
    }
    world.set_particles(cells);
    const Model model{MoveKind::Maximal, ParticleSize::Small, false};
    const Analysis a = analyze(world, model, Limits{});
    const std::string where = "seed " + std::to_string(seed) + " world " + std::to_string(worlds) + " reason " +
                              std::string(to_string(a.reason));
    ASSERT_NE(a.verdict, Verdict::Unknown) << where;
    ASSERT_EQ(a.verdict == Verdict::Collectable, brute_collectable(world, model)) << where;
    ++reasons[std::string(to_string(a.reason))];
    ++worlds;
  }
  std::cout << "[ summary  ] " << worlds << " maximal worlds:";
  for (const auto& [r, c] : reasons) std::cout << " " << r << "=" << c;
  std::cout << "\n";
  for (const char* r : {"trapped", "unmergeable_pair", "all_pairs_mergeable"})
    EXPECT_TRUE(reasons.count(r)) << "no medium world was decided by " << r;
}

// Paper Theorem: small particles, discrete moves, bounded connected world => collectable.
// The analysis must prove it from the pair graph on every random connected world.
TEST(Verdict, SmallDiscreteCollectableInEveryConnectedWorld) {
  const std::uint64_t seed = 2016;
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions opt;
  opt.connected = true;
  for (int k = 0; k < 150; ++k) {
    opt.max_width = k % 5 == 4 ? 5 : 14;
    opt.max_height = k % 5 == 4 ? 5 : 12;
    opt.max_layers = k % 5 == 4 ? 4 : 1;
    opt.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.6)(rng);
    opt.particle_density = k % 2 ? 1.0 : 0.3;
    const World world = test::random_world(rng, opt);
    const Analysis a = analyze(world, Model{MoveKind::Discrete, ParticleSize::Small, false}, Limits{},
                               AnalyzeOptions{.theory_first = false});
    ASSERT_EQ(a.verdict, Verdict::Collectable) << "seed " << seed << " world " << k;
    EXPECT_TRUE(a.reason == Reason::AllPairsMergeable || a.reason == Reason::AlreadyCollected)
        << "seed " << seed << " world " << k << " reason " << to_string(a.reason);
    const Analysis t = analyze(world, Model{MoveKind::Discrete, ParticleSize::Small, false}, Limits{});
    EXPECT_TRUE(t.reason == Reason::DiscreteConnected || t.reason == Reason::AlreadyCollected)
        << "seed " << seed << " world " << k << " reason " << to_string(t.reason);
    if (world.particles().size() > 1) {
      EXPECT_EQ(a.facts.every_configuration_collectable, true) << "seed " << seed << " world " << k;
    }
  }
}

// Under maximal moves the same worlds are often not collectable: the analysis must not
// claim the theorem there (guards against a hard-coded "connected => collectable").
TEST(Verdict, MaximalMovesBreakTheTheoremSomewhere) {
  const std::uint64_t seed = 99;
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions opt;
  opt.connected = true;
  opt.max_width = 10;
  opt.max_height = 10;
  int refuted = 0;
  for (int k = 0; k < 60; ++k) {
    opt.obstacle_density = std::uniform_real_distribution<double>(0.1, 0.5)(rng);
    const World world = test::random_world(rng, opt);
    const Analysis a = analyze(world, Model{MoveKind::Maximal, ParticleSize::Small, false}, Limits{});
    refuted += a.verdict == Verdict::NotCollectable;
  }
  EXPECT_GT(refuted, 0) << "seed " << seed;
}

TEST(Verdict, LimitsGiveUnknown) {
  // Large particles in an open 6x6 room, half full: the reachable set is large; a node
  // limit of 10 stops the search before it decides.
  std::vector<CellKind> kinds(36, CellKind::Free);
  std::vector<std::int32_t> ps{0, 2, 4, 13, 15, 17, 24, 26, 28, 35};
  const World world(6, 6, 1, kinds, ps);
  Limits limits;
  limits.max_nodes = 10;
  const Analysis a = analyze(world, Model{MoveKind::Discrete, ParticleSize::Large, false}, limits);
  EXPECT_EQ(a.verdict, Verdict::Unknown);
  EXPECT_EQ(a.reason, Reason::LimitReached);
  // The small-particle pair graph of a 40,000-cell room does not fit in 16 MiB.
  const World big(200, 200, 1, std::vector<CellKind>(40000, CellKind::Free));
  Limits tight;
  tight.max_memory_mb = 16;
  const Analysis b = analyze(big, Model{MoveKind::Maximal, ParticleSize::Small, false}, tight);
  EXPECT_EQ(b.verdict, Verdict::Unknown);
  EXPECT_FALSE(b.facts.pair_graph_built);
}

// A 200,000-cell room is decided by the theorems alone: no pair table is built (it would
// need 80 GB), for a connected room (Theorem 1) and for one split by a wall (Fig. 3a).
TEST(Verdict, TheoryDecidesHugeWorldsWithoutPairTable) {
  const int W = 500, H = 400;
  std::vector<CellKind> kinds(static_cast<std::size_t>(W) * H, CellKind::Free);
  const World open(W, H, 1, kinds);
  const Model small{MoveKind::Discrete, ParticleSize::Small, false};
  const Analysis a = analyze(open, small, Limits{});
  EXPECT_EQ(a.verdict, Verdict::Collectable);
  EXPECT_EQ(a.reason, Reason::DiscreteConnected);
  EXPECT_FALSE(a.facts.pair_graph_built);
  EXPECT_EQ(a.facts.every_configuration_collectable, true);
  for (int y = 0; y < H; ++y) kinds[static_cast<std::size_t>(y) * W + W / 2] = CellKind::Obstacle;
  const World split(W, H, 1, kinds);
  const Analysis b = analyze(split, small, Limits{});
  EXPECT_EQ(b.verdict, Verdict::NotCollectable);
  EXPECT_EQ(b.reason, Reason::Disconnected);
  EXPECT_FALSE(b.facts.pair_graph_built);
  ASSERT_EQ(b.witness_regions.size(), 2u);
  EXPECT_EQ(b.witness_regions[0].size() + b.witness_regions[1].size(), static_cast<std::size_t>(W - 1) * H);
}

TEST(TransitionGraph, DiscreteComponentsAreClosedClasses) {
  const std::uint64_t seed = 5;
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions opt;
  for (int k = 0; k < 50; ++k) {
    opt.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.6)(rng);
    const World world = test::random_world(rng, opt);
    const auto tc = transition_classes(world, MoveKind::Discrete);
    const auto comp = free_components(world);
    EXPECT_EQ(tc.scc_count, comp.count()) << "seed " << seed << " world " << k;
    EXPECT_EQ(static_cast<std::int32_t>(tc.closed_classes.size()), comp.count());
    // Maximal: every closed-class cell is a stop cell of some command, and a lone
    // particle starting in a closed class reaches exactly that class.
    const auto tm = transition_classes(world, MoveKind::Maximal);
    for (const auto& cls : tm.closed_classes) {
      const auto r = reachable_cells(world, MoveKind::Maximal, {cls.front()});
      EXPECT_EQ(r, cls) << "seed " << seed << " world " << k;
    }
  }
}

}  // namespace
}  // namespace tilt::analysis
