// solve_bounded against an explicit breadth-first search written here (over Engine
// configurations, with identity tracking by Engine::track for deliver): on random small
// worlds, for every model (discrete/maximal x small/large, sticky and non-sticky targets)
// and every goal, Z3's first sat horizon equals BFS's optimum, "none within K" agrees
// with BFS finding nothing of length <= K, and every plan passes checkers::validate.
// Also the paper's maps 01, 02, 18 (optima 10, 9, 9) when ../shared is present.
#include "tilt/smt/bounded_planner.hpp"
#include "tilt/smt/cnf_solver.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <unordered_set>

#include "checkers/plan_validator.hpp"
#include "support/test_support.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/io/world_io.hpp"

namespace {

using namespace tilt;
using tilt::smt::SmtAnswer;
using tilt::smt::SmtOptions;
using tilt::smt::SmtStatus;

struct State {
  Bitset config;
  std::int32_t tracked;  // deliver: the designated particle's cell; -2 once delivered
  bool operator==(const State&) const = default;
};
struct StateHash {
  std::size_t operator()(const State& s) const { return s.config.hash() * 31 + static_cast<std::size_t>(s.tracked + 2); }
};

bool goal_holds(const World& w, const Engine& e, const Goal& g, const State& s) {
  switch (g.kind) {
    case GoalKind::Collect: {
      if (!e.collected(s.config)) return false;
      if (g.cell && !e.model().large()) return s.config.count() == 1 && s.config.test(static_cast<std::size_t>(*g.cell));
      return true;
    }
    case GoalKind::Deliver: return s.tracked == -2 || (s.tracked >= 0 && w.is_target(s.tracked));
    case GoalKind::Occupy: return s.config.test(static_cast<std::size_t>(*g.cell));
    case GoalKind::Reach: return s.config == *g.configuration;
  }
  return false;
}

// Optimal plan length <= k_max by BFS, or -1.
int bfs_optimum(const World& w, const Model& m, const Goal& g, std::optional<std::int32_t> designated, int k_max) {
  const Engine e(w, m);
  State s0{e.start(), -1};
  if (g.kind == GoalKind::Deliver) s0.tracked = (e.sticky() && w.is_target(*designated)) ? -2 : *designated;
  std::unordered_set<State, StateHash> seen{s0};
  std::vector<State> layer{s0};
  for (int k = 0; k <= k_max; ++k) {
    for (const auto& s : layer)
      if (goal_holds(w, e, g, s)) return k;
    if (k == k_max) break;
    std::vector<State> next;
    for (const auto& s : layer)
      for (auto d : w.directions()) {
        State t = s;
        if (t.tracked >= 0) {
          t.tracked = e.track(s.config, s.tracked, d);
          if (t.tracked == no_cell) t.tracked = -2;
        }
        e.apply(t.config, d);
        if (seen.insert(t).second) next.push_back(std::move(t));
      }
    layer = std::move(next);
  }
  return -1;
}

struct Variant {
  const char* name;
  Model model;
  bool targets;
};

const Variant variants[] = {
    {"discrete_small", {MoveKind::Discrete, ParticleSize::Small, false}, false},
    {"maximal_small", {MoveKind::Maximal, ParticleSize::Small, false}, false},
    {"discrete_large", {MoveKind::Discrete, ParticleSize::Large, false}, true},
    {"maximal_large", {MoveKind::Maximal, ParticleSize::Large, false}, true},
    {"discrete_large_sticky", {MoveKind::Discrete, ParticleSize::Large, true}, true},
    {"maximal_large_sticky", {MoveKind::Maximal, ParticleSize::Large, true}, true},
};

// Random instances of one variant and goal; returns counts of (found, none).
void run_sweep(const Variant& v, GoalKind kind, int instances, std::uint64_t seed_base, int max_side, int k_max) {
  int found = 0, none = 0, deep = 0;
  std::vector<int> histogram(static_cast<std::size_t>(k_max) + 1, 0);
  for (int it = 0; it < instances; ++it) {
    const std::uint64_t seed = seed_base + static_cast<std::uint64_t>(it) * 7919u + static_cast<std::uint64_t>(kind) * 104729u;
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions wo;
    wo.max_width = max_side;
    wo.max_height = max_side;
    wo.obstacle_density = 0.25;
    wo.particle_density = std::uniform_real_distribution<double>(0.1, kind == GoalKind::Reach ? 0.8 : 0.5)(rng);
    wo.target_density = (v.targets || kind == GoalKind::Deliver) ? 0.12 : 0.0;
    wo.connected = rng() % 2 == 0;
    World w = test::random_world(rng, wo);
    Goal g;
    g.kind = kind;
    std::optional<std::int32_t> designated;
    const auto& free = w.free_cells();
    auto pick = [&](const std::vector<std::int32_t>& xs) { return xs[std::uniform_int_distribution<std::size_t>(0, xs.size() - 1)(rng)]; };
    if (kind == GoalKind::Deliver) designated = pick(w.particles());
    if (kind == GoalKind::Collect && !v.model.large() && rng() % 3 == 0) g.cell = pick(free);
    if (kind == GoalKind::Occupy) {  // prefer a cell that is empty at the start
      std::vector<std::int32_t> empty;
      const Bitset start = Engine(w, v.model).start();
      for (auto i : free)
        if (!start.test(static_cast<std::size_t>(i))) empty.push_back(i);
      g.cell = pick(empty.empty() ? free : empty);
    }
    if (kind == GoalKind::Reach) {
      const Engine e(w, v.model);
      Bitset c = e.start();
      if (rng() % 4 == 0) {  // an arbitrary configuration, usually unreachable
        c.clear();
        for (auto i : free)
          if (rng() % 2) c.set(static_cast<std::size_t>(i));
      } else {
        e.apply(c, test::random_plan(rng, w, rng() % (static_cast<std::size_t>(k_max) + 2)));
      }
      g.configuration = c;
    }
    const int opt = bfs_optimum(w, v.model, g, designated, k_max);
    SmtOptions o;
    o.model = v.model;
    o.goal = g;
    o.designated = designated;
    o.max_horizon = static_cast<std::uint32_t>(k_max);
    o.prune_repeats = rng() % 2 == 0;
    const SmtAnswer a = smt::solve_bounded(w, o);
    const std::string where = std::string(v.name) + " goal " + std::string(to_string(kind)) + " seed " + std::to_string(seed);
    ASSERT_NE(a.status, SmtStatus::Unknown) << where;
    if (opt < 0) {
      ASSERT_EQ(a.status, SmtStatus::NoneWithinHorizon) << where << " plan " << to_string(a.plan);
      ASSERT_EQ(a.proven_none_up_to, k_max) << where;
      ++none;
    } else {
      ASSERT_EQ(a.status, SmtStatus::Found) << where << " bfs optimum " << opt;
      ASSERT_EQ(static_cast<int>(a.plan.size()), opt) << where << " plan " << to_string(a.plan);
      ASSERT_EQ(a.proven_none_up_to, opt - 1) << where;
      ASSERT_TRUE(a.engine_replay_ok) << where;
      World wv = w;
      if (designated) wv.set_designated(designated);
      const auto val = checkers::validate(wv, v.model, a.plan, g);
      ASSERT_TRUE(val.ok) << where << " plan " << to_string(a.plan) << ": " << val.reason;
      ++found;
      ++histogram[static_cast<std::size_t>(opt)];
      if (opt >= 2) ++deep;
    }
  }
  std::string h;
  for (int x : histogram) h += " " + std::to_string(x);
  std::printf("%s %s: none %d, optimum 0..%d:%s\n", v.name, std::string(to_string(kind)).c_str(), none, k_max, h.c_str());
  // Both outcomes must occur, or the sweep tests only one side.
  EXPECT_GT(found, instances / 20) << v.name << " " << to_string(kind);
  EXPECT_GT(deep, instances / 20) << v.name << " " << to_string(kind) << ": too few optima >= 2";
  if (kind != GoalKind::Collect || v.model.large()) EXPECT_GT(none, 0) << v.name << " " << to_string(kind);
}

class Sweep : public ::testing::TestWithParam<std::tuple<int, GoalKind>> {};

TEST_P(Sweep, MinimalHorizonEqualsBfsOptimum) {
  const auto& v = variants[std::get<0>(GetParam())];
  run_sweep(v, std::get<1>(GetParam()), 200, 1000, 5, 6);
}

INSTANTIATE_TEST_SUITE_P(AllModelsAllGoals, Sweep,
                         ::testing::Combine(::testing::Range(0, 6),
                                            ::testing::Values(GoalKind::Collect, GoalKind::Deliver,
                                                              GoalKind::Occupy, GoalKind::Reach)),
                         [](const auto& info) {
                           return std::string(variants[std::get<0>(info.param)].name) + "_" +
                                  std::string(to_string(std::get<1>(info.param)));
                         });

class LongSweep : public ::testing::TestWithParam<std::tuple<int, GoalKind>> {};

TEST_P(LongSweep, LargerWorldsAndHorizons) {
  const auto& v = variants[std::get<0>(GetParam())];
  run_sweep(v, std::get<1>(GetParam()), 300, 500000, 6, 9);
}

INSTANTIATE_TEST_SUITE_P(AllModelsAllGoals, LongSweep,
                         ::testing::Combine(::testing::Range(0, 6),
                                            ::testing::Values(GoalKind::Collect, GoalKind::Deliver,
                                                              GoalKind::Occupy, GoalKind::Reach)),
                         [](const auto& info) {
                           return std::string(variants[std::get<0>(info.param)].name) + "_" +
                                  std::string(to_string(std::get<1>(info.param)));
                         });

TEST(BoundedPlanner, PaperMapsGiveKnownOptima) {
  const std::pair<const char*, int> maps[] = {{"becker_map01.map", 10}, {"becker_map02.map", 9}, {"becker_map18.map", 9}};
  for (const auto& [name, optimum] : maps) {
    auto p = test::shared_path(std::string("worlds/becker/") + name);
    if (!p) GTEST_SKIP() << "shared becker maps absent";
    const World w = io::read_world(p->string());
    SmtOptions o;
    o.goal.kind = GoalKind::Collect;
    o.max_horizon = static_cast<std::uint32_t>(optimum);
    const SmtAnswer a = smt::solve_bounded(w, o);
    ASSERT_EQ(a.status, SmtStatus::Found) << name;
    EXPECT_EQ(static_cast<int>(a.plan.size()), optimum) << name;
    EXPECT_EQ(a.proven_none_up_to, optimum - 1) << name;
    EXPECT_TRUE(checkers::validate(w, o.model, a.plan, o.goal).ok) << name << " " << to_string(a.plan);
  }
}

TEST(BoundedPlanner, ProvesNoneWithinHorizonWhenBelowOptimum) {
  auto p = test::shared_path("worlds/becker/becker_map01.map");
  if (!p) GTEST_SKIP() << "shared becker maps absent";
  const World w = io::read_world(p->string());
  SmtOptions o;
  o.max_horizon = 9;
  const SmtAnswer a = smt::solve_bounded(w, o);
  EXPECT_EQ(a.status, SmtStatus::NoneWithinHorizon);
  EXPECT_EQ(a.proven_none_up_to, 9);
  EXPECT_EQ(a.horizons.size(), 10u);
  for (const auto& h : a.horizons) EXPECT_EQ(h.answer, "unsat");
}

TEST(BoundedPlanner, ThreeDimensionalWorlds) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions wo;
    wo.max_width = 3;
    wo.max_height = 3;
    wo.max_layers = 3;
    wo.particle_density = 0.5;
    World w = test::random_world(rng, wo);
    for (const auto& v : variants) {
      if (v.targets) continue;
      Goal g;
      g.kind = GoalKind::Occupy;
      g.cell = w.free_cells()[rng() % w.free_cells().size()];
      const int opt = bfs_optimum(w, v.model, g, std::nullopt, 5);
      SmtOptions o;
      o.model = v.model;
      o.goal = g;
      o.max_horizon = 5;
      const auto a = smt::solve_bounded(w, o);
      ASSERT_EQ(opt < 0 ? SmtStatus::NoneWithinHorizon : SmtStatus::Found, a.status) << v.name << " seed " << seed;
      if (opt >= 0) {
        ASSERT_EQ(static_cast<int>(a.plan.size()), opt) << v.name << " seed " << seed;
        ASSERT_TRUE(checkers::validate(w, v.model, a.plan, g).ok) << v.name << " seed " << seed;
      }
    }
  }
}

