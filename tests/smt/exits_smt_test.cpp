// solve_bounded with exits, losses and sensitive cells (SPEC.md "Exits, sensitive cells,
// losses") against the constrained breadth-first search (analysis::constrained_collect,
// itself checked against a brute force over the reference simulator in
// tests/plan/exits_test.cpp): on tiny seeded random worlds, in the four models without
// sticky targets, with loss allowances none, one and all and sensitive cells avoided or
// ignored, Z3's first sat horizon is the search's optimum (and the plan passes the
// validator under the goal), unsat one below it; where the search proves that no plan
// exists, Z3 finds none within the horizon.
#include <gtest/gtest.h>

#include <random>

#include "checkers/plan_validator.hpp"
#include "support/test_support.hpp"
#include "tilt/analysis/constrained_search.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/smt/bounded_planner.hpp"

namespace {

using namespace tilt;
using tilt::smt::SmtOptions;
using tilt::smt::SmtStatus;

TEST(SmtExits, FirstSatHorizonIsTheConstrainedOptimum) {
  std::mt19937_64 rng(2127);
  test::RandomWorldOptions o;
  o.max_width = 4;
  o.max_height = 4;
  o.connected = true;
  o.exit_density = 0.15;
  int compared = 0, found = 0, none = 0, with_sensitive = 0;
  for (int i = 0; i < 320; ++i) {
    o.sensitive_density = i % 2 ? 0.2 : 0.0;
    o.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.35)(rng);
    o.particle_density = std::uniform_real_distribution<double>(0.2, 0.7)(rng);
    const World w = test::random_world(rng, o);
    if (w.exits().empty()) continue;
    if (!w.sensitive_cells().empty()) ++with_sensitive;
    const int variant = i % 4;  // loss allowance 0, 1, all; sensitive cells ignored in the last
    Goal goal;
    goal.allow_loss = variant == 1 ? 1 : variant == 2 ? any_loss : 0;
    goal.ignore_sensitive = variant == 3;
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal})
      for (auto size : {ParticleSize::Small, ParticleSize::Large}) {
        const Model m{move, size, false};
        const std::string where = "world " + std::to_string(i) + " " + std::string(to_string(move)) + "+" +
                                  std::string(to_string(size)) + " variant " + std::to_string(variant);
        const Engine engine(w, m);
        Limits limits;
        limits.max_nodes = 200'000;
        const auto c = analysis::constrained_collect(engine, goal, limits);
        if (c.status == analysis::ConstrainedResult::Status::LimitReached) continue;
        if (c.status == analysis::ConstrainedResult::Status::Found && c.plan.size() > 14) continue;  // keep Z3 quick
        SmtOptions so;
        so.model = m;
        so.goal = goal;
        so.max_horizon = c.status == analysis::ConstrainedResult::Status::Found ? static_cast<std::uint32_t>(c.plan.size()) : 8;
        const auto a = smt::solve_bounded(w, so);
        ++compared;
        if (c.status == analysis::ConstrainedResult::Status::Found) {
          ++found;
          ASSERT_EQ(a.status, SmtStatus::Found) << where << " optimum " << c.plan.size();
          ASSERT_EQ(a.plan.size(), c.plan.size()) << where;
          EXPECT_EQ(a.proven_none_up_to, static_cast<std::int64_t>(c.plan.size()) - 1) << where;
          const auto v = checkers::validate(w, m, a.plan, goal);
          ASSERT_TRUE(v.ok) << where << ": " << v.reason << " plan " << to_string(a.plan);
        } else {
          ++none;
          ASSERT_EQ(a.status, SmtStatus::NoneWithinHorizon) << where << " plan " << to_string(a.plan);
        }
      }
  }
  std::cout << "worlds x models compared: " << compared << " (plans " << found << ", none " << none
            << "); worlds with sensitive cells: " << with_sensitive << "\n";
  EXPECT_GE(compared, 400);
  EXPECT_GT(found, 150);
  EXPECT_GT(none, 80);
  EXPECT_GT(with_sensitive, 30);
}

TEST(SmtExits, RefusesWhatItDoesNotEncode) {
  // A row with a target and an exit: sticky targets with exits, and delivery with exits.
  std::vector<CellKind> k(4, CellKind::Free);
  k[0] = CellKind::Target;
  k[3] = CellKind::Exit;
  World w(4, 1, 1, k);
  SmtOptions so;
  so.model = Model{MoveKind::Discrete, ParticleSize::Large, true};
  EXPECT_THROW(smt::solve_bounded(w, so), InputError);
  so.model = Model{};
  so.goal.kind = GoalKind::Deliver;
  so.designated = 1;
  EXPECT_THROW(smt::solve_bounded(w, so), InputError);
}

}  // namespace
