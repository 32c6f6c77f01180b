// Heuristic collection planners on real worlds (../shared/worlds; skipped when absent).
//   BM_LeafCollectAb/<k>   Alg. 2 CollectAB on the 8,493-cell leaf, strategy k in the paper's
//                          order (closest, furthest, connect_to_first, random, first_to_last)
//   BM_LeafGreedy/<w>      the fast heuristic (backward beam of width w, post-optimised;
//                          w = 0: exactly as `collect --algorithm greedy`, in every BM_ below)
//   BM_LeafBeam/<w>        the thorough heuristic (same code, wider beam)
//   BM_LeafEppstein/<r>    pair-graph greedy (0 Eppstein, 1 rate rule), pair graph included
//   BM_Becker/<map>/<w>    width-w backward beam on the paper's 21 maps; counters optimum
//                          (paper's table, else exact_search within TILT_HEUR_EXACT_SECONDS,
//                          default 60) and ratio = length / optimum
//   BM_MovingAi/<k>/<w>    the Moving AI maps, largest free component (label says so)
//   BM_LimitOverrun/<k>/<ms>  how far past --max-seconds a limited run returns, on a generated
//                          512 x 512 world (~210,000 free cells, 4,096 words per set):
//                          k = 0 beam_collect width 3,000 (stopped inside a depth), 1 shorten_plan
//                          of the width-12 plan (stopped inside its passes), 2 beam_collect_shortened
//                          width 3,000 (skips the wide beam, post-optimises the width-12 plan);
//                          counters overrun_ms = seconds - limit (until the call returned),
//                          stamped_overrun_ms (the result's seconds, before the buffers are
//                          freed), length (-1: no plan)
// Every plan is replayed by checkers::validate; a failure aborts the benchmark with an
// error. Counters: length, seconds, cpu (process CPU seconds of the run), peak_mb,
// validate_seconds (the validator's replay, outside `seconds`).
// Results and the exact commands: docs/benchmarks.md "Heuristics".
#include <benchmark/benchmark.h>

#include <ctime>
#include <filesystem>
#include <map>
#include <string>

#include "checkers/plan_validator.hpp"
#include "tilt/analysis/pair_graph.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/beam.hpp"
#include "tilt/plan/collect_ab.hpp"
#include "tilt/plan/exact_search.hpp"
#include "tilt/plan/free_space.hpp"
#include "tilt/plan/greedy.hpp"
#include "tilt/plan/plan_shortening.hpp"

namespace {

using namespace tilt;

const std::map<int, int> paper_optimum = {{1, 10},  {2, 9},   {3, 18},  {5, 15},  {6, 16},  {7, 17},
                                          {8, 17},  {9, 18},  {10, 19}, {14, 14}, {15, 15}, {16, 15},
                                          {17, 16}, {18, 9},  {19, 11}, {20, 12}, {21, 11}};

const char* movingai[] = {"AR0082SR",      "Boston_0_256", "arena",           "bootybay",
                          "den312d",       "empty-8-8",    "lak110d",         "maze-32-32-2",
                          "maze512-1-0",   "random-32-32-10", "random-8-8-20", "room-32-32-4",
                          "warehouse-10-20-10-2-1"};

std::string shared(const std::string& rel) { return std::string(TILT_SHARED_DIR) + "/" + rel; }

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::optional<World> load(const std::string& rel, bool largest = false) {
  const auto path = shared(rel);
  if (!std::filesystem::exists(path)) return std::nullopt;
  io::ReadOptions o;
  o.largest_component = largest;
  return io::read_world(path, o);
}

bool record(benchmark::State& state, const World& w, const Model& m, const plan::PlanResult& r, double cpu) {
  state.counters["cells"] = w.free_count();
  state.counters["length"] = r.has_plan ? static_cast<double>(r.plan.size()) : -1;
  state.counters["seconds"] = r.seconds;
  state.counters["cpu"] = cpu;
  state.counters["peak_mb"] = static_cast<double>(r.peak_memory_mb);
  state.counters["nodes"] = static_cast<double>(r.nodes_expanded);
  const Deadline clock(0);
  if (r.has_plan && !checkers::validate(w, m, r.plan, Goal{}).ok) {
    state.SkipWithError("plan fails validation");
    return false;
  }
  state.counters["validate_seconds"] = clock.elapsed();  // the independent replay, not in `seconds`
  return true;
}

// Width argument 0: the fast heuristic's defaults (greedy_width, light post-optimisation),
// as `tiltlab collect --algorithm greedy` runs it.
plan::BeamOptions beam_options(const World& w, std::int64_t width) {
  plan::BeamOptions o;
  if (width == 0) {
    o.width = plan::greedy_width(w);
    o.fast = true;
  } else {
    o.width = static_cast<std::size_t>(width);
  }
  return o;
}

const World* leaf() {
  static const auto w = load("worlds/leaf/leafBW_8493.map");
  return w ? &*w : nullptr;
}

void BM_LeafCollectAb(benchmark::State& state) {
  const World* w = leaf();
  if (!w) return state.SkipWithError("leaf map not found");
  const Engine e(*w, Model{});
  const auto s = plan::all_pair_strategies[state.range(0)];
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const auto r = plan::collect_ab(e, e.start(), s, 1, Limits{});
    if (!record(state, *w, Model{}, r, cpu_seconds() - c0)) return;
    state.counters["pairs"] = static_cast<double>(r.pairs.size());
    state.counters["max_pair_commands"] = static_cast<double>(r.max_pair_commands);
    state.SetLabel(std::string(plan::to_string(s)) + " (paper: connect_to_first 50,607)");
  }
}

