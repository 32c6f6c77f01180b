// Differential test: the fast engine against the independent reference simulator on
// seeded random worlds and plans, comparing the configuration after every command, in
// 2D and 3D, for all four models, with and without sticky targets.
#include <gtest/gtest.h>

#include <random>

#include "checkers/reference_simulator.hpp"
#include "support/test_support.hpp"
#include "tilt/core/engine.hpp"

namespace tilt {
namespace {

std::vector<Cell> cells_of(const World& w, const Bitset& b) {
  std::vector<Cell> out;
  b.for_each([&](std::size_t i) { out.push_back(w.cell(static_cast<std::int32_t>(i))); });
  std::sort(out.begin(), out.end());
  return out;
}

struct Case {
  int layers;
  double targets;
  double particles;
};

void run_differential(std::uint64_t seed, int worlds, const Case& c) {
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions opt;
  opt.max_width = 9;
  opt.max_height = 9;
  opt.max_layers = c.layers;
  opt.target_density = c.targets;
  opt.particle_density = c.particles;
  for (int k = 0; k < worlds; ++k) {
    opt.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.5)(rng);
    const World world = test::random_world(rng, opt);
    const Plan plan = test::random_plan(rng, world, 30);
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal}) {
      for (auto size : {ParticleSize::Small, ParticleSize::Large}) {
        const Model model{move, size, c.targets > 0};
        const Engine engine(world, model);
        checkers::ReferenceSimulator ref(world, model);
        std::size_t absorbed = 0;
        Bitset config = engine.start(&absorbed);
        ASSERT_EQ(cells_of(world, config), ref.occupied_cells()) << "seed " << seed << " world " << k;
        // Follow one particle's identity with track().
        const auto& init = world.particles();
        const std::size_t who = std::uniform_int_distribution<std::size_t>(0, init.size() - 1)(rng);
        std::int32_t tracked = ref.particles()[who].delivered ? no_cell : init[who];
        for (std::size_t step = 0; step < plan.size(); ++step) {
          if (tracked != no_cell) tracked = engine.track(config, tracked, plan[step]);
          absorbed += engine.apply(config, plan[step]);
          ref.apply(plan[step]);
          ASSERT_EQ(cells_of(world, config), ref.occupied_cells())
              << "seed " << seed << " world " << k << " model " << to_string(move) << "+" << to_string(size)
              << " step " << step << " plan " << to_string(plan);
          ASSERT_EQ(absorbed, ref.delivered()) << "seed " << seed << " world " << k;
          if (size == ParticleSize::Large) {
            const auto& p = ref.particles()[who];
            ASSERT_EQ(tracked, p.delivered ? no_cell : world.index(p.cell))
                << "seed " << seed << " world " << k << " step " << step;
          }
          ASSERT_EQ(engine.collected(config), ref.collected()) << "seed " << seed << " world " << k;
        }
      }
    }
  }
}

TEST(EngineDifferential, TwoDimensionalFull) { run_differential(1, 300, {1, 0.0, 1.0}); }
TEST(EngineDifferential, TwoDimensionalPartial) { run_differential(2, 300, {1, 0.0, 0.4}); }
TEST(EngineDifferential, TwoDimensionalStickyTargets) { run_differential(3, 300, {1, 0.1, 0.6}); }
TEST(EngineDifferential, ThreeDimensional) { run_differential(4, 200, {3, 0.0, 0.5}); }
TEST(EngineDifferential, ThreeDimensionalStickyTargets) { run_differential(5, 200, {3, 0.1, 0.6}); }

}  // namespace
}  // namespace tilt
