// Exact planners on the paper's maps and on seeded random polyominoes.
//   BM_PaperBfs/<map>      Alg. 1 as the paper describes it; counters: nodes (taken from the
//                          queue), generated (list length e), paper_nodes, length
//   BM_Exact/<map>         exact_search on the 21 paper maps (every cell full)
//   BM_ExactPolyomino/<cells>/<seed>   exact_search on tilt::generate::random_polyomino
//                          (100, 150, 200, 300, 400 cells; seeds 1-5)
//   BM_ExactQuadrupleTable/<cells>/<seed>   the pair, triple and quadruple merge-distance
//                          tables of that polyomino (the quadruple build on its threads);
//                          counters: tables_mb (the most bytes held at once), built
// Each run is one iteration (the searches are deterministic). Limits for the polyomino
// runs come from the environment: TILT_EXACT_SECONDS (default 300), TILT_EXACT_MEMORY_MB
// (default 4096), TILT_EXACT_QUADS_AFTER (ExactOptions::quadruples_after; unset = automatic).
// Results and the exact commands: docs/benchmarks.md "Exact solver".
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "tilt/core/engine.hpp"
#include "tilt/generate/polyomino.hpp"
#include "tilt/plan/bfs.hpp"
#include "tilt/plan/exact/automaton.hpp"
#include "tilt/plan/exact/merge_tables.hpp"
#include "tilt/plan/exact_search.hpp"

namespace {

using namespace tilt;

// The paper's table (../shared/worlds/README.md): map -> {optimal moves, BFS nodes}; 0 = none.
const std::map<int, std::pair<int, long>> paper = {
    {1, {10, 970}},      {2, {9, 2080}},      {3, {18, 136336}},   {4, {0, 4591000}},
    {5, {15, 98272}},    {6, {16, 207641}},   {7, {17, 423440}},   {8, {17, 564237}},
    {9, {18, 833483}},   {10, {19, 1372589}}, {11, {0, 0}},        {12, {0, 0}},
    {13, {0, 0}},        {14, {14, 18969}},   {15, {15, 38381}},   {16, {15, 44854}},
    {17, {16, 66293}},   {18, {9, 3549}},     {19, {11, 2174}},    {20, {12, 3054}},
    {21, {11, 6733}}};

// Minimal Moving AI .map reader (the benchmark does not depend on tilt_io).
std::optional<World> read_map(int id) {
  char name[96];
  std::snprintf(name, sizeof name, "%s/worlds/becker/becker_map%02d.map", TILT_SHARED_DIR, id);
  std::ifstream in(name);
  if (!in) return std::nullopt;
  std::string line;
  int h = 0, w = 0;
  while (std::getline(in, line)) {
    if (line.rfind("height", 0) == 0) h = std::stoi(line.substr(7));
    if (line.rfind("width", 0) == 0) w = std::stoi(line.substr(6));
    if (line.rfind("map", 0) == 0) break;
  }
  std::vector<CellKind> kinds(static_cast<std::size_t>(w * h), CellKind::Obstacle);
  for (int y = 0; y < h && std::getline(in, line); ++y)
    for (int x = 0; x < w && x < static_cast<int>(line.size()); ++x)
      if (line[static_cast<std::size_t>(x)] == '.' || line[static_cast<std::size_t>(x)] == 'G')
        kinds[static_cast<std::size_t>(y * w + x)] = CellKind::Free;
  return World(w, h, 1, std::move(kinds));
}

double env_or(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}

// Search options from the environment, for side-by-side runs: TILT_EXACT_QUADS_AFTER=N,
// TILT_EXACT_AXES=0 (no axis bound), TILT_EXACT_BEAM=W and TILT_EXACT_FORWARD_BEAM=W
// (widths of the backward and forward beams of the upper bound; 0 = none),
// TILT_EXACT_NODE_SUB=K, TILT_EXACT_NODE_SUB_NODES=N, TILT_EXACT_NODE_SUB_DEPTH=D (the
// sub-swarm bound of expanded nodes: ExactOptions::node_sub_swarm*).
plan::ExactOptions options_from_env() {
  plan::ExactOptions opt;
  if (const char* q = std::getenv("TILT_EXACT_QUADS_AFTER")) opt.quadruples_after = std::strtoull(q, nullptr, 10);
  if (const char* a = std::getenv("TILT_EXACT_AXES")) opt.axis_bounds = std::atoi(a) != 0;
  if (const char* b = std::getenv("TILT_EXACT_BEAM")) opt.beam_width = std::strtoull(b, nullptr, 10);
  if (const char* b = std::getenv("TILT_EXACT_FORWARD_BEAM")) opt.forward_beam_width = std::strtoull(b, nullptr, 10);
  if (const char* k = std::getenv("TILT_EXACT_NODE_SUB")) opt.node_sub_swarm = std::strtoull(k, nullptr, 10);
  if (const char* k = std::getenv("TILT_EXACT_NODE_SUB_NODES")) opt.node_sub_swarm_nodes = std::strtoull(k, nullptr, 10);
  if (const char* k = std::getenv("TILT_EXACT_NODE_SUB_DEPTH")) opt.node_sub_swarm_depth = std::strtoull(k, nullptr, 10);
  return opt;
}

void report(benchmark::State& state, const plan::PlanResult& r, int cells) {
  state.counters["cells"] = cells;
  state.counters["length"] = r.has_plan ? static_cast<double>(r.plan.size()) : -1;
  state.counters["lower_bound"] = static_cast<double>(r.lower_bound);
  state.counters["optimal"] = r.optimal ? 1 : 0;
  state.counters["nodes"] = static_cast<double>(r.nodes_expanded);
  state.counters["peak_mb"] = static_cast<double>(r.peak_memory_mb);
  state.counters["seconds"] = r.seconds;
  state.SetLabel(std::string(plan::to_string(r.status)) + " " + r.strategy + ": " + r.note);
}

void BM_PaperBfs(benchmark::State& state) {
  const int id = static_cast<int>(state.range(0));
  auto w = read_map(id);
  if (!w) {
    state.SkipWithError("../shared/worlds/becker absent");
    return;
  }
  Engine e(*w, Model{});
  Limits lim;
  lim.max_seconds = env_or("TILT_BFS_SECONDS", 120);
  lim.max_memory_mb = static_cast<std::uint64_t>(env_or("TILT_EXACT_MEMORY_MB", 4096));
  plan::PlanResult r;
  for (auto _ : state) r = plan::paper_bfs(e, e.start(), lim);
  report(state, r, w->free_count());
  state.counters["paper_nodes"] = static_cast<double>(paper.at(id).second);
  state.counters["paper_length"] = paper.at(id).first;
  const auto pos = r.note.find("e = ");
  state.counters["generated"] = pos == std::string::npos ? -1 : std::atof(r.note.c_str() + pos + 4);
}

void BM_Exact(benchmark::State& state) {
  const int id = static_cast<int>(state.range(0));
  auto w = read_map(id);
  if (!w) {
    state.SkipWithError("../shared/worlds/becker absent");
    return;
  }
  Engine e(*w, Model{});
  Limits lim;
  lim.max_seconds = env_or("TILT_EXACT_SECONDS", 300);
  lim.max_memory_mb = static_cast<std::uint64_t>(env_or("TILT_EXACT_MEMORY_MB", 4096));
  plan::PlanResult r;
  const plan::ExactOptions opt = options_from_env();
  for (auto _ : state) r = plan::exact_search(e, e.start(), lim, opt);
  report(state, r, w->free_count());
  state.counters["paper_length"] = paper.at(id).first;
}

void BM_ExactPolyomino(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0));
  const auto seed = static_cast<std::uint64_t>(state.range(1));
  World w = generate::random_polyomino(cells, seed);
  Engine e(w, Model{});
  Limits lim;
  lim.max_seconds = env_or("TILT_EXACT_SECONDS", 300);
  lim.max_memory_mb = static_cast<std::uint64_t>(env_or("TILT_EXACT_MEMORY_MB", 4096));
  plan::ExactOptions opt = options_from_env();
  plan::PlanResult r;
  for (auto _ : state) r = plan::exact_search(e, e.start(), lim, opt);
  report(state, r, w.free_count());
}

