// Differential test: the fast engine against the independent reference simulator on
// seeded random worlds and plans, comparing the configuration after every command, in
// 2D and 3D, for all four models, with and without sticky targets, exits (losses counted
// by initial particle) and sensitive cells.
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
  double exits = 0.0;
  double sensitive = 0.0;
};

void run_differential(std::uint64_t seed, int worlds, const Case& c) {
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions opt;
  opt.max_width = 9;
  opt.max_height = 9;
  opt.max_layers = c.layers;
  opt.target_density = c.targets;
  opt.particle_density = c.particles;
  opt.exit_density = c.exits;
  opt.sensitive_density = c.sensitive;
  for (int k = 0; k < worlds; ++k) {
    opt.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.5)(rng);
    const World world = test::random_world(rng, opt);
    const Plan plan = test::random_plan(rng, world, 30);
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal}) {
      for (auto size : {ParticleSize::Small, ParticleSize::Large}) {
        const Model model{move, size, c.targets > 0};
        const Engine engine(world, model);
        checkers::ReferenceSimulator ref(world, model);
        std::size_t absorbed = 0, lost_cells = 0;
        Bitset config = engine.start(&absorbed, &lost_cells);
        ASSERT_EQ(cells_of(world, config), ref.occupied_cells()) << "seed " << seed << " world " << k;
        ASSERT_EQ(lost_cells, ref.lost()) << "seed " << seed << " world " << k;
        // apply_counted keeps how many initial particles each cell holds.
        Bitset counted = config;
        std::vector<std::uint32_t> count(static_cast<std::size_t>(world.grid_size()), 0);
        counted.for_each([&](std::size_t i) { count[i] = 1; });
        std::size_t lost = lost_cells, counted_delivered = absorbed;
        // Follow one particle's identity with track().
        const auto& init = world.particles();
        const std::size_t who = std::uniform_int_distribution<std::size_t>(0, init.size() - 1)(rng);
        std::int32_t tracked = ref.particles()[who].active() ? init[who] : no_cell;
        for (std::size_t step = 0; step < plan.size(); ++step) {
          if (tracked != no_cell) tracked = engine.track(config, tracked, plan[step]);
          absorbed += engine.apply(config, plan[step], &lost_cells);
          lost += engine.apply_counted(counted, count, plan[step], &counted_delivered);
          ref.apply(plan[step]);
          ASSERT_EQ(cells_of(world, config), ref.occupied_cells())
              << "seed " << seed << " world " << k << " model " << to_string(move) << "+" << to_string(size)
              << " step " << step << " plan " << to_string(plan);
          ASSERT_EQ(absorbed, ref.delivered()) << "seed " << seed << " world " << k;
          ASSERT_EQ(counted, config) << "seed " << seed << " world " << k << " step " << step;
          ASSERT_EQ(counted_delivered, absorbed) << "seed " << seed << " world " << k;
          ASSERT_EQ(lost, ref.lost()) << "seed " << seed << " world " << k << " step " << step;
          if (size == ParticleSize::Large) {
            ASSERT_EQ(lost_cells, ref.lost()) << "seed " << seed << " world " << k;
          }
          // Every initial particle is somewhere, delivered or lost.
          std::size_t held = 0;
          counted.for_each([&](std::size_t i) { held += count[i]; });
          ASSERT_EQ(held + lost + counted_delivered, init.size()) << "seed " << seed << " world " << k;
          const auto& p = ref.particles()[who];
          ASSERT_EQ(tracked, p.active() ? world.index(p.cell) : no_cell)
                << "seed " << seed << " world " << k << " step " << step;
          Bitset resting = config;
          resting &= world.sensitive_mask();
          const auto ref_cells = ref.occupied_cells();
          ASSERT_EQ(resting.any(), std::any_of(ref_cells.begin(), ref_cells.end(), [&](const Cell& r) {
                      return world.kind(world.index(r)) == CellKind::Sensitive;
                    })) << "seed " << seed << " world " << k;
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
// Exits and sensitive cells: 1,300 worlds x 4 models.
TEST(EngineDifferential, TwoDimensionalExits) { run_differential(6, 300, {1, 0.0, 1.0, 0.06, 0.0}); }
TEST(EngineDifferential, TwoDimensionalExitsSensitive) { run_differential(7, 300, {1, 0.0, 0.5, 0.08, 0.1}); }
TEST(EngineDifferential, TwoDimensionalExitsStickyTargets) { run_differential(8, 300, {1, 0.1, 0.7, 0.06, 0.05}); }
TEST(EngineDifferential, ThreeDimensionalExits) { run_differential(9, 200, {3, 0.0, 0.6, 0.05, 0.1}); }
TEST(EngineDifferential, ThreeDimensionalExitsStickyTargets) { run_differential(10, 200, {3, 0.1, 0.6, 0.05, 0.05}); }

// tilt::lone_move in worlds with exits: the cell a lone small particle reaches, or the exit
// it is lost on — never a cell past an exit — for both move kinds, 2D and 3D; where the
// particle survives it equals Engine::track, and Engine::lone_move gives the same cell.
TEST(LoneMove, StopsAtExitsAsTheEngineDoes) {
  int lost = 0, kept = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    tilt::test::RandomWorldOptions o;
    o.max_layers = seed % 4 == 0 ? 3 : 1;
    o.exit_density = 0.1;
    const World w = tilt::test::random_world(rng, o);
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal}) {
      const Engine e(w, Model{move, ParticleSize::Small, true});
      const Bitset none(static_cast<std::size_t>(w.grid_size()));
      for (auto c : w.free_cells()) {
        if (w.is_exit(c)) continue;
        for (auto d : w.directions()) {
          const auto to = lone_move(w, move, c, d);
          ASSERT_EQ(e.lone_move(c, d), to) << "seed " << seed;
          const auto t = e.track(none, c, d);
          if (t == no_cell) {
            ASSERT_TRUE(w.is_exit(to)) << "seed " << seed;
            ++lost;
          } else {
            ASSERT_EQ(t, to) << "seed " << seed;
            ++kept;
          }
        }
      }
    }
  }
  EXPECT_GT(lost, 100);
  EXPECT_GT(kept, 1000);
}

}  // namespace
}  // namespace tilt