void leaf_beam(benchmark::State& state, const char* label) {
  const World* w = leaf();
  if (!w) return state.SkipWithError("leaf map not found");
  const Engine e(*w, Model{});
  const auto o = beam_options(*w, state.range(0));
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const auto r = plan::beam_collect_shortened(e, e.start(), Limits{}, o);
    if (!record(state, *w, Model{}, r, cpu_seconds() - c0)) return;
    state.SetLabel(std::string(label) + "; " + r.note);
  }
}
void BM_LeafGreedy(benchmark::State& state) { leaf_beam(state, "target <= 1200 moves in <= 5 s (Eppstein in synchro: 1,762)"); }
void BM_LeafBeam(benchmark::State& state) { leaf_beam(state, "target <= 745 moves in <= 60 s (synchro beam: 745 in 691 s)"); }

void BM_LeafEppstein(benchmark::State& state) {
  const World* w = leaf();
  if (!w) return state.SkipWithError("leaf map not found");
  const Engine e(*w, Model{});
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const Deadline clock(0);
    const auto pg = analysis::build_pair_graph(*w, MoveKind::Discrete, Limits{});
    const double pg_seconds = clock.elapsed();
    plan::GreedyOptions go;
    go.rule = state.range(0) == 0 ? plan::GreedyRule::Eppstein : plan::GreedyRule::Rate;
    auto r = plan::greedy_collect(e, e.start(), *pg, Limits{}, go);
    r.seconds = clock.elapsed();
    if (!record(state, *w, Model{}, r, cpu_seconds() - c0)) return;
    state.counters["pair_graph_seconds"] = pg_seconds;
    state.SetLabel(std::string(plan::to_string(go.rule)) + " (synchro's Eppstein: 1,762 in 6.5 s)");
  }
}

void BM_Becker(benchmark::State& state) {
  const int id = static_cast<int>(state.range(0));
  char rel[64];
  std::snprintf(rel, sizeof rel, "worlds/becker/becker_map%02d.map", id);
  const auto w = load(rel);
  if (!w) return state.SkipWithError("paper map not found");
  const Engine e(*w, Model{});
  const auto o = beam_options(*w, state.range(1));
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const auto r = plan::beam_collect_shortened(e, e.start(), Limits{}, o);
    const double cpu = cpu_seconds() - c0;
    if (!record(state, *w, Model{}, r, cpu)) return;
    double opt = 0;
    std::string source = "paper";
    if (auto it = paper_optimum.find(id); it != paper_optimum.end()) {
      opt = it->second;
    } else {
      state.PauseTiming();
      Limits l;
      const char* env = std::getenv("TILT_HEUR_EXACT_SECONDS");
      l.max_seconds = env ? std::atof(env) : 60;
      plan::ExactOptions eo;
      eo.incumbent = r.plan;
      const auto x = plan::exact_search(e, e.start(), l, eo);
      state.ResumeTiming();
      if (x.optimal) {
        opt = static_cast<double>(x.plan.size());
        source = "exact_search";
      } else {
        source = "no optimum within the limit";
      }
    }
    state.counters["optimum"] = opt;
    state.counters["ratio"] = opt > 0 ? static_cast<double>(r.plan.size()) / opt : 0;
    state.SetLabel("optimum from " + source);
  }
}

