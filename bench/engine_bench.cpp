// Commands per second of the fast engine (tilt::Engine) against the reference simulator
// (checkers::ReferenceSimulator) on the paper's leaf world (../shared/worlds/leaf/
// leafBW_8493.map, 8,493 free cells; a generated 160 x 160 random world's largest component
// when absent), all four motion models, the same random command sequence for both.
// Small particles start on every free cell (the paper's setting); large particles on a
// fixed random 10 % of the free cells (a full world of large particles cannot move, and
// the reference simulator compares every pair of large particles in every unit step, so
// denser swarms make it far slower still). Each iteration replays the same 16-command
// random sequence from the start; items = commands (CPU time).
// Results and the exact command: docs/benchmarks.md, section "Engine".
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "checkers/reference_simulator.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/io/world_io.hpp"

namespace {

using namespace tilt;

constexpr std::size_t plan_length = 16;

World base_world() {
  const std::string leaf = std::string(TILT_SHARED_DIR) + "/worlds/leaf/leafBW_8493.map";
  if (std::filesystem::exists(leaf)) return io::read_world(leaf);
  std::mt19937_64 rng(2016);
  std::bernoulli_distribution blocked(0.38);
  const int w = 160, h = 160;
  std::vector<CellKind> kinds(static_cast<std::size_t>(w * h));
  for (auto& k : kinds) k = blocked(rng) ? CellKind::Obstacle : CellKind::Free;
  return io::keep_largest_component(World(w, h, 1, std::move(kinds)));
}

const World& world_for(ParticleSize size) {
  static const World small = base_world();
  static const World large = [] {
    World w = base_world();
    std::mt19937_64 rng(7);
    std::bernoulli_distribution keep(0.1);
    std::vector<std::int32_t> p;
    for (auto i : w.free_cells())
      if (keep(rng)) p.push_back(i);
    w.set_particles(std::move(p));
    return w;
  }();
  return size == ParticleSize::Small ? small : large;
}

const Plan& commands() {
  static const Plan plan = [] {
    std::mt19937_64 rng(42);
    std::uniform_int_distribution<int> letter(0, 3);
    Plan p;
    for (std::size_t k = 0; k < plan_length; ++k) p.push_back(all_directions[static_cast<std::size_t>(letter(rng))]);
    return p;
  }();
  return plan;
}

Model model_of(const benchmark::State& state) {
  return Model{state.range(0) ? MoveKind::Maximal : MoveKind::Discrete,
               state.range(1) ? ParticleSize::Large : ParticleSize::Small, false};
}

void label(benchmark::State& state, const World& w) {
  const Model m = model_of(state);
  state.SetLabel(std::string(to_string(m.move)) + "/" + std::string(to_string(m.size)) + " cells=" +
                 std::to_string(w.free_count()) + " particles=" + std::to_string(w.particles().size()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * plan_length));
}

void BM_Fast(benchmark::State& state) {
  const Model m = model_of(state);
  const World& w = world_for(m.size);
  const Engine engine(w, m);
  const Bitset start = engine.start();
  std::size_t occupied = 0;
  for (auto _ : state) {
    Bitset config = start;
    for (const auto d : commands()) engine.apply(config, d);
    occupied = config.count();
    benchmark::DoNotOptimize(config.words());
  }
  state.counters["final_occupied"] = static_cast<double>(occupied);
  label(state, w);
}

void BM_Reference(benchmark::State& state) {
  const Model m = model_of(state);
  const World& w = world_for(m.size);
  std::size_t occupied = 0;
  for (auto _ : state) {
    checkers::ReferenceSimulator sim(w, m);
    for (const auto d : commands()) sim.apply(d);
    occupied = sim.occupied_cells().size();
    benchmark::DoNotOptimize(occupied);
  }
  state.counters["final_occupied"] = static_cast<double>(occupied);
  label(state, w);
}

// Args: {maximal?, large?}
BENCHMARK(BM_Fast)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Reference)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