TEST(BoundedPlanner, TimeLimitGivesUnknown) {
  auto p = test::shared_path("worlds/becker/becker_map04.map");
  if (!p) GTEST_SKIP() << "shared becker maps absent";
  const World w = io::read_world(p->string());
  SmtOptions o;
  o.max_horizon = 60;
  o.max_seconds = 0.5;
  const auto a = smt::solve_bounded(w, o);
  EXPECT_EQ(a.status, SmtStatus::Unknown);
  EXPECT_LT(a.seconds, 5.0);
  EXPECT_FALSE(a.reason_unknown.empty());
}

TEST(BoundedPlanner, Smt2DumpHasTheQuery) {
  std::vector<CellKind> k(6, CellKind::Free);
  World w(3, 2, 1, k, {0, 5});
  SmtOptions o;
  o.want_smt2 = true;
  o.max_horizon = 4;
  const auto a = smt::solve_bounded(w, o);
  ASSERT_EQ(a.status, SmtStatus::Found);
  EXPECT_NE(a.smt2.find("(check-sat)"), std::string::npos);
  EXPECT_NE(a.smt2.find("(declare-const x0_u Bool)"), std::string::npos);
  // The dump re-checked from text: sat at the optimum, unsat one horizon below it.
  std::string err;
  EXPECT_EQ(smt::check_smt2(a.smt2, 0, &err), smt::CnfAnswer::Result::Sat) << err;
  o.max_horizon = static_cast<std::uint32_t>(a.plan.size()) - 1;
  const auto b = smt::solve_bounded(w, o);
  ASSERT_EQ(b.status, SmtStatus::NoneWithinHorizon);
  EXPECT_EQ(smt::check_smt2(b.smt2, 0, &err), smt::CnfAnswer::Result::Unsat) << err;
  EXPECT_EQ(smt::check_smt2("(assert (", 0, &err), smt::CnfAnswer::Result::Unknown);
  EXPECT_FALSE(err.empty());
}

TEST(BoundedPlanner, InconsistentGoalsThrow) {
  std::vector<CellKind> k(4, CellKind::Free);
  World w(2, 2, 1, k, {0});
  SmtOptions o;
  o.goal.kind = GoalKind::Deliver;  // no designated particle
  EXPECT_THROW(smt::solve_bounded(w, o), std::invalid_argument);
  o.goal.kind = GoalKind::Occupy;  // no cell
  EXPECT_THROW(smt::solve_bounded(w, o), std::invalid_argument);
}

}  // namespace
