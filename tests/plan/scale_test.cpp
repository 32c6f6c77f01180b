// The scale planner and its lower bounds (tilt/plan/scale_planner.hpp, scale_bounds.hpp).
// Every plan is replayed by the independent validator; on tiny worlds the plan is never
// shorter than the paper BFS optimum and the lower bound never above it; the pair bound
// agrees with the pair graph's exact merge distance; infeasibility agrees with the
// components; medium generated worlds (vascular trees, mazes, rooms, combs) all collect.
#include <gtest/gtest.h>

#include <atomic>

#include <random>
#include <string>

#include "checkers/plan_validator.hpp"
#include "support/test_support.hpp"
#include "tilt/analysis/pair_graph.hpp"
#include "tilt/core/components.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/plan/bfs.hpp"
#include "tilt/plan/scale_bounds.hpp"
#include "tilt/plan/scale_planner.hpp"

namespace tilt {
namespace {

constexpr Model small_discrete{MoveKind::Discrete, ParticleSize::Small, false};

void expect_collects(const World& w, const Plan& plan, const std::string& what) {
  const auto v = checkers::validate(w, small_discrete, plan, Goal{});
  EXPECT_TRUE(v.ok) << what << ": plan " << to_string(plan) << " does not collect: " << v.reason;
}

TEST(ScalePlanner, RandomSmallWorldsAgainstBfsAndValidator) {
  int found = 0, infeasible = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    const bool three_d = seed % 7 == 0;
    o.max_width = three_d ? 3 : 6;
    o.max_height = three_d ? 3 : 5;
    o.max_layers = three_d ? 2 : 1;
    o.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.5)(rng);
    o.particle_density = seed % 3 == 0 ? 0.4 : 1.0;
    o.connected = seed % 5 != 0;
    const World w = test::random_world(rng, o);
    if (w.free_count() > 14) continue;
    const std::string what = "seed " + std::to_string(seed);
    const Engine e(w, small_discrete);
    const auto bfs = plan::paper_bfs(e, e.start(), Limits{});
    for (std::size_t endgame : {0, 12}) {  // CollectAB steps only; the backward beam endgame
      plan::ScaleOptions so;
      so.endgame_width = endgame;
      so.shorten = seed % 2 == 0;
      const auto r = plan::scale_collect(e, e.start(), Limits{}, so);
      const std::string where = what + " endgame " + std::to_string(endgame);
      if (bfs.status == plan::Status::Infeasible) {
        EXPECT_EQ(r.status, plan::Status::Infeasible) << where;
        EXPECT_FALSE(in_one_component(w, free_components(w), e.start())) << where;
        ++infeasible;
        continue;
      }
      ASSERT_EQ(r.status, plan::Status::Found) << where << ": " << r.note;
      ASSERT_TRUE(r.has_plan) << where;
      expect_collects(w, r.plan, where);
      EXPECT_GE(r.plan.size(), bfs.plan.size()) << where;
      EXPECT_LE(r.lower_bound, bfs.plan.size()) << where << ": " << r.note;
      ++found;
    }
  }
  EXPECT_GT(found, 300);
  EXPECT_GT(infeasible, 10);
}

