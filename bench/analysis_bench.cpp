// Pair-graph and verdict benchmarks on the shared real worlds (docs/benchmarks.md,
// "## Analysis"): the leaf (8,493 cells, 36 M pairs) under both move kinds, and maze512-1-0
// (131,071 cells, 8.6 G pairs), where the memory limit stops the pair graph before it
// allocates. Peak memory is measured around one benchmark with /usr/bin/time -v (see the
// exact commands in docs/benchmarks.md). Skips (with a message) when ../shared is absent.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "tilt/analysis/pair_graph.hpp"
#include "tilt/analysis/verdict.hpp"
#include "tilt/io/world_io.hpp"

namespace {

std::optional<tilt::World> shared_world(const std::string& rel) {
  const std::filesystem::path p = std::filesystem::path(TILT_SHARED_DIR) / rel;
  if (!std::filesystem::exists(p)) return std::nullopt;
  return tilt::io::read_world(p.string());
}

void pair_graph(benchmark::State& state, const std::string& rel, tilt::MoveKind move, std::uint64_t memory_mb) {
  const auto world = shared_world(rel);
  if (!world) {
    state.SkipWithError(("missing ../shared/" + rel).c_str());
    return;
  }
  tilt::Limits limits;
  limits.max_memory_mb = memory_mb;
  bool built = false;
  std::uint64_t pairs = 0, bytes = 0, mergeable = 0;
  std::int32_t max_d = 0;
  for (auto _ : state) {
    auto g = tilt::analysis::build_pair_graph(*world, move, limits);
    built = g.has_value();
    if (g) {
      pairs = g->pairs();
      bytes = g->memory_bytes();
      mergeable = g->mergeable_pairs();
      max_d = g->max_distance();
    }
    benchmark::DoNotOptimize(g);
  }
  state.counters["cells"] = world->free_count();
  state.counters["built"] = built;
  state.counters["pairs"] = static_cast<double>(pairs);
  state.counters["mergeable"] = static_cast<double>(mergeable);
  state.counters["table_MiB"] = static_cast<double>(bytes) / (1 << 20);
  state.counters["needed_MiB"] = static_cast<double>(tilt::analysis::PairGraph::table_bytes(world->free_count())) / (1 << 20);
  state.counters["max_distance"] = max_d;
}

void analyze(benchmark::State& state, const std::string& rel, tilt::MoveKind move) {
  const auto world = shared_world(rel);
  if (!world) {
    state.SkipWithError(("missing ../shared/" + rel).c_str());
    return;
  }
  tilt::Limits limits;
  limits.max_memory_mb = 2048;  // the `tiltlab analyze` default
  tilt::analysis::Analysis a;
  for (auto _ : state) {
    a = tilt::analysis::analyze(*world, tilt::Model{move, tilt::ParticleSize::Small, false}, limits);
    benchmark::DoNotOptimize(a);
  }
  state.SetLabel(std::string(tilt::analysis::to_string(a.verdict)) + "/" + std::string(tilt::analysis::to_string(a.reason)));
}

const char* leaf = "worlds/leaf/leafBW_8493.map";
const char* maze512 = "worlds/movingai/maze512-1-0.map";

}  // namespace

BENCHMARK_CAPTURE(pair_graph, leaf_maximal, leaf, tilt::MoveKind::Maximal, 0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(pair_graph, leaf_discrete, leaf, tilt::MoveKind::Discrete, 0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(pair_graph, maze512_maximal_2048MiB, maze512, tilt::MoveKind::Maximal, 2048)
    ->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(analyze, leaf_maximal, leaf, tilt::MoveKind::Maximal)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(analyze, leaf_discrete, leaf, tilt::MoveKind::Discrete)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(analyze, maze512_discrete, maze512, tilt::MoveKind::Discrete)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(analyze, maze512_maximal, maze512, tilt::MoveKind::Maximal)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
