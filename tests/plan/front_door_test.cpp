// The collection and collectability questions through the library's front doors
// (tilt/plan/collect.hpp, tilt/analysis/decide.hpp), without the program: every algorithm
// against the paper BFS's optimum on random small worlds, the budget's stop flag, the
// request checks, and analyze's verdict against the same BFS.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <random>
#include <thread>

#include "checkers/plan_validator.hpp"
#include "support/test_support.hpp"
#include "tilt/analysis/decide.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/bfs.hpp"
#include "tilt/plan/collect.hpp"

namespace tilt {
namespace {

plan::CollectRequest quiet(plan::Algorithm a) {
  plan::CollectRequest q;
  q.algorithm = a;
  q.progress = false;
  return q;
}

// Calls f(round, world, model, truth) for 40 random small worlds (seeded) under both move
// kinds, with small particles, where the paper BFS decides within 200,000 nodes.
template <class F>
void for_each_decided_small_world(std::uint64_t seed, F f) {
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions ro;
  ro.max_width = 5;
  ro.max_height = 4;
  for (int round = 0; round < 40; ++round) {
    const World w = test::random_world(rng, ro);
    for (const MoveKind move : {MoveKind::Discrete, MoveKind::Maximal}) {
      const Model model{move, ParticleSize::Small, false};
      const Engine engine(w, model);
      const auto truth = plan::paper_bfs(engine, engine.start(), Limits{200000, 0, 0, 0});
      if (truth.status != plan::Status::LimitReached) f(round, w, model, truth);
    }
  }
}

// Differential: on random small worlds every algorithm's plan is valid, never shorter than
// the BFS optimum, carries a lower bound no larger than it, and exact/auto meet it.
TEST(CollectFrontDoor, EveryAlgorithmAgreesWithTheBfsOptimum) {
  int decided = 0;
  for_each_decided_small_world(
      20261217, [&](int round, const World& w, const Model& model, const plan::PlanResult& truth) {
        ++decided;
        for (auto a : {plan::Algorithm::Auto, plan::Algorithm::Exact, plan::Algorithm::Greedy, plan::Algorithm::Beam,
                       plan::Algorithm::CollectAb, plan::Algorithm::Bfs}) {
          if (a == plan::Algorithm::CollectAb && model.move == MoveKind::Maximal) continue;
          const auto r = plan::collect(w, model, quiet(a), Budget(Limits{0, 0, 20, 0}));
          SCOPED_TRACE(std::string(plan::to_string(a)) + " round " + std::to_string(round));
          if (truth.status == plan::Status::Infeasible) {
            EXPECT_FALSE(r.has_plan);
            continue;
          }
          const auto optimum = truth.plan.size();
          EXPECT_LE(r.lower_bound, optimum);
          if (!r.has_plan) continue;
          EXPECT_EQ(r.verified, std::optional<bool>(true));
          EXPECT_TRUE(checkers::validate(w, model, r.plan, Goal{}).ok);
          EXPECT_GE(r.plan.size(), optimum);
          if (r.optimal) {
            EXPECT_EQ(r.plan.size(), optimum);
          }
          if (a == plan::Algorithm::Exact || a == plan::Algorithm::Auto || a == plan::Algorithm::Bfs) {
            EXPECT_TRUE(r.optimal);
            EXPECT_EQ(r.plan.size(), optimum);
          }
          ASSERT_FALSE(r.upper_bounds.empty());
          EXPECT_EQ(r.upper_bounds.front().length, r.plan.size());
        }
      });
  EXPECT_GT(decided, 20);
}

// The theory before any search: when the particles (or, with sticky targets, a particle and
// every target) lie in different free-space components, collect answers infeasible at once
// ("components", no node expanded) — and the paper BFS agrees every time; it never fires on
// a world the BFS collects. All four models, sticky targets included.
TEST(CollectFrontDoor, SeparatedParticlesAreInfeasibleWithoutASearch) {
  std::mt19937_64 rng(20261224);
  test::RandomWorldOptions ro;
  ro.max_width = 5;
  ro.max_height = 4;
  ro.obstacle_density = 0.4;
  ro.particle_density = 0.4;
  int fired = 0, checked = 0;
  for (int round = 0; round < 300; ++round) {
    ro.target_density = round % 3 == 0 ? 0.15 : 0.0;
    const World w = test::random_world(rng, ro);
    for (const MoveKind move : {MoveKind::Discrete, MoveKind::Maximal})
      for (const ParticleSize size : {ParticleSize::Small, ParticleSize::Large}) {
        const Model model{move, size, size == ParticleSize::Large && !w.targets().empty()};
        const Engine engine(w, model);
        const auto truth = plan::paper_bfs(engine, engine.start(), Limits{200000, 0, 0, 0});
        if (truth.status == plan::Status::LimitReached) continue;
        ++checked;
        const auto r = plan::collect(w, model, quiet(plan::Algorithm::Auto), Budget(Limits{0, 0, 20, 0}));
        SCOPED_TRACE("round " + std::to_string(round) + " " + model_line(model) + "\n" + io::format_tilt(w));
        if (r.algorithm != "components") continue;
        ++fired;
        EXPECT_EQ(r.status, plan::Status::Infeasible);
        EXPECT_EQ(r.nodes_expanded, 0u);
        EXPECT_EQ(truth.status, plan::Status::Infeasible);
      }
  }
  EXPECT_GT(checked, 600);
  EXPECT_GT(fired, 50);
}

// A stop flag raised from another thread stops a long exact search quickly, with the best
// plan known and stop_reason "stopped".
TEST(CollectFrontDoor, TheStopFlagStopsALongSearch) {
  const World w = generate::generate("polyomino", 300, 2);
  std::atomic<bool> stop{false};
  std::thread raiser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    stop = true;
  });
  const Budget budget(Limits{}, &stop);
  const auto r = plan::collect(w, Model{}, quiet(plan::Algorithm::Exact), budget);
  raiser.join();
  // Without the flag this search runs for many minutes (docs/benchmarks.md: 300/2 is still
  // open at 300 s), so returning at all is the flag at work; the bound is loose because
  // shared machines are slow (the time to stop is measured in bench/, not here).
  EXPECT_LT(budget.elapsed(), 120.0);
  EXPECT_EQ(r.status, plan::Status::LimitReached);
  EXPECT_EQ(r.stop_reason, StopReason::Stopped);
  EXPECT_TRUE(r.has_plan);  // the greedy incumbent
  EXPECT_EQ(r.verified, std::optional<bool>(true));
  EXPECT_GT(r.lower_bound, 0u);
}

