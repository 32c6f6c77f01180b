// reductions::Swarm (sparse stepping with identities) against the core engine: the set of
// occupied cells must equal Engine::apply's, and every particle's new cell must equal
// Engine::track's, on seeded random worlds (2D and 3D) and random plans.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "reductions/swarm.hpp"
#include "support/test_support.hpp"
#include "tilt/core/engine.hpp"

namespace tilt::reductions {
namespace {

TEST(Swarm, MatchesEngineApplyAndTrack) {
  const Model model{MoveKind::Maximal, ParticleSize::Large, false};
  for (int seed = 0; seed < 300; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    test::RandomWorldOptions o;
    o.max_width = 9;
    o.max_height = 9;
    o.max_layers = seed % 5 == 0 ? 3 : 1;
    o.particle_density = 0.2 + 0.6 * (seed % 7) / 6.0;
    const World world = test::random_world(rng, o);
    const Engine engine(world, model);
    const Swarm swarm(world);
    std::vector<std::int32_t> cells(world.particles().begin(), world.particles().end());
    Bitset config = world.initial();
    for (auto d : test::random_plan(rng, world, 40)) {
      const Bitset before = config;
      std::vector<std::int32_t> tracked;
      for (auto c : cells) tracked.push_back(engine.track(before, c, d));
      engine.apply(config, d);
      swarm.apply(cells, d);
      ASSERT_EQ(cells, tracked) << "seed " << seed << " command " << to_letter(d);
      Bitset mine(config.size());
      for (auto c : cells) mine.set(static_cast<std::size_t>(c));
      ASSERT_EQ(mine, config) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace tilt::reductions
