// Growth at scale (issue 22): the scale planner (tilt/plan/scale_planner.hpp) and the
// theory-first analysis over one family at growing sizes.
//   BM_ScaleVascular/<size>/<endgame>/<shorten>  scale_collect on generate::vascular(size, seed 1)
//   BM_GreedyVascular/<size>  plan::collect with --algorithm greedy (what `collect` runs at
//                             scale: the width-12 backward beam, its light post-optimisation
//                             and the front door's validator replay) on the same worlds
//   BM_AnalyzeVascular/<size> analysis::analyze (theory first) on the same worlds
//   BM_ScaleWorld/<k>         scale_collect (defaults, 60 s limit) on leafBW_8493, leafBWbig,
//                             maze512-1-0, bootybay (../shared/worlds; skipped when absent)
// Counters: cells (free), length, lower_bound, seconds (CPU seconds of the call; wall_seconds
// beside it), peak_mb (the process's
// peak resident set during the call: /proc/self/clear_refs is reset to the current set
// before it, VmHWM read after it, minus the resident set before — the call's own storage),
// validate_seconds (the replay, outside `seconds`), validated (1: by the independent
// checkers::validate, 0: by the engine — worlds above 20,000 cells, where the reference
// simulator's particle-by-particle replay takes minutes); a failure aborts the benchmark. After the runs the program prints
// the least-squares slope of log(seconds) and log(peak_mb) against log(cells) per family
// (the fitted exponent) and, with TILT_SCALE_PLOT=FILE.svg, draws the log-log figure.
// Commands and results: docs/benchmarks.md "Growth at scale".
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

#include "checkers/plan_validator.hpp"
#include "tilt/analysis/verdict.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/collect.hpp"
#include "tilt/plan/scale_planner.hpp"
#include "tilt/render/plot.hpp"

namespace {

using namespace tilt;

constexpr Model small_discrete{MoveKind::Discrete, ParticleSize::Small, false};
constexpr std::int32_t validate_cells = 20000;

// Resident-set figures of this process, in MiB (Linux /proc; 0 elsewhere).
double status_mb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::strtod(line.c_str() + std::strlen(key), nullptr) / 1024.0;
  return 0;
}
void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

struct Point {
  double cells, seconds, peak_mb;
};
std::map<std::string, std::vector<Point>>& points() {
  static std::map<std::string, std::vector<Point>> p;
  return p;
}

template <class Run>
void measure(benchmark::State& state, const std::string& family, const World& w, Run&& run) {
  for (auto _ : state) {
    const double before = status_mb("VmRSS:");
    reset_peak();
    const Deadline clock(0);
    const std::clock_t cpu0 = std::clock();
    const plan::PlanResult r = run();
    // CPU seconds of the call (the planners are single-threaded): on the shared machine the
    // wall clock mostly measures the other jobs.
    const double seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    state.counters["wall_seconds"] = clock.elapsed();
    const double peak = std::max(0.0, status_mb("VmHWM:") - before);
    state.counters["cells"] = w.free_count();
    state.counters["seconds"] = seconds;
    state.counters["peak_mb"] = peak;
    state.counters["length"] = r.has_plan ? static_cast<double>(r.plan.size()) : -1;
    state.counters["lower_bound"] = static_cast<double>(r.lower_bound);
    if (r.has_plan) {
      // The independent validator moves particle by particle (plan length x particles): on
      // the biggest worlds it takes far longer than the planner, so above validate_cells the
      // plan is replayed with the bitset engine instead (counter validated = 0).
      const Deadline v(0);
      const bool independent = w.free_count() <= validate_cells;
      bool ok;
      if (independent) {
        ok = checkers::validate(w, small_discrete, r.plan, Goal{}).ok;
      } else {
        const Engine e(w, small_discrete);
        Bitset c = e.start();
        e.apply(c, r.plan);
        ok = c.count() == 1;
      }
      if (!ok) {
        state.SkipWithError("plan fails validation");
        return;
      }
      state.counters["validated"] = independent;
      state.counters["validate_seconds"] = v.elapsed();
    }
    points()[family].push_back({static_cast<double>(w.free_count()), seconds, peak});
  }
}

