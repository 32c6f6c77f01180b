// Tests for the bound checkers: the log-log fit on exact power laws, the diameter against
// known worlds, CollectAB and sticky measurements within the proven bounds (every plan
// validated), the sweep's summary logic, and the worst-case search's determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "checkers/bound_checkers.hpp"
#include "checkers/bound_stats.hpp"
#include "checkers/worst_search.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/generate/polyomino.hpp"
#include "tilt/generate/rng.hpp"

namespace {

namespace ck = tilt::checkers;
namespace gen = tilt::generate;

TEST(BoundStats, ExactPowerLaw) {
  std::vector<double> xs, ys;
  for (double x : {2.0, 5.0, 10.0, 40.0, 100.0}) xs.push_back(x), ys.push_back(3 * x * x);
  const auto f = ck::fit_log_log(xs, ys);
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.slope, 2.0, 1e-9);
  EXPECT_NEAR(std::exp(f.intercept), 3.0, 1e-9);
  EXPECT_NEAR(f.ci_low, 2.0, 1e-6);
  EXPECT_NEAR(f.ci_high, 2.0, 1e-6);
}

TEST(BoundStats, NoisyFitHasIntervalAroundTruth) {
  tilt::generate::Rng rng(12345);
  std::vector<double> xs, ys;
  for (int i = 1; i <= 20; ++i) {
    const double x = i * 10.0;
    xs.push_back(x);
    ys.push_back(std::pow(x, 1.5) * std::exp(0.3 * (rng.uniform() - 0.5)));  // fixed-seed noise
  }
  const auto f = ck::fit_log_log(xs, ys);
  EXPECT_LT(f.ci_low, 1.5);
  EXPECT_GT(f.ci_high, 1.5);
  EXPECT_LT(f.ci_high - f.ci_low, 0.5);
}

TEST(BoundStats, DegenerateInputsAndTQuantiles) {
  EXPECT_FALSE(ck::fit_log_log({1.0}, {1.0}).valid);
  EXPECT_FALSE(ck::fit_log_log({2.0, 2.0}, {1.0, 3.0}).valid);
  EXPECT_FALSE(ck::fit_log_log({0.0, -1.0}, {1.0, 3.0}).valid);
  EXPECT_NEAR(ck::student_t_975(1), 12.706, 1e-3);
  EXPECT_NEAR(ck::student_t_975(10), 2.228, 1e-3);
  EXPECT_NEAR(ck::student_t_975(60), 2.000, 2e-3);
  EXPECT_NEAR(ck::student_t_975(1000), 1.962, 2e-3);
}

TEST(Diameter, KnownWorlds) {
  EXPECT_EQ(ck::free_space_diameter(gen::square(7, 0, 0.0)), 12u);  // 2(n-1)
  const auto s = gen::spiral(15, 0);
  EXPECT_EQ(ck::free_space_diameter(s), static_cast<std::uint64_t>(s.free_count() - 1));  // a simple path
  EXPECT_EQ(ck::free_space_diameter(gen::square(1, 0, 0.0)), 0u);
}

TEST(MeasureCollectAb, WithinProvenBoundsOnRandomPolyominoes) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (int cells : {5, 17, 40}) {
      const auto w = gen::random_polyomino(cells, seed);
      for (auto s : tilt::plan::all_pair_strategies) {
        SCOPED_TRACE(testing::Message() << "cells " << cells << " seed " << seed << " strategy " << tilt::plan::to_string(s));
        const auto m = ck::measure_collect_ab(w, s, seed, {});
        ASSERT_EQ(m.status, tilt::plan::Status::Found) << m.reason;
        EXPECT_TRUE(m.valid) << m.reason;
        EXPECT_EQ(m.particles, cells);
        EXPECT_EQ(m.pairs >= 1, cells > 1);
        const double n = static_cast<double>(m.n);
        EXPECT_LE(static_cast<double>(m.max_pair_commands), n * n * n);
        EXPECT_LE(m.max_refined_ratio, 1.0);
        EXPECT_LE(static_cast<double>(m.commands), static_cast<double>(m.particles) * n * n * n);
        EXPECT_GE(m.max_pair_steps, m.max_pair_commands);
      }
    }
  }
}

