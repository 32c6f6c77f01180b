// The reduction's exhaustive delivery search on gadget worlds of random 3-CNFs at clause
// ratio 4.3 (n = 3..8 variables, five seeds each, the generator of tests/reductions):
// reachable configurations (counter "configurations") and time. Results: docs/benchmarks.md
// and docs/reductions.md.
#include <benchmark/benchmark.h>

#include <random>

#include "reductions/sat_to_tilt.hpp"
#include "reductions/world_search.hpp"

namespace {

tilt::reductions::Cnf random_3cnf(int n, int m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  tilt::reductions::Cnf f;
  f.variables = n;
  for (int j = 0; j < m; ++j) {
    std::vector<int> c;
    for (int k = 0; k < 3; ++k) {
      const int v = 1 + static_cast<int>(rng() % static_cast<std::uint64_t>(n));
      c.push_back(rng() % 2 ? v : -v);
    }
    f.clauses.push_back(c);
  }
  return f;
}

void BM_GadgetSearch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto seed = static_cast<std::uint64_t>(state.range(1));
  const int m = (43 * n + 5) / 10;
  const auto r = tilt::reductions::reduce(random_3cnf(n, m, seed));
  tilt::reductions::DeliverySearch s;
  for (auto _ : state) {
    s = tilt::reductions::search_delivery(r.world);
    benchmark::DoNotOptimize(s.configurations);
  }
  state.counters["configurations"] = static_cast<double>(s.configurations);
  state.counters["delivered"] = s.status == tilt::reductions::DeliverySearch::Status::Delivered ? 1 : 0;
  state.counters["free_cells"] = r.world.free_count();
  state.counters["particles"] = static_cast<double>(r.world.particles().size());
}
BENCHMARK(BM_GadgetSearch)->ArgsProduct({{3, 4, 5, 6, 7, 8}, {1, 2, 3, 4, 5}})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