// The pair bound against the pair graph: never above the exact merge distance of its pair,
// equal when the search says exact; the radius never above the optimum.
TEST(ScaleBounds, PairDepthAgreesWithPairGraph) {
  int exact = 0, cut = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    std::mt19937_64 rng(seed * 7919);
    test::RandomWorldOptions o;
    o.max_width = 12;
    o.max_height = 10;
    o.connected = true;
    o.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.5)(rng);
    const World w = test::random_world(rng, o);
    if (w.particles().size() < 2) continue;
    const Engine e(w, small_discrete);
    plan::ScaleBoundOptions bo;
    bo.pair_nodes = seed % 2 ? 1u << 16 : 40;  // small budgets stop the search early
    const auto b = plan::scale_lower_bound(e, e.start(), Limits{}, bo);
    const auto pg = analysis::build_pair_graph(w, MoveKind::Discrete, Limits{});
    ASSERT_TRUE(pg);
    const auto truth = pg->distance(b.pair_a, b.pair_b);
    const std::string what = "seed " + std::to_string(seed);
    ASSERT_GE(truth, 1) << what;
    EXPECT_LE(b.pair_depth, static_cast<std::uint64_t>(truth)) << what;
    if (b.pair_exact) {
      EXPECT_EQ(b.pair_depth, static_cast<std::uint64_t>(truth)) << what;
      ++exact;
    } else {
      ++cut;
    }
    if (w.free_count() <= 16) {
      const auto bfs = plan::paper_bfs(e, e.start(), Limits{});
      ASSERT_EQ(bfs.status, plan::Status::Found) << what;
      EXPECT_LE(b.value, bfs.plan.size()) << what;
    }
  }
  EXPECT_GT(exact, 20);
  EXPECT_GT(cut, 20);
}

TEST(ScalePlanner, GeneratedFamiliesCollectWithABoundAboveOne) {
  struct Case {
    const char* name;
    World world;
  };
  std::vector<Case> cases;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    cases.push_back({"vascular 60", generate::vascular(60, seed)});
    cases.push_back({"maze 12", generate::maze(12, seed, 0.1)});
    cases.push_back({"rooms 5", generate::rooms(5, seed, 0.2)});
    cases.push_back({"comb 15", generate::comb(15, seed)});
    cases.push_back({"square 30", generate::square(30, seed, 0.25)});
  }
  for (const auto& c : cases) {
    const std::string what = std::string(c.name) + " (" + std::to_string(c.world.free_count()) + " cells)";
    const Engine e(c.world, small_discrete);
    for (std::size_t endgame : {0, 12}) {
      plan::ScaleOptions so;
      so.endgame_width = endgame;
      so.shorten = endgame == 0;
      const auto r = plan::scale_collect(e, e.start(), Limits{}, so);
      ASSERT_EQ(r.status, plan::Status::Found) << what << ": " << r.note;
      expect_collects(c.world, r.plan, what);
      EXPECT_GT(r.lower_bound, 1u) << what;
      EXPECT_LE(r.lower_bound, r.plan.size()) << what;
    }
  }
}

TEST(ScalePlanner, LimitsAndUnsupportedModels) {
  const World w = generate::vascular(80, 4);
  const Engine e(w, small_discrete);
  Limits few;
  few.max_nodes = 3;
  const auto r = plan::scale_collect(e, e.start(), few);
  EXPECT_EQ(r.status, plan::Status::LimitReached);
  EXPECT_FALSE(r.has_plan);
  EXPECT_NE(r.note.find("node limit"), std::string::npos) << r.note;
  EXPECT_EQ(r.stop_reason, StopReason::Nodes);  // said by the planner, not inferred by collect
  Limits tiny_memory;
  tiny_memory.max_memory_mb = 1;
  const auto m = plan::scale_collect(e, e.start(), tiny_memory);
  EXPECT_EQ(m.status, plan::Status::LimitReached);
  EXPECT_EQ(m.stop_reason, StopReason::Memory);
  const Engine maximal(w, Model{MoveKind::Maximal, ParticleSize::Small, false});
  EXPECT_EQ(plan::scale_collect(maximal, maximal.start(), Limits{}).status, plan::Status::LimitReached);
  const Engine large(w, Model{MoveKind::Discrete, ParticleSize::Large, false});
  EXPECT_EQ(plan::scale_collect(large, large.start(), Limits{}).status, plan::Status::LimitReached);
  EXPECT_EQ(plan::scale_collect(large, large.start(), Limits{}).stop_reason, StopReason::DiedOut);
  // A raised stop flag in scope: the planner says it was stopped from outside.
  const std::atomic<bool> stop{true};
  const Budget b(Limits{}, &stop);
  const Budget::Scope scope(b);
  EXPECT_EQ(plan::scale_collect(e, e.start(), Limits{}).stop_reason, StopReason::Stopped);
}

}  // namespace
}  // namespace tilt