// range(1): the endgame (0: merge and CollectAB steps only, the linear planner; 12: the
// default backward-beam endgame); range(2): post-optimisation on (1) or off (0).
void BM_ScaleVascular(benchmark::State& state) {
  const World w = generate::vascular(static_cast<int>(state.range(0)), 1);
  const Engine e(w, small_discrete);
  plan::ScaleOptions so;
  so.endgame_width = static_cast<std::size_t>(state.range(1));
  so.shorten = state.range(2) != 0;
  const std::string family = "scale_collect endgame " + std::to_string(state.range(1)) +
                             (so.shorten ? " shortened" : "");
  measure(state, family, w, [&] { return plan::scale_collect(e, e.start(), Limits{}, so); });
}
BENCHMARK(BM_ScaleVascular)
    ->ArgsProduct({{64, 128, 256, 512, 1024, 2048}, {0}, {0}})
    ->ArgsProduct({{64, 128, 256}, {12}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The fast planner as `tiltlab collect --algorithm greedy` runs it (sizes 64 .. 2048: about
// 900 to 10^6 free cells). The front door validates the plan itself (the reference
// simulator, compacting every 32 commands), inside `seconds`.
void BM_GreedyVascular(benchmark::State& state) {
  const World w = generate::vascular(static_cast<int>(state.range(0)), 1);
  plan::CollectRequest q;
  q.algorithm = plan::Algorithm::Greedy;
  q.progress = false;
  measure(state, "greedy (collect)", w, [&] {
    plan::CollectResult r = plan::collect(w, small_discrete, q, Budget{});
    if (!r.verified.value_or(false)) state.SkipWithError("collect returned no verified plan");
    return static_cast<plan::PlanResult>(std::move(r));
  });
}
BENCHMARK(BM_GreedyVascular)->RangeMultiplier(2)->Range(64, 2048)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_AnalyzeVascular(benchmark::State& state) {
  const World w = generate::vascular(static_cast<int>(state.range(0)), 1);
  measure(state, "analyze", w, [&] {
    const auto a = analysis::analyze(w, small_discrete, Limits{});
    plan::PlanResult r;
    r.note = std::string(analysis::to_string(a.reason));
    if (a.reason != analysis::Reason::DiscreteConnected) state.SkipWithError("Theorem 1 did not decide");
    return r;
  });
}
BENCHMARK(BM_AnalyzeVascular)->RangeMultiplier(2)->Range(64, 2048)->Unit(benchmark::kMillisecond)->Iterations(1);

const char* named_worlds[] = {"leaf/leafBW_8493.map", "leaf/leafBWbig.png", "movingai/maze512-1-0.map",
                              "movingai/bootybay.map"};

void BM_ScaleWorld(benchmark::State& state) {
  const std::string path = std::string(TILT_SHARED_DIR) + "/worlds/" + named_worlds[state.range(0)];
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("../shared/worlds not found");
    return;
  }
  io::ReadOptions o;
  o.largest_component = true;  // bootybay has several components
  const World w = io::read_world(path, o);
  state.SetLabel(named_worlds[state.range(0)]);
  const Engine e(w, small_discrete);
  Limits limits;
  limits.max_seconds = 60;  // the default planner; a limit bounds the beam endgame on 10^5-cell maps
  measure(state, "named", w, [&] { return plan::scale_collect(e, e.start(), limits); });
}
BENCHMARK(BM_ScaleWorld)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(1);

// Least-squares slope of log y against log x.
double slope(const std::vector<Point>& p, double Point::*y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (const auto& q : p) {
    if (q.*y <= 0) continue;
    const double lx = std::log(q.cells), ly = std::log(q.*y);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, n += 1;
  }
  return n < 2 ? 0 : (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (const auto& [family, p] : points()) {
    if (family == "named") continue;
    std::cout << "fit " << family << ": seconds ~ cells^" << slope(p, &Point::seconds) << ", peak_mb ~ cells^"
              << slope(p, &Point::peak_mb) << " (" << p.size() << " sizes)\n";
  }
  if (const char* out = std::getenv("TILT_SCALE_PLOT")) {
    render::Plot plot;
    plot.set_title("vascular family: time against free cells");
    plot.set_log_x(true);
    plot.set_log_y(true);
    plot.set_x_label("free cells");
    plot.set_y_label("CPU seconds");
    for (const auto& [family, p] : points()) {
      std::vector<double> xs, ys;
      for (const auto& q : p) xs.push_back(q.cells), ys.push_back(q.seconds);
      plot.add_series(family, xs, ys, family == "named" ? render::SeriesStyle::Scatter : render::SeriesStyle::LineMarkers);
    }
    plot.save(out);
  }
  return 0;
}
