// The exact `collect` with exits against without, on the paper's maps (issue 21).
//   BM_CollectExact/<map>/<exits>   plan::collect(algorithm exact) on becker map <map> whose
//                                   two chosen cells are exits (exits = 1) or plain empty
//                                   free cells (exits = 0); the particles are the same:
//                                   every other free cell. With exits the front door runs
//                                   the breadth-first search under the constraints (no
//                                   loss allowed); without, the exact solver.
// The two cells: the first and the last dead end (a free cell with one free neighbour) in
// grid order, else the first and last free cells. Each run is one iteration (the searches
// are deterministic). Limits: TILT_EXACT_SECONDS (default 120), TILT_EXACT_MEMORY_MB
// (default 4096). Results and the commands: docs/benchmarks.md "Exits".
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "tilt/io/world_io.hpp"
#include "tilt/plan/collect.hpp"

namespace {

using namespace tilt;

double env_or(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}

std::optional<World> map_with_exits(int id, bool exits) {
  char name[128];
  std::snprintf(name, sizeof name, "%s/worlds/becker/becker_map%02d.map", TILT_SHARED_DIR, id);
  if (!std::filesystem::exists(name)) return std::nullopt;
  const World w = io::read_world(name);
  std::vector<std::int32_t> dead;
  for (auto c : w.free_cells()) {
    int free = 0;
    for (auto d : w.directions()) free += w.neighbour(c, d) != no_cell ? 1 : 0;
    if (free == 1) dead.push_back(c);
  }
  const std::vector<std::int32_t>& from = dead.size() >= 2 ? dead : w.free_cells();
  const std::int32_t a = from.front(), b = from.back();
  std::vector<CellKind> kinds(static_cast<std::size_t>(w.grid_size()));
  for (std::int32_t i = 0; i < w.grid_size(); ++i) kinds[static_cast<std::size_t>(i)] = w.kind(i);
  if (exits) kinds[static_cast<std::size_t>(a)] = kinds[static_cast<std::size_t>(b)] = CellKind::Exit;
  std::vector<std::int32_t> particles;
  for (auto c : w.free_cells())
    if (c != a && c != b) particles.push_back(c);
  return World(w.width(), w.height(), 1, std::move(kinds), std::move(particles));
}

void BM_CollectExact(benchmark::State& state) {
  const int id = static_cast<int>(state.range(0));
  const bool exits = state.range(1) != 0;
  const auto w = map_with_exits(id, exits);
  if (!w) {
    state.SkipWithError("../shared/worlds/becker absent");
    return;
  }
  Limits lim;
  lim.max_seconds = env_or("TILT_EXACT_SECONDS", 120);
  lim.max_memory_mb = static_cast<std::uint64_t>(env_or("TILT_EXACT_MEMORY_MB", 4096));
  plan::CollectRequest q;
  q.algorithm = plan::Algorithm::Exact;
  q.progress = false;
  q.threads = 1;
  plan::CollectResult r;
  for (auto _ : state) r = plan::collect(*w, Model{}, q, Budget(lim));
  state.counters["cells"] = w->free_count();
  state.counters["length"] = r.has_plan ? static_cast<double>(r.plan.size()) : -1;
  state.counters["optimal"] = r.optimal ? 1 : 0;
  state.counters["nodes"] = static_cast<double>(r.nodes_expanded);
  state.counters["peak_mb"] = static_cast<double>(r.peak_memory_mb);
  state.counters["seconds"] = r.seconds;
  state.SetLabel(std::string(plan::to_string(r.status)) + " " + r.strategy);
}

void maps(benchmark::internal::Benchmark* b) {
  for (int id : {1, 2, 18, 19, 20, 21})
    for (int e : {0, 1}) b->Args({id, e});
}

BENCHMARK(BM_CollectExact)->Apply(maps)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