TEST(MeasureSticky, WithinMTimesDAndValidated) {
  for (const std::string f : {"polyomino", "maze", "comb", "spiral", "rooms"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(testing::Message() << f << " seed " << seed);
      gen::FamilyOptions o;
      o.target = gen::TargetPlacement::Random;
      const auto w = gen::generate(f, f == "polyomino" ? 40 : 4, seed, o);
      const auto m = ck::measure_sticky(w, {});
      ASSERT_EQ(m.status, tilt::plan::Status::Found) << m.reason;
      EXPECT_TRUE(m.valid) << m.reason;
      EXPECT_LE(m.eccentricity, m.diameter);
      EXPECT_LE(m.commands, static_cast<std::uint64_t>(m.particles) * m.diameter);
      // the furthest particle needs at least its distance
      EXPECT_GE(m.commands, m.particles > 0 ? 1u : 0u);
    }
  }
}

TEST(CheckBounds, SmallSweepHoldsAndFits) {
  ck::SweepOptions o;
  o.quick = true;
  o.seeds = 1;
  o.families = {"polyomino", "spiral", "filled_square", "square"};
  const auto reports = ck::check_bounds(o);
  ASSERT_EQ(reports.size(), ck::checker_names().size());
  for (const auto& r : reports) {
    SCOPED_TRACE(r.name);
    EXPECT_TRUE(r.holds);
    EXPECT_GT(r.runs.size(), 2u);
    EXPECT_LE(r.max_ratio, 1.0);
    EXPECT_TRUE(r.fit.valid);
    for (const auto& run : r.runs) {
      EXPECT_TRUE(run.valid) << run.family << " " << run.size << ": " << run.note;
      EXPECT_TRUE(run.world_tilt.empty());
    }
  }
}

TEST(CheckBounds, SummaryFlagsAFailingRun) {
  ck::CheckerReport r;
  ck::BoundRun ok;
  ok.family = "a", ok.x = 10, ok.observed = 5, ok.bound = 10, ok.ratio = 0.5, ok.valid = ok.holds = true;
  ck::BoundRun bad = ok;
  bad.x = 20, bad.observed = 30, bad.bound = 20, bad.ratio = 1.5, bad.holds = false;
  r.runs = {ok, bad};
  ck::summarise(r);
  EXPECT_FALSE(r.holds);
  EXPECT_DOUBLE_EQ(r.max_ratio, 1.5);
  ASSERT_EQ(r.families.size(), 1u);
  EXPECT_NEAR(r.fit.slope, std::log(6.0) / std::log(2.0), 1e-9);
}

TEST(CheckBounds, RejectsUnknownNames) {
  ck::SweepOptions o;
  o.checkers = {"theorem9"};
  EXPECT_THROW(ck::check_bounds(o), std::invalid_argument);
  o.checkers = {};
  o.families = {"nope"};
  EXPECT_THROW(ck::check_bounds(o), std::invalid_argument);
}

TEST(WorstSearch, DeterministicConnectedAndNotWorseThanStart) {
  ck::WorstOptions o;
  o.width = 5, o.height = 4;
  o.iterations = 150;
  o.seed = 3;
  const auto a = ck::worst_search(o);
  const auto b = ck::worst_search(o);
  EXPECT_EQ(a.commands, b.commands);
  EXPECT_EQ(a.world.free_cells(), b.world.free_cells());
  EXPECT_TRUE(a.valid);
  EXPECT_EQ(a.world.width(), 5);
  EXPECT_EQ(a.world.height(), 4);
  ASSERT_FALSE(a.trace.empty());
  EXPECT_EQ(a.trace.back(), a.commands);
  EXPECT_GE(a.commands, a.trace.front());
  EXPECT_EQ(ck::worst_objective_value(a.world, o), a.commands);
  EXPECT_GT(a.evaluations, 50);
  std::cerr << "worst 5x4 collect_ab: " << a.commands << " commands, " << a.improvements << " improvements, F = " << a.free_cells << "\n";
}

TEST(WorstSearch, ExactObjectiveOnTinyBoxBelowCernyCubic) {
  ck::WorstOptions o;
  o.width = 3, o.height = 3;
  o.objective = ck::WorstObjective::Exact;
  o.iterations = 60;
  o.limits.max_nodes = 200000;
  const auto r = ck::worst_search(o);
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(r.optimal);
  const double f = static_cast<double>(r.free_cells);
  EXPECT_LE(static_cast<double>(r.commands), (f * f * f - f) / 6);  // Pin-Frankl upper bound on reset words
  EXPECT_GT(r.evaluations, 20);
  EXPECT_GE(r.commands, 2u);
  std::cerr << "worst 3x3 exact: " << r.commands << " commands, F = " << r.free_cells << "\n";
}

}  // namespace
