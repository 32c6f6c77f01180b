// Z3 bounded-horizon reachability (tilt::smt::solve_bounded) beside explicit search
// (tilt::plan::exact_search) on the paper's maps (small particles, discrete moves) and on
// large-particle worlds. Two modes:
//   smt_bench [google-benchmark flags]   timed benchmarks, one per world and engine
//   smt_bench --report [--budget S]      the table of docs/benchmarks.md "## SMT": time per
//                                        horizon, the largest horizon proven (unsat at every
//                                        k up to it) within S seconds (default 60), and
//                                        explicit search on the same question
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "tilt/core/engine.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/exact_search.hpp"
#include "tilt/smt/bounded_planner.hpp"

namespace {

using namespace tilt;

std::optional<World> paper_map(const std::string& id) {
  const std::filesystem::path p = std::filesystem::path(TILT_SHARED_DIR) / "worlds/becker" / ("becker_map" + id + ".map");
  if (!std::filesystem::exists(p)) return std::nullopt;
  return io::read_world(p.string());
}

// An n x n room with seeded pillars (density 0.12) and m large particles on random cells;
// `target` puts a sticky target at the centre.
World large_world(int n, int m, std::uint64_t seed, bool target) {
  std::mt19937_64 rng(seed);
  std::vector<CellKind> kinds(static_cast<std::size_t>(n * n), CellKind::Free);
  const int centre = (n / 2) * n + n / 2;
  for (int i = 0; i < n * n; ++i)
    if (i != centre && rng() % 100 < 12) kinds[static_cast<std::size_t>(i)] = CellKind::Obstacle;
  if (target) kinds[static_cast<std::size_t>(centre)] = CellKind::Target;
  std::vector<std::int32_t> cells;
  for (int i = 0; i < n * n; ++i)
    if (kinds[static_cast<std::size_t>(i)] == CellKind::Free) cells.push_back(i);
  std::shuffle(cells.begin(), cells.end(), rng);
  cells.resize(static_cast<std::size_t>(std::min<int>(m, static_cast<int>(cells.size()))));
  std::sort(cells.begin(), cells.end());
  return World(n, n, 1, std::move(kinds), std::move(cells));
}

struct Case {
  std::string name;
  World world;
  Model model;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* id : {"01", "02", "18", "19", "20", "21", "14", "15", "16", "03", "04"})
    if (auto w = paper_map(id)) out.push_back({std::string("becker_map") + id, std::move(*w), Model{}});
  const Model dl{MoveKind::Discrete, ParticleSize::Large, true}, ml{MoveKind::Maximal, ParticleSize::Large, true};
  out.push_back({"room8_m6_discrete_large", large_world(8, 6, 1, false), dl});
  out.push_back({"room8_m6_maximal_large", large_world(8, 6, 1, false), ml});
  out.push_back({"room10_m12_discrete_large", large_world(10, 12, 2, false), dl});
  out.push_back({"room10_m12_maximal_large", large_world(10, 12, 2, false), ml});
  out.push_back({"room12_m20_maximal_large", large_world(12, 20, 3, false), ml});
  out.push_back({"room7_m8_discrete_sticky", large_world(7, 8, 4, true), dl});
  out.push_back({"room9_m12_maximal_sticky", large_world(9, 12, 5, true), ml});
  return out;
}

smt::SmtAnswer run_smt(const Case& c, std::uint32_t k, double seconds) {
  smt::SmtOptions o;
  o.model = c.model;
  o.goal.kind = GoalKind::Collect;
  o.max_horizon = k;
  o.max_seconds = seconds;
  return smt::solve_bounded(c.world, o);
}

plan::PlanResult run_exact(const Case& c, double seconds) {
  const Engine e(c.world, c.model);
  Limits l;
  l.max_seconds = seconds;
  l.max_memory_mb = 4096;
  return plan::exact_search(e, e.start(), l);
}

void report(double budget) {
  std::printf("| world | free cells | particles | model | Z3: result, horizon | Z3 s | Z3 proven none up to | Z3 s per horizon (k: s, last 6) | exact_search: status, length | exact s | nodes |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& c : cases()) {
    const auto a = run_smt(c, 400, budget);
    std::string per;
    const std::size_t from = a.horizons.size() > 6 ? a.horizons.size() - 6 : 0;
    for (std::size_t i = from; i < a.horizons.size(); ++i) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%u: %.2f%s", per.empty() ? "" : ", ", a.horizons[i].horizon, a.horizons[i].seconds,
                    a.horizons[i].answer == "unknown" ? "?" : "");
      per += buf;
    }
    const auto x = run_exact(c, budget);
    const char* xs = x.status == plan::Status::Found ? (x.optimal ? "optimal" : "found")
                     : x.status == plan::Status::Infeasible ? "infeasible" : "limit";
    std::string model = std::string(to_string(c.model.move)) + " " + std::string(to_string(c.model.size));
    if (Engine(c.world, c.model).sticky()) model += " sticky";
    std::printf("| %s | %d | %zu | %s | %s %s | %.2f | %lld | %s | %s %s | %.2f | %llu |\n", c.name.c_str(),
                c.world.free_count(), c.world.particles().size(), model.c_str(), std::string(smt::to_string(a.status)).c_str(),
                a.status == smt::SmtStatus::Found ? std::to_string(a.plan.size()).c_str() : "-", a.seconds,
                static_cast<long long>(a.proven_none_up_to), per.c_str(), xs,
                x.has_plan ? std::to_string(x.plan.size()).c_str() : "-", x.seconds,
                static_cast<unsigned long long>(x.nodes_expanded));
    std::fflush(stdout);
  }
}

void BM_Smt(benchmark::State& state, const Case* c) {
  std::uint32_t len = 0;
  for (auto _ : state) {
    const auto a = run_smt(*c, 200, 120);
    len = a.status == smt::SmtStatus::Found ? static_cast<std::uint32_t>(a.plan.size()) : 0;
    benchmark::DoNotOptimize(a.plan.data());
  }
  state.counters["length"] = len;
}

void BM_Exact(benchmark::State& state, const Case* c) {
  std::size_t len = 0;
  for (auto _ : state) {
    const auto r = run_exact(*c, 120);
    len = r.has_plan ? r.plan.size() : 0;
    benchmark::DoNotOptimize(r.plan.data());
  }
  state.counters["length"] = static_cast<double>(len);
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--report") == 0) {
      double budget = 60;
      for (int j = 1; j + 1 < argc; ++j)
        if (std::strcmp(argv[j], "--budget") == 0) budget = std::atof(argv[j + 1]);
      report(budget);
      return 0;
    }
  static const std::vector<Case> all = cases();
  for (const auto& c : all) {
    if (c.name == "becker_map03" || c.name == "becker_map04" || c.name == "becker_map16") continue;  // minutes each
    benchmark::RegisterBenchmark(("smt/" + c.name).c_str(), BM_Smt, &c)->Unit(benchmark::kMillisecond)->Iterations(1);
    benchmark::RegisterBenchmark(("exact/" + c.name).c_str(), BM_Exact, &c)->Unit(benchmark::kMillisecond)->Iterations(1);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