// The exact solver's tables on their own (internal headers: what the search builds before
// it restarts with the quadruple bound).
void BM_ExactQuadrupleTable(benchmark::State& state) {
  World w = generate::random_polyomino(static_cast<int>(state.range(0)), static_cast<std::uint64_t>(state.range(1)));
  Engine e(w, Model{});
  std::uint64_t bytes = 0;
  bool built = false;
  for (auto _ : state) {
    const plan::exact::Automaton A = plan::exact::build_automaton(e);
    plan::exact::Tables T;
    bytes = plan::exact::build_plain_tables(A, T, 0);
    built = T.quad.built;
  }
  state.counters["cells"] = w.free_count();
  state.counters["tables_mb"] = static_cast<double>(bytes >> 20);
  state.counters["built"] = built ? 1 : 0;
}

void paper_maps(benchmark::internal::Benchmark* b) {
  for (int id = 1; id <= 21; ++id) b->Arg(id);
}
void paper_solved_maps(benchmark::internal::Benchmark* b) {
  for (const auto& [id, v] : paper)
    if (v.first > 0) b->Arg(id);
}
// The maps without a published optimum (the paper's BFS gave up on 04), for BM_PaperBfsOpen.
void paper_open_maps(benchmark::internal::Benchmark* b) {
  for (int id : {4, 11, 12, 13}) b->Arg(id);
}
void polyominoes(benchmark::internal::Benchmark* b) {
  for (int cells : {100, 150, 200, 300, 400})
    for (int seed = 1; seed <= 5; ++seed) b->Args({cells, seed});
}

BENCHMARK(BM_PaperBfs)->Apply(paper_solved_maps)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperBfs)->Name("BM_PaperBfsOpen")->Apply(paper_open_maps)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Exact)->Apply(paper_maps)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExactPolyomino)->Apply(polyominoes)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExactQuadrupleTable)->Apply(polyominoes)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