// The exact solver's table builds poll the stop flag. On a 400-cell polyomino the triple
// table alone takes many seconds (before they polled it, Ctrl-C took 12-23 s there), so a
// flag raised 1.5 s in lands in that build: the table is dropped unfinished (the strategy
// names no triples), and the call returns with the greedy plan, which is built before the
// long tables. The wall bound tests a limit, not speed: generous for a loaded machine.
TEST(CollectFrontDoor, TheStopFlagEndsATableBuild) {
  // 600 cells: the triple table takes seconds even on an idle machine (at 400 cells an idle
  // machine could finish it within the 1.5 s).
  const World w = generate::generate("polyomino", 600, 1);
  std::atomic<bool> stop{false};
  std::chrono::steady_clock::time_point raised;
  std::thread raiser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    raised = std::chrono::steady_clock::now();
    stop = true;
  });
  const Budget budget(Limits{}, &stop);
  const auto r = plan::collect(w, Model{}, quiet(plan::Algorithm::Exact), budget);
  const auto returned = std::chrono::steady_clock::now();
  raiser.join();
  EXPECT_LT(std::chrono::duration<double>(returned - raised).count(), 2.0);
  EXPECT_EQ(r.status, plan::Status::LimitReached);
  EXPECT_EQ(r.stop_reason, StopReason::Stopped);
  EXPECT_EQ(r.strategy.find("triples"), std::string::npos) << r.strategy;
  ASSERT_TRUE(r.has_plan);  // the greedy incumbent
  EXPECT_EQ(r.verified, std::optional<bool>(true));
  EXPECT_TRUE(checkers::validate(w, Model{}, r.plan, Goal{}).ok);
  EXPECT_GT(r.lower_bound, 0u);
}

TEST(CollectFrontDoor, RequestsThatDoNotFitTheModelAreRefused) {
  const World w = io::parse_tilt("#####\n#...#\n#...#\n#####\n", "room");
  const Model large{MoveKind::Discrete, ParticleSize::Large, true};
  EXPECT_THROW(plan::collect(w, large, quiet(plan::Algorithm::CollectAb), Budget()), InputError);
  EXPECT_THROW(plan::collect(w, large, quiet(plan::Algorithm::Sticky), Budget()), InputError);
  auto q = quiet(plan::Algorithm::Exact);
  q.strategy = "closest";
  EXPECT_THROW(plan::collect(w, Model{}, q, Budget()), InputError);
  EXPECT_EQ(plan::parse_algorithm("collect_ab"), plan::Algorithm::CollectAb);
  EXPECT_FALSE(plan::parse_algorithm("nope"));
}

TEST(CollectFrontDoor, BudgetStagesShareOneDeadline) {
  const Budget b(Limits{0, 0, 10, 0});
  const Limits half = b.stage(0.5);
  EXPECT_GT(half.max_seconds, 4.9);
  EXPECT_LE(half.max_seconds, 5.0);
  EXPECT_LE(b.stage(1.0, 2).max_seconds, 2.0);
  const Budget none;
  EXPECT_EQ(none.stage().max_seconds, 0.0);
  EXPECT_EQ(none.stage(1.0, 60).max_seconds, 60.0);
  // A Deadline made in a scope expires with the budget's stop flag.
  std::atomic<bool> stop{false};
  const Budget flagged(Limits{}, &stop);
  const Budget::Scope scope(flagged);
  const Deadline d(0);
  EXPECT_FALSE(d.expired());
  stop = true;
  EXPECT_TRUE(d.expired());
  EXPECT_EQ(flagged.reason_for(StopReason::Time), StopReason::Stopped);
}

// decide(): the verdict agrees with the BFS wherever both decide, and its default memory
// limit is in force.
TEST(AnalyzeFrontDoor, VerdictAgreesWithTheBfs) {
  int compared = 0;
  for_each_decided_small_world(17, [&](int round, const World& w, const Model& model, const plan::PlanResult& truth) {
    const auto d = analysis::decide(w, model, Budget(Limits{0, 0, 20, 0}));
    EXPECT_EQ(d.limits.max_memory_mb, default_memory_mb);
    if (d.analysis.verdict == analysis::Verdict::Unknown) return;
    ++compared;
    EXPECT_EQ(d.analysis.verdict == analysis::Verdict::Collectable, truth.status == plan::Status::Found) << round;
    if (truth.status == plan::Status::Found) {
      EXPECT_LE(d.lower_bound, truth.plan.size());
    }
    if (d.analysis.plan) {
      EXPECT_EQ(d.verified, std::optional<bool>(true));
    }
  });
  EXPECT_GT(compared, 20);
}

}  // namespace
}  // namespace tilt
