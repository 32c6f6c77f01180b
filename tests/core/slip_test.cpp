// Slip trials (tilt/core/slip.hpp) against the fast engine where slip is deterministic:
// P = 0 is the plain model; under maximal moves P = 1 is one unit step per command, i.e.
// the discrete model. Plus determinism per seed and the Wilson interval's known values.
#include <gtest/gtest.h>

#include <random>

#include "support/test_support.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/slip.hpp"

namespace tilt {
namespace {

// The engine's answer for a plan: collected, initial particles lost, occupied cells.
struct Plain {
  bool collected;
  std::size_t lost, unique;
};

Plain plain(const World& w, const Model& m, const Plan& plan) {
  const Engine e(w, m);
  std::size_t lost = 0;
  Bitset c = e.start(nullptr, &lost);
  std::vector<std::uint32_t> count(static_cast<std::size_t>(w.grid_size()), 0);
  c.for_each([&](std::size_t i) { count[i] = 1; });
  for (auto d : plan) lost += e.apply_counted(c, count, d);
  return {e.collected(c), lost, c.count()};
}

TEST(Slip, DeterministicLimitsMatchTheEngine) {
  std::mt19937_64 rng(31);
  test::RandomWorldOptions o;
  o.max_width = 7;
  o.max_height = 7;
  o.exit_density = 0.06;
  o.target_density = 0.05;
  for (int k = 0; k < 300; ++k) {
    o.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.4)(rng);
    o.particle_density = std::uniform_real_distribution<double>(0.2, 1.0)(rng);
    const World w = test::random_world(rng, o);
    const Plan plan = test::random_plan(rng, w, 12);
    for (auto size : {ParticleSize::Small, ParticleSize::Large}) {
      for (auto move : {MoveKind::Discrete, MoveKind::Maximal}) {
        const Model m{move, size, true};
        const Plain want = plain(w, m, plan);
        const SlipStats s = slip_trials(w, m, plan, 0.0, 3, 7);
        ASSERT_EQ(s.collected, want.collected ? 3u : 0u) << "world " << k << " " << model_line(m);
        ASSERT_EQ(s.mean_lost, static_cast<double>(want.lost)) << "world " << k << " " << model_line(m);
        ASSERT_EQ(s.mean_unique, static_cast<double>(want.unique)) << "world " << k << " " << model_line(m);
      }
      // Maximal with P = 1: every particle stops after its first unit step — discrete moves.
      const Plain discrete = plain(w, Model{MoveKind::Discrete, size, true}, plan);
      const SlipStats one = slip_trials(w, Model{MoveKind::Maximal, size, true}, plan, 1.0, 2, 7);
      ASSERT_EQ(one.collected, discrete.collected ? 2u : 0u) << "world " << k;
      ASSERT_EQ(one.mean_lost, static_cast<double>(discrete.lost)) << "world " << k;
      ASSERT_EQ(one.mean_unique, static_cast<double>(discrete.unique)) << "world " << k;
      // Discrete with P = 1: nothing moves.
      const Plain still = plain(w, Model{MoveKind::Discrete, size, true}, Plan{});
      const SlipStats none = slip_trials(w, Model{MoveKind::Discrete, size, true}, plan, 1.0, 2, 7);
      ASSERT_EQ(none.mean_unique, static_cast<double>(still.unique)) << "world " << k;
      ASSERT_EQ(none.mean_lost, static_cast<double>(still.lost)) << "world " << k;
    }
  }
}

TEST(Slip, DeterministicPerSeedAndWilson) {
  std::mt19937_64 rng(5);
  test::RandomWorldOptions o;
  o.exit_density = 0.05;
  const World w = test::random_world(rng, o);
  const Plan plan = test::random_plan(rng, w, 20);
  const Model m{MoveKind::Maximal, ParticleSize::Small, false};
  const SlipStats a = slip_trials(w, m, plan, 0.3, 200, 11), b = slip_trials(w, m, plan, 0.3, 200, 11);
  EXPECT_EQ(a.collected, b.collected);
  EXPECT_EQ(a.mean_lost, b.mean_lost);
  EXPECT_EQ(a.mean_unique, b.mean_unique);
  EXPECT_LE(a.low, a.probability);
  EXPECT_GE(a.high, a.probability);
  const auto [lo, hi] = wilson_interval(5, 10);
  EXPECT_NEAR(lo, 0.2366, 1e-4);
  EXPECT_NEAR(hi, 0.7634, 1e-4);
  const auto [lo0, hi0] = wilson_interval(0, 20);
  EXPECT_EQ(lo0, 0.0);
  EXPECT_NEAR(hi0, 0.1611, 1e-4);
}

}  // namespace
}  // namespace tilt