void BM_MovingAi(benchmark::State& state) {
  const char* name = movingai[state.range(0)];
  const auto w = load(std::string("worlds/movingai/") + name + ".map", true);
  if (!w) return state.SkipWithError("Moving AI map not found");
  const auto full = load(std::string("worlds/movingai/") + name + ".map", false);
  const Engine e(*w, Model{});
  const auto o = beam_options(*w, state.range(1));
  Limits l;
  const char* env = std::getenv("TILT_HEUR_SECONDS");
  l.max_seconds = env ? std::atof(env) : 300;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const auto r = plan::beam_collect_shortened(e, e.start(), l, o);
    if (!record(state, *w, Model{}, r, cpu_seconds() - c0)) return;
    const bool cut = full->free_count() != w->free_count();
    state.SetLabel(std::string(name) + (cut ? " (largest component of " + std::to_string(full->free_count()) + " free cells)" : "") +
                   " " + plan::to_string(r.status) + (r.note.empty() ? "" : ": " + r.note));
  }
}

void BM_LimitOverrun(benchmark::State& state) {
  static const World w = generate::square(512, 1, 0.2);
  static const Engine e(w, Model{});
  const double limit = static_cast<double>(state.range(1)) / 1000.0;
  static const Plan narrow = [] {
    plan::BeamOptions o;
    o.width = plan::greedy_beam_width;
    return plan::beam_collect(e, e.start(), Limits{}, o).plan;
  }();
  for (auto _ : state) {
    Limits l;
    l.max_seconds = limit;
    plan::BeamOptions o;
    o.width = plan::thorough_beam_width;
    const Deadline clock(0);
    plan::PlanResult r;
    std::string what;
    if (state.range(0) == 0) {
      r = plan::beam_collect(e, e.start(), l, o);
      what = "beam_collect";
    } else if (state.range(0) == 1) {
      plan::ShortenReport report;
      r.plan = plan::shorten_plan(e, e.start(), narrow, l, {}, &report);
      r.has_plan = !narrow.empty();
      r.note = std::string(report.stopped_by_limit ? "stopped by the limit" : "finished") + ", " +
               std::to_string(narrow.size()) + " -> " + std::to_string(r.plan.size());
      what = "shorten_plan";
    } else {
      r = plan::beam_collect_shortened(e, e.start(), l, o);
      what = "beam_collect_shortened";
    }
    const double took = clock.elapsed();
    state.counters["overrun_ms"] = (took - limit) * 1000.0;
    // The result's own clock stops before the search frees its buffers (k = 0, 2).
    if (state.range(0) != 1) state.counters["stamped_overrun_ms"] = (r.seconds - limit) * 1000.0;
    state.counters["cells"] = w.free_count();
    state.counters["length"] = r.has_plan ? static_cast<double>(r.plan.size()) : -1;
    if (r.has_plan && !checkers::validate(w, Model{}, r.plan, Goal{}).ok) return state.SkipWithError("plan fails validation");
    state.SetLabel(what + ": " + r.note);
  }
}

void leaf_strategies(benchmark::internal::Benchmark* b) {
  for (int k = 0; k < 5; ++k) b->Arg(k);
}
void becker_maps(benchmark::internal::Benchmark* b) {
  for (int id = 1; id <= 21; ++id)
    for (int wdt : {0, 12, 2000}) b->Args({id, wdt});
}
void movingai_maps(benchmark::internal::Benchmark* b) {
  for (int k = 0; k < static_cast<int>(std::size(movingai)); ++k)
    for (int wdt : {0, 200}) b->Args({k, wdt});
}

BENCHMARK(BM_LeafCollectAb)->Apply(leaf_strategies)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LeafGreedy)->Arg(0)->Arg(12)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LeafBeam)->Arg(2000)->Arg(3000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LeafEppstein)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Becker)->Apply(becker_maps)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MovingAi)->Apply(movingai_maps)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LimitOverrun)
    ->ArgsProduct({{0, 1, 2}, {100, 1000, 5000}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
