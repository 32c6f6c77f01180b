// The core's one lone-particle move and one configuration BFS, each against a simple oracle.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

#include "support/test_support.hpp"
#include "tilt/core/config_bfs.hpp"
#include "tilt/core/engine.hpp"

namespace tilt {
namespace {

const Model all_models[] = {{MoveKind::Discrete, ParticleSize::Small, false},
                            {MoveKind::Maximal, ParticleSize::Small, false},
                            {MoveKind::Discrete, ParticleSize::Large, false},
                            {MoveKind::Maximal, ParticleSize::Large, false}};

// A lone particle moves as the engine moves a configuration of one particle (the engine
// is checked against the reference simulator in engine_differential_test.cpp), and the
// engine's table-backed lone_move agrees with the free function.
TEST(LoneMove, AgreesWithTheEngineOnOneParticle) {
  std::mt19937_64 rng(11);
  test::RandomWorldOptions opt;
  opt.max_layers = 3;
  for (int k = 0; k < 200; ++k) {
    const World world = test::random_world(rng, opt);
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal}) {
      const Engine engine(world, Model{move, ParticleSize::Small, false});
      for (auto c : world.free_cells())
        for (auto d : world.directions()) {
          Bitset one(static_cast<std::size_t>(world.grid_size()));
          one.set(static_cast<std::size_t>(c));
          engine.apply(one, d);
          const std::int32_t want = static_cast<std::int32_t>(one.first());
          ASSERT_EQ(lone_move(world, move, c, d), want) << "world " << k << " cell " << c;
          ASSERT_EQ(engine.lone_move(c, d), want) << "world " << k << " cell " << c;
        }
    }
  }
}

// Every configuration reachable from the start is stored once, taken at its breadth-first
// depth (from a map-based BFS), and its path replays to it with that many commands.
TEST(ConfigBfs, MatchesAMapBasedBfs) {
  std::mt19937_64 rng(12);
  test::RandomWorldOptions opt;
  opt.max_width = 5;
  opt.max_height = 5;
  for (int k = 0; k < 60; ++k) {
    opt.particle_density = std::uniform_real_distribution<double>(0.2, 1.0)(rng);
    const World world = test::random_world(rng, opt);
    for (const Model& model : all_models) {
      const Engine engine(world, model);
      const Bitset start = engine.start();
      std::map<std::vector<std::uint64_t>, std::uint32_t> depth;  // the oracle
      std::vector<Bitset> queue = {start};
      depth[{start.words(), start.words() + start.word_count()}] = 0;
      for (std::size_t h = 0; h < queue.size(); ++h)
        for (auto d : world.directions()) {
          Bitset next = queue[h];
          engine.apply(next, d);
          std::vector<std::uint64_t> key(next.words(), next.words() + next.word_count());
          if (depth.emplace(key, depth[{queue[h].words(), queue[h].words() + queue[h].word_count()}] + 1).second)
            queue.push_back(next);
        }
      ConfigBfs bfs(engine, start);
      while (!bfs.exhausted()) {
        const std::uint32_t g = bfs.take();
        const Bitset& cur = bfs.current();
        ASSERT_EQ(g, (depth[{cur.words(), cur.words() + cur.word_count()}])) << "world " << k;
        Bitset replay = start;
        const Plan p = bfs.path(bfs.current_id());
        ASSERT_EQ(p.size(), g);
        engine.apply(replay, p);
        ASSERT_EQ(replay, cur) << "world " << k;
        for (auto d : world.directions()) {
          bfs.move(d);
          const bool known = bfs.known();
          ASSERT_EQ(bfs.keep().second, !known);
        }
      }
      ASSERT_EQ(bfs.size(), depth.size()) << "world " << k << " model " << to_string(model.move);
    }
  }
}

}  // namespace
}  // namespace tilt
