// The anytime thorough planner (plan::thorough_collect) against time, beside the fast
// heuristic, on the paper's leaf and the Moving AI maps of ../shared with 1,000-6,000 free
// cells (largest component, every cell full, small particles, discrete moves):
//   BM_Greedy/<k>             the fast heuristic, as `tiltlab collect --algorithm greedy`
//   BM_Thorough/<k>/<s>       thorough_collect with a budget of s seconds
// k: 0 leaf (8,493 cells), 1 arena (2,054), 2 den312d (2,445), 3 warehouse-10-20-10-2-1 (5,699).
// Counters: length, lower_bound, seconds, cpu (process CPU seconds of the run), greedy
// (the fast heuristic's length, run just before), improvements. Every plan is replayed by
// checkers::validate; a failure aborts the benchmark with an error.
// TILT_THOROUGH_PLOT=PREFIX writes PREFIX<map>.svg: length against time of the longest
// budget run (its improvements), the end points of every budget and the greedy length.
// TILT_THOROUGH_PUBLISHED=FILE.csv (the rows of bench/published_beam.sh) adds to each map's
// plot the published Beam search's point (its wall seconds, its length), where FILE has a
// finished run for that map (column world = the map's name).
// Results and the exact commands: docs/benchmarks.md "The thorough planner".
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "checkers/plan_validator.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/anytime.hpp"
#include "tilt/plan/beam.hpp"
#include "tilt/render/plot.hpp"

namespace {

using namespace tilt;

struct Map {
  const char* name;
  const char* path;
};
const Map maps[] = {{"leaf", "worlds/leaf/leafBW_8493.map"},
                    {"arena", "worlds/movingai/arena.map"},
                    {"den312d", "worlds/movingai/den312d.map"},
                    {"warehouse-10-20-10-2-1", "worlds/movingai/warehouse-10-20-10-2-1.map"}};

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

const World* world(int k) {
  static std::map<int, std::optional<World>> cache;
  auto it = cache.find(k);
  if (it == cache.end()) {
    const auto path = std::string(TILT_SHARED_DIR) + "/" + maps[k].path;
    std::optional<World> w;
    if (std::filesystem::exists(path)) {
      io::ReadOptions o;
      o.largest_component = true;
      w = io::read_world(path, o);
    }
    it = cache.emplace(k, std::move(w)).first;
  }
  return it->second ? &*it->second : nullptr;
}

// What the plot needs, per map.
struct Curve {
  double greedy = 0;
  std::map<int, std::pair<double, double>> ends;       // budget -> (seconds, length)
  std::vector<std::pair<double, std::size_t>> longest;  // improvements of the longest budget
  int longest_budget = 0;
};
std::map<int, Curve> curves;

bool valid(benchmark::State& state, const World& w, const plan::PlanResult& r) {
  if (r.has_plan && checkers::validate(w, Model{}, r.plan, Goal{}).ok) return true;
  state.SkipWithError(r.has_plan ? "plan fails validation" : "no plan");
  return false;
}

plan::PlanResult greedy(const Engine& e) {
  plan::BeamOptions o;
  o.width = plan::greedy_width(e.world());
  o.fast = true;
  return plan::beam_collect_shortened(e, e.start(), Limits{}, o);
}

void BM_Greedy(benchmark::State& state) {
  const auto k = static_cast<int>(state.range(0));
  const World* w = world(k);
  if (!w) return state.SkipWithError("map not found in ../shared");
  const Engine e(*w, Model{});
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const auto r = greedy(e);
    const double cpu = cpu_seconds() - c0;
    if (!valid(state, *w, r)) return;
    state.counters["length"] = static_cast<double>(r.plan.size());
    state.counters["seconds"] = r.seconds;
    state.counters["cpu"] = cpu;
    curves[k].greedy = static_cast<double>(r.plan.size());
    state.SetLabel(std::string(maps[k].name) + ", " + std::to_string(w->free_count()) + " cells");
  }
}

void BM_Thorough(benchmark::State& state) {
  const auto k = static_cast<int>(state.range(0));
  const auto budget = static_cast<int>(state.range(1));
  const World* w = world(k);
  if (!w) return state.SkipWithError("map not found in ../shared");
  const Engine e(*w, Model{});
  for (auto _ : state) {
    const auto g = greedy(e);
    std::vector<std::pair<double, std::size_t>> trace;
    plan::ThoroughOptions o;
    o.on_improve = [&](double s, std::size_t len) { trace.emplace_back(s, len); };
    Limits l;
    l.max_seconds = budget;
    const double c0 = cpu_seconds();
    const auto r = plan::thorough_collect(e, e.start(), l, o);
    const double cpu = cpu_seconds() - c0;
    if (!valid(state, *w, r)) return;
    if (g.has_plan && r.plan.size() > g.plan.size()) return state.SkipWithError("longer than the greedy plan");
    state.counters["length"] = static_cast<double>(r.plan.size());
    state.counters["lower_bound"] = static_cast<double>(r.lower_bound);
    state.counters["seconds"] = r.seconds;
    state.counters["cpu"] = cpu;
    state.counters["greedy"] = g.has_plan ? static_cast<double>(g.plan.size()) : -1;
    state.counters["improvements"] = static_cast<double>(trace.size());
    auto& c = curves[k];
    if (g.has_plan) c.greedy = static_cast<double>(g.plan.size());
    c.ends[budget] = {r.seconds, static_cast<double>(r.plan.size())};
    if (budget >= c.longest_budget) {
      c.longest = trace;
      c.longest_budget = budget;
    }
    state.SetLabel(std::string(maps[k].name) + ": " + r.note);
  }
}

// The published Beam search's (wall seconds, length) per world, from the CSV rows of
// bench/published_beam.sh; runs stopped at the cap (no length) are left out.
using Published = std::map<std::string, std::pair<double, double>>;

Published read_published(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  auto fields = [](const std::string& line) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    return f;
  };
  std::string line;
  std::getline(in, line);
  const auto header = fields(line);
  auto column = [&](const char* name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw std::runtime_error(path + ": no column '" + name + "' (not a file of bench/published_beam.sh?)");
  };
  const auto world = column("world"), status = column("published_status"), length = column("published_length"),
             wall = column("published_wall_s");
  Published out;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    const auto f = fields(line);
    if (f.size() < header.size())
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected " + std::to_string(header.size()) +
                               " fields, found " + std::to_string(f.size()));
    if (f[status] != "found") continue;
    try {
      out[f[world]] = {std::stod(f[wall]), std::stod(f[length])};
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": length or seconds is not a number");
    }
  }
  return out;
}

void write_plots(const std::string& prefix, const Published& published) {
  for (const auto& [k, c] : curves) {
    if (c.longest.empty()) continue;
    render::Plot p;
    p.set_title(std::string(maps[k].name) + ": thorough plan length against time");
    p.set_x_label("seconds");  // the plot adds "(log)"
    p.set_y_label("moves");
    p.set_log_x(true);
    p.set_legend(render::LegendPosition::TopRight);  // in the head room above the data (below)
    std::vector<double> xs, ys;
    for (std::size_t i = 0; i < c.longest.size(); ++i) {
      const double t = std::max(0.01, c.longest[i].first);
      if (i > 0) {
        xs.push_back(t);
        ys.push_back(static_cast<double>(c.longest[i - 1].second));
      }
      xs.push_back(t);
      ys.push_back(static_cast<double>(c.longest[i].second));
    }
    xs.push_back(c.longest_budget);
    ys.push_back(ys.back());
    p.add_series("thorough, " + std::to_string(c.longest_budget) + " s budget", xs, ys, render::SeriesStyle::Line);
    std::vector<double> bx, by;
    for (const auto& [b, end] : c.ends) {
      bx.push_back(std::max(0.01, end.first));
      by.push_back(end.second);
    }
    p.add_series("end of each budget (1, 10, 100 s)", bx, by, render::SeriesStyle::Scatter);
    double x_end = c.longest_budget;
    if (const auto it = published.find(maps[k].name); it != published.end()) {
      const auto [seconds, length] = it->second;
      auto& s = p.add_series("published Beam (synchrowords, width N log2 N)", {seconds}, {length},
                             render::SeriesStyle::Scatter);
      s.marker = render::Marker::Diamond;
      x_end = std::max(x_end, seconds);
    }
    if (c.greedy > 0)
      p.add_series("greedy", {xs.front(), x_end}, {c.greedy, c.greedy}, render::SeriesStyle::Dashed);
    double lo = ys.front(), hi = ys.front();
    for (const auto& series : p.series())
      for (const double y : series.ys) lo = std::min(lo, y), hi = std::max(hi, y);
    p.set_y_range(lo - 0.05 * (hi - lo + 1), hi + 0.45 * (hi - lo + 1));  // room for the legend
    p.save(prefix + maps[k].name + ".svg");
  }
}

void all_maps(benchmark::internal::Benchmark* b) {
  for (int k = 0; k < 4; ++k) b->Arg(k);
}
void maps_and_budgets(benchmark::internal::Benchmark* b) {
  for (int k = 0; k < 4; ++k)
    for (int s : {1, 10, 100}) b->Args({k, s});
}

}  // namespace

BENCHMARK(BM_Greedy)->Apply(all_maps)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Thorough)->Apply(maps_and_budgets)->Iterations(1)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Published published;
  if (const char* path = std::getenv("TILT_THOROUGH_PUBLISHED")) {
    try {
      published = read_published(path);  // before the runs: a bad file stops at once
    } catch (const std::exception& e) {
      std::fprintf(stderr, "thorough_bench: TILT_THOROUGH_PUBLISHED: %s\n", e.what());
      return 1;
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (const char* prefix = std::getenv("TILT_THOROUGH_PLOT")) write_plots(prefix, published);
  return 0;
}
