// The paper's experiments (paper.hpp), moved from the program's `experiment` command.
#include "tilt/experiments/paper.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

#include "checkers/plan_validator.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/generate/polyomino.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/bfs.hpp"
#include "tilt/plan/collect_ab.hpp"
#include "tilt/plan/exact_search.hpp"
#include "tilt/render/frames.hpp"
#include "tilt/render/plot.hpp"
#include "tilt/render/world_picture.hpp"

namespace fs = std::filesystem;

namespace tilt::experiments {
namespace {


// ---------------------------------------------------------------- the paper's numbers
// ../shared/worlds/README.md (from the paper's result files) and the paper's text.
struct PaperMap {
  int map;
  int free_cells;
  std::optional<int> optimal;
  std::optional<long> bfs_nodes;
  std::optional<double> bfs_seconds;  // MATLAB
};
const std::vector<PaperMap> paper_maps = {
    {1, 14, 10, 970, 1},          {2, 18, 9, 2080, 1},           {3, 25, 18, 136336, 138},
    {4, 37, {}, {}, {}},          {5, 24, 15, 98272, 82},        {6, 26, 16, 207641, 272},
    {7, 27, 17, 423440, 1199},    {8, 28, 17, 564237, 2126},     {9, 29, 18, 833483, 5257},
    {10, 30, 19, 1372589, 11889}, {11, 31, {}, {}, {}},          {12, 47, {}, {}, {}},
    {13, 66, {}, {}, {}},         {14, 20, 14, 18969, 10},       {15, 21, 15, 38381, 22},
    {16, 22, 15, 44854, 26},      {17, 23, 16, 66293, 41},       {18, 19, 9, 3549, 1},
    {19, 15, 11, 2174, 1},        {20, 16, 12, 3054, 1},         {21, 17, 11, 6733, 3}};
constexpr double paper_greedy_ratio = 1.95;   // Fig. "OptimalVsGreedy" caption
constexpr long paper_leaf_connect_first = 50607;
constexpr int paper_leaf_free = 8493;

// ---------------------------------------------------------------- small helpers
std::string fmt_double(double v, int digits = 2) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}
template <class T>
std::string opt_str(const std::optional<T>& v) {
  if (!v) return "";
  if constexpr (std::is_floating_point_v<T>) return fmt_double(*v, 0);
  else return std::to_string(*v);
}

// A table written both as CSV and as a Markdown table.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  void write(const fs::path& dir, const std::string& stem, const std::string& caption) const {
    std::ofstream csv(dir / (stem + ".csv"));
    auto csv_cell = [](const std::string& s) {
      if (s.find_first_of(",\"\n") == std::string::npos) return s;
      std::string q = "\"";
      for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      return q + "\"";
    };
    for (std::size_t k = 0; k < header.size(); ++k) csv << (k ? "," : "") << csv_cell(header[k]);
    csv << "\n";
    for (const auto& r : rows) {
      for (std::size_t k = 0; k < r.size(); ++k) csv << (k ? "," : "") << csv_cell(r[k]);
      csv << "\n";
    }
    std::ofstream md(dir / (stem + ".md"));
    md << markdown(caption);
    if (!csv || !md) throw InputError((dir / stem).string(), 0, 0, "cannot write the table");
  }
  std::string markdown(const std::string& caption) const {
    std::ostringstream md;
    if (!caption.empty()) md << caption << "\n\n";
    md << "|";
    for (const auto& h : header) md << " " << h << " |";
    md << "\n|";
    for (std::size_t k = 0; k < header.size(); ++k) md << "---|";
    md << "\n";
    for (const auto& r : rows) {
      md << "|";
      for (const auto& c : r) md << " " << c << " |";
      md << "\n";
    }
    return md.str();
  }
};

struct Context {
  const PaperRequest* opt;
  fs::path out;
  std::optional<fs::path> shared;
  Progress* progress;
  std::uint64_t nodes_total = 0, measured = 0;  // for the progress line of the runs made in this process
  std::uint64_t runs = 0;                       // planner runs in the joined results
  std::ostringstream summary;  // the summary page (Markdown)
  nlohmann::json json;
  double run_seconds() const { return opt->seconds_per_run > 0 ? opt->seconds_per_run : (opt->quick ? 10.0 : 300.0); }
  void tick(const std::string& note) {
    ProgressState s;
    s.nodes = nodes_total;
    s.depth = measured;
    s.note = note;
    progress->update(s);
    progress->draw();
  }
  void save_plot(const render::Plot& p, const std::string& stem) const {
    p.save((out / (stem + ".svg")).string());
    if (opt->png) p.save((out / (stem + ".png")).string());
  }
};

// Plan length after the independent validator confirmed it collects.
struct Checked {
  bool has_plan = false;
  bool verified = false;  // the reference simulator replayed it and it collects
  std::size_t length = 0;
};
Checked check_plan(const World& w, const plan::PlanResult& r) {
  Checked c;
  c.has_plan = r.has_plan;
  if (!r.has_plan) return c;
  c.length = r.plan.size();
  const auto v = checkers::validate(w, Model{}, r.plan, Goal{});
  if (!v.ok) throw std::runtime_error("a planner returned a plan the validator rejects (" + r.algorithm + "): " + v.reason);
  c.verified = true;
  return c;
}

// ---------------------------------------------------------------- worlds
struct NamedWorld {
  std::string name;
  World world;
  bool stand_in = false;
};

NamedWorld becker_world(const Context& cx, const PaperMap& pm) {
  char name[32];
  std::snprintf(name, sizeof name, "becker_map%02d", pm.map);
  if (cx.shared) {
    fs::path p = *cx.shared / "worlds" / "becker" / (std::string(name) + ".map");
    if (fs::exists(p)) return {name, io::read_world(p.string()), false};
  }
  // Stand-in: a seeded random polyomino with the map's number of free cells.
  return {std::string(name) + "_standin", generate::random_polyomino(pm.free_cells, 1000 + pm.map), true};
}

std::vector<std::pair<PaperMap, NamedWorld>> becker_worlds(const Context& cx) {
  std::vector<std::pair<PaperMap, NamedWorld>> out;
  for (const auto& pm : paper_maps) out.push_back({pm, becker_world(cx, pm)});
  return out;
}

// The leaf (8,493 free cells) or a centred window of it covering `fraction` of each side
// (largest component kept: cropping keeps the one-pixel veins that resampling would cut),
// or the vascular stand-in of a comparable size when ../shared is absent.
NamedWorld leaf_world(const Context& cx, double fraction) {
  if (cx.shared) {
    fs::path map = *cx.shared / "worlds" / "leaf" / "leafBW_8493.map";
    if (fs::exists(map)) {
      World full = io::read_world(map.string());
      if (fraction >= 1.0) return {"leafBW_8493", std::move(full), false};
      const int cw = std::max(4, static_cast<int>(std::lround(full.width() * fraction)));
      const int ch = std::max(4, static_cast<int>(std::lround(full.height() * fraction)));
      const int x0 = (full.width() - cw) / 2, y0 = (full.height() - ch) / 2;
      std::vector<CellKind> kinds(static_cast<std::size_t>(cw) * ch, CellKind::Obstacle);
      for (int y = 0; y < ch; ++y)
        for (int x = 0; x < cw; ++x) kinds[static_cast<std::size_t>(x + cw * y)] = full.kind(full.index(x0 + x, y0 + y));
      World crop = io::keep_largest_component(World(cw, ch, 1, std::move(kinds)));
      return {"leaf_crop_" + std::to_string(cw) + "x" + std::to_string(ch), std::move(crop), false};
    }
  }
  int size = std::max(8, static_cast<int>(std::lround(140 * fraction)));
  World w = generate::vascular(size, 7);
  return {"vascular_" + std::to_string(size) + "_standin", std::move(w), true};
}


// ---------------------------------------------------------------- the measurements
// Apart from the tables: a unit is one map's runs (experiments 1 and 2) or one pair rule on
// one leaf (experiments 3 and 4). Units run in this process, in children, on MPI ranks or in
// the shards of a job array (unit_sweep.hpp); their results travel as JSON, and the tables
// and figures are built from the joined results in one place, so every way gives the same
// files (the seconds aside).
struct Unit {
  bool map = false;         // one of the paper's maps, else a leaf
  std::size_t index = 0;    // into paper_maps
  double fraction = 1;      // of the leaf's sides
  plan::PairStrategy strategy = plan::PairStrategy::ConnectToFirst;
  bool curve = false;       // experiment 3: unique positions after each command (and the plan of connect to first)
};

std::uint64_t alg1_node_limit(const PaperRequest& o) { return o.quick ? 150000 : 3000000; }
double leaf_fraction(const PaperRequest& o) { return o.quick ? 0.3 : 1.0; }
std::vector<double> leaf_scales(const PaperRequest& o) {
  return o.quick ? std::vector<double>{0.15, 0.2, 0.3} : std::vector<double>{0.25, 0.4, 0.55, 0.75, 1.0};
}

// In the order the experiments join them: the maps, the pair rules on the leaf, the leaf sizes.
std::vector<Unit> paper_units(const PaperRequest& o) {
  std::vector<Unit> units;
  for (std::size_t k = 0; k < paper_maps.size(); ++k) units.push_back({true, k, 1, {}, false});
  for (auto s : plan::all_pair_strategies) units.push_back({false, 0, leaf_fraction(o), s, true});
  for (double sc : leaf_scales(o))
    for (auto s : plan::all_pair_strategies) units.push_back({false, 0, sc, s, false});
  return units;
}

// A planner run as the tables need it.
struct Measured {
  plan::PlanResult result;  // the plan only when kept (see measured_json)
  Checked checked;
  std::size_t pair_calls = 0;         // CollectAB calls of Alg. 2
  std::vector<std::size_t> unique;    // unique positions after each prefix (experiment 3)
};

nlohmann::json measured_json(const Measured& m, bool keep_plan) {
  const auto& r = m.result;
  return {{"status", plan::to_string(r.status)},     {"has_plan", r.has_plan},
          {"optimal", r.optimal},                    {"algorithm", r.algorithm},
          {"plan", keep_plan && r.has_plan ? nlohmann::json(to_string(r.plan)) : nlohmann::json()},
          {"lower_bound", r.lower_bound},            {"nodes_expanded", r.nodes_expanded},
          {"nodes_generated", r.nodes_generated},    {"seconds", r.seconds},
          {"verified", m.checked.verified},          {"length", m.checked.length},
          {"pair_calls", m.pair_calls},              {"unique", m.unique}};
}

Measured measured_from_json(const nlohmann::json& j) {
  Measured m;
  auto& r = m.result;
  const auto status = j.at("status").get<std::string>();
  bool known = false;
  for (auto st : {plan::Status::Found, plan::Status::Infeasible, plan::Status::LimitReached})
    if (status == plan::to_string(st)) r.status = st, known = true;
  if (!known) throw std::invalid_argument("unknown status '" + status + "'");
  j.at("has_plan").get_to(r.has_plan);
  j.at("optimal").get_to(r.optimal);
  j.at("algorithm").get_to(r.algorithm);
  if (!j.at("plan").is_null()) r.plan = parse_plan(j.at("plan").get<std::string>(), 3);
  j.at("lower_bound").get_to(r.lower_bound);
  j.at("nodes_expanded").get_to(r.nodes_expanded);
  j.at("nodes_generated").get_to(r.nodes_generated);
  j.at("seconds").get_to(r.seconds);
  m.checked.has_plan = r.has_plan;
  j.at("verified").get_to(m.checked.verified);
  j.at("length").get_to(m.checked.length);
  j.at("pair_calls").get_to(m.pair_calls);
  j.at("unique").get_to(m.unique);
  return m;
}

Measured measure(Context& cx, const World& w, plan::PlanResult r) {
  cx.nodes_total += r.nodes_expanded;
  ++cx.measured;
  Measured m;
  m.checked = check_plan(w, r);
  m.result = std::move(r);
  return m;
}

// One map: Alg. 1, the exact solver and the five pair rules of Alg. 2.
nlohmann::json measure_map(Context& cx, const PaperMap& pm) {
  const NamedWorld nw = becker_world(cx, pm);
  const World& w = nw.world;
  const Engine e(w, Model{});
  const Bitset start = e.start();
  cx.tick(nw.name + " Alg. 1");
  Limits bl;
  bl.max_nodes = alg1_node_limit(*cx.opt);
  bl.max_seconds = cx.run_seconds();
  nlohmann::json j;
  j["bfs"] = measured_json(measure(cx, w, plan::paper_bfs(e, start, bl)), true);
  cx.tick(nw.name + " exact");
  Limits el;
  el.max_seconds = cx.run_seconds();
  el.max_memory_mb = 2048;
  j["exact"] = measured_json(measure(cx, w, plan::exact_search(e, start, el)), true);
  j["greedy"] = nlohmann::json::array();
  for (auto s : plan::all_pair_strategies) {
    cx.tick(nw.name + " " + std::string(plan::to_string(s)));
    Limits gl;
    gl.max_seconds = cx.run_seconds();
    j["greedy"].push_back(measured_json(measure(cx, w, plan::collect_ab(e, start, s, cx.opt->seed, gl)), false));
  }
  return j;
}

// One pair rule on one leaf; with the curve of unique positions for experiment 3.
nlohmann::json measure_leaf(Context& cx, const Unit& u) {
  const NamedWorld leaf = leaf_world(cx, u.fraction);
  const World& w = leaf.world;
  cx.tick(leaf.name + " " + std::string(plan::to_string(u.strategy)));
  const Engine e(w, Model{});
  Limits l;
  l.max_seconds = cx.run_seconds();
  auto r = plan::collect_ab(e, e.start(), u.strategy, cx.opt->seed, l);
  const std::size_t calls = r.pairs.size();
  Measured m = measure(cx, w, std::move(r));
  m.pair_calls = calls;
  if (u.curve) m.unique = render::unique_counts(e, m.result.plan);
  return measured_json(m, u.curve && u.strategy == plan::PairStrategy::ConnectToFirst);
}

std::string run_unit(Context& cx, const Unit& u) {
  return (u.map ? measure_map(cx, paper_maps[u.index]) : measure_leaf(cx, u)).dump();
}

// ---------------------------------------------------------------- experiment 1 + 2
void optimal_vs_greedy(Context& cx, const std::vector<nlohmann::json>& results) {
  const auto maps = becker_worlds(cx);
  const std::uint64_t bfs_node_limit = alg1_node_limit(*cx.opt);
  Table t;
  t.header = {"map", "free cells", "paper optimal", "tiltlab optimal", "proof", "Alg. 1 BFS length", "closest",
              "furthest", "connect to first", "random", "first to last", "best greedy / optimal",
              "mean greedy / optimal"};
  Table plans;
  plans.header = {"map", "algorithm", "length", "optimal plan"};
  Table nodes;
  nodes.header = {"map", "free cells", "paper BFS nodes", "tiltlab Alg. 1 nodes", "tiltlab Alg. 1 generated",
                  "tiltlab Alg. 1 seconds", "paper seconds (MATLAB)", "exact solver nodes", "exact solver seconds"};
  std::vector<double> xs_idx, paper_opt, our_opt, bfs_x, bfs_paper, bfs_ours, ex_x, ex_nodes;
  std::map<plan::PairStrategy, std::vector<double>> greedy_len;
  std::vector<std::pair<double, std::string>> ticks;
  std::vector<double> ratio_best, ratio_mean, ratio_per[5], ratio17_best, ratio17_mean, ratio17_per[5];
  int shown = 0;
  bool any_standin = false;
  // Order the maps by free cells, as the paper's figure does.
  std::vector<std::size_t> order(maps.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) {
    return maps[a].second.world.free_count() < maps[b].second.world.free_count();
  });
  for (std::size_t oi : order) {
    const auto& [pm, nw] = maps[oi];
    const World& w = nw.world;
    any_standin |= nw.stand_in;
    const Engine e(w, Model{});
    const auto& runs = results.at(oi);
    const Measured bfs_m = measured_from_json(runs.at("bfs")), ex_m = measured_from_json(runs.at("exact"));
    const plan::PlanResult &bfs = bfs_m.result, &ex = ex_m.result;
    const Checked &bfs_c = bfs_m.checked, &ex_c = ex_m.checked;
    cx.runs += 2;
    std::optional<std::size_t> optimum;
    std::string proof;
    if (bfs.status == plan::Status::Found && bfs.optimal) {
      optimum = bfs_c.length;
      proof = "Alg. 1";
    }
    if (ex.status == plan::Status::Found && ex.optimal) {
      if (optimum && *optimum != ex_c.length)
        throw std::runtime_error("Alg. 1 and the exact solver disagree on the optimum of " + nw.name);
      optimum = ex_c.length;
      proof = proof.empty() ? "exact solver" : "Alg. 1 + exact solver";
    }
    const plan::PlanResult& best = (ex.status == plan::Status::Found && ex.optimal) ? ex : bfs;
    if (optimum) {
      (void)check_plan(w, best);  // again here: the units may come from files (--merge)
      plans.rows.push_back({nw.name, best.algorithm, std::to_string(best.plan.size()), to_string(best.plan)});
      if (pm.map == 7 && !nw.stand_in) {  // the paper's Fig. "CollectionSolution1": map 07, 27 cells, 17 moves
        render::PictureOptions po;
        po.cell_size = 14;
        po.columns = 6;
        po.title = "An optimal collection of " + nw.name + " (" + std::to_string(w.free_count()) + " free cells, " +
                   std::to_string(best.plan.size()) + " commands " + to_string(best.plan) + ")";
        render::draw_frames((cx.out / "map07_optimal_frames.png").string(), w, Model{},
                            render::replay_frames(e, best.plan, render::frame_steps(best.plan.size(), 1)), po);
      }
    }
    std::vector<std::string> row = {nw.name, std::to_string(w.free_count()), nw.stand_in ? "" : opt_str(pm.optimal),
                                    optimum ? std::to_string(*optimum) : "(limit: >= " + std::to_string(std::max(bfs.lower_bound, ex.lower_bound)) + ")",
                                    proof,
                                    bfs.status == plan::Status::Found ? std::to_string(bfs_c.length) : "limit"};
    std::vector<double> lens;
    std::size_t si = 0;
    for (auto s : plan::all_pair_strategies) {
      const Measured gm = measured_from_json(runs.at("greedy").at(si));
      const plan::PlanResult& g = gm.result;
      const Checked& gc = gm.checked;
      ++cx.runs;
      if (g.status == plan::Status::Found) {
        row.push_back(std::to_string(gc.length));
        lens.push_back(static_cast<double>(gc.length));
        greedy_len[s].push_back(static_cast<double>(gc.length));
        if (optimum && *optimum > 0) ratio_per[si].push_back(static_cast<double>(gc.length) / *optimum);
        if (optimum && *optimum > 0 && pm.optimal && !nw.stand_in)
          ratio17_per[si].push_back(static_cast<double>(gc.length) / *optimum);
      } else {
        row.push_back("limit");
        greedy_len[s].push_back(std::nan(""));
      }
      ++si;
    }
    if (optimum && *optimum > 0 && !lens.empty()) {
      double best = *std::min_element(lens.begin(), lens.end());
      double mean = 0;
      for (double l : lens) mean += l;
      mean /= static_cast<double>(lens.size());
      ratio_best.push_back(best / *optimum);
      ratio_mean.push_back(mean / *optimum);
      if (pm.optimal && !nw.stand_in) {
        ratio17_best.push_back(best / *optimum);
        ratio17_mean.push_back(mean / *optimum);
      }
      row.push_back(fmt_double(best / *optimum));
      row.push_back(fmt_double(mean / *optimum));
    } else {
      row.push_back("");
      row.push_back("");
    }
    t.rows.push_back(row);
    ++shown;
    xs_idx.push_back(shown);
    ticks.push_back({static_cast<double>(shown), nw.name.substr(7, 5)});
    paper_opt.push_back(pm.optimal && !nw.stand_in ? *pm.optimal : std::nan(""));
    our_opt.push_back(optimum ? static_cast<double>(*optimum) : std::nan(""));

    nodes.rows.push_back({nw.name, std::to_string(w.free_count()), nw.stand_in ? "" : opt_str(pm.bfs_nodes),
                          std::to_string(bfs.nodes_expanded) + (bfs.status == plan::Status::Found ? "" : " (limit)"),
                          std::to_string(bfs.nodes_generated), fmt_double(bfs.seconds, 3), nw.stand_in ? "" : opt_str(pm.bfs_seconds),
                          std::to_string(ex.nodes_expanded) + (ex.status == plan::Status::Found ? "" : " (limit)"),
                          fmt_double(ex.seconds, 3)});
    if (bfs.status == plan::Status::Found) {
      bfs_x.push_back(w.free_count());
      bfs_ours.push_back(static_cast<double>(bfs.nodes_expanded));
    }
    if (pm.bfs_nodes && !nw.stand_in) bfs_paper.push_back(static_cast<double>(*pm.bfs_nodes));
    else bfs_paper.push_back(std::nan(""));
    ex_x.push_back(w.free_count());
    ex_nodes.push_back(ex.status == plan::Status::Found ? static_cast<double>(ex.nodes_expanded) : std::nan(""));
  }
  auto mean_of = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? std::nan("") : s / static_cast<double>(v.size());
  };
  std::string cap1 = "Optimal against greedy collection (small particles, discrete moves, every free cell full). "
                     "Greedy = Alg. 2 CollectAB with the paper's five pair rules (random: seed " +
                     std::to_string(cx.opt->seed) + ").";
  t.write(cx.out, "optimal_vs_greedy", cap1);
  plans.write(cx.out, "optimal_plans", "One optimal plan per map (validated).");
  Table ratios;
  ratios.header = {"greedy rule", "mean ratio greedy / optimal (all maps with an optimum)", "maps",
                   "mean ratio on the paper's 17 maps", "maps"};
  const char* names[5] = {"closest", "furthest", "connect to first", "random", "first to last"};
  for (int k = 0; k < 5; ++k)
    ratios.rows.push_back({names[k], fmt_double(mean_of(ratio_per[k])), std::to_string(ratio_per[k].size()),
                           fmt_double(mean_of(ratio17_per[k])), std::to_string(ratio17_per[k].size())});
  ratios.rows.push_back({"best of the five, per map", fmt_double(mean_of(ratio_best)), std::to_string(ratio_best.size()),
                         fmt_double(mean_of(ratio17_best)), std::to_string(ratio17_best.size())});
  ratios.rows.push_back({"mean of the five, per map", fmt_double(mean_of(ratio_mean)), std::to_string(ratio_mean.size()),
                         fmt_double(mean_of(ratio17_mean)), std::to_string(ratio17_mean.size())});
  ratios.rows.push_back({"paper (Fig. OptimalVsGreedy)", "", "", fmt_double(paper_greedy_ratio), "17"});
  ratios.write(cx.out, "greedy_ratio", "Greedy / optimal, averaged over the maps with a proven optimum.");
  nodes.write(cx.out, "bfs_nodes",
              "Nodes expanded by Alg. 1 (the paper's BFS, literal) and by tiltlab's exact solver. Alg. 1 node "
              "limit: " + std::to_string(bfs_node_limit) + ".");

  render::Plot p(760, 440);
  p.set_title("Optimal against greedy collection on the paper's maps");
  p.set_y_label("commands to collect");
  p.set_x_label("map (ordered by free cells)");
  p.set_x_tick_labels(ticks);
  p.add_series("tiltlab optimal", xs_idx, our_opt, render::SeriesStyle::LineMarkers).line_width = 2.2;
  for (auto s : plan::all_pair_strategies)
    p.add_series("greedy: " + std::string(plan::to_string(s)), xs_idx, greedy_len[s], render::SeriesStyle::LineMarkers)
        .line_width = 1.0;
  auto& po = p.add_series("paper optimal", xs_idx, paper_opt, render::SeriesStyle::Scatter);  // drawn on top
  po.marker = render::Marker::Cross;
  po.color = render::rgb_hex(0x000000);
  cx.save_plot(p, "optimal_vs_greedy");

  render::Plot q(680, 440);
  q.set_title("Alg. 1 (BFS) nodes expanded against free cells");
  q.set_x_label("free cells");
  q.set_y_label("nodes expanded");
  q.set_log_y();
  std::vector<double> px;
  for (auto oi : order) px.push_back(maps[oi].second.world.free_count());
  q.add_series("tiltlab Alg. 1", bfs_x, bfs_ours, render::SeriesStyle::Scatter).marker = render::Marker::Square;
  q.add_series("tiltlab exact solver", ex_x, ex_nodes, render::SeriesStyle::Scatter).marker = render::Marker::Triangle;
  auto& pb = q.add_series("paper Alg. 1 (MATLAB)", px, bfs_paper, render::SeriesStyle::Scatter);  // drawn on top
  pb.marker = render::Marker::Cross;
  pb.color = render::rgb_hex(0x000000);
  q.set_legend(render::LegendPosition::TopLeft);
  cx.save_plot(q, "nodes_vs_free_cells");

  cx.summary << "## Optimal against greedy on the paper's maps\n\n" << t.markdown(cap1) << "\n"
             << ratios.markdown("Greedy / optimal:") << "\n![optimal vs greedy](optimal_vs_greedy.svg)\n\n"
             << "![map 07](map07_optimal_frames.png)\n\n"
             << "## Nodes expanded against free cells\n\n" << nodes.markdown("") << "\n![nodes](nodes_vs_free_cells.svg)\n\n";
  if (any_standin) cx.summary << "_Some maps were generated stand-ins (../shared absent): paper numbers do not apply to them._\n\n";
  nlohmann::json j;
  j["maps"] = shown;
  j["mean_ratio_best_greedy"] = mean_of(ratio_best);
  j["mean_ratio_mean_greedy"] = mean_of(ratio_mean);
  j["paper_maps_mean_ratio_best_greedy"] = mean_of(ratio17_best);
  j["paper_maps_mean_ratio_mean_greedy"] = mean_of(ratio17_mean);
  for (int k = 0; k < 5; ++k) j["mean_ratio"][names[k]] = mean_of(ratio_per[k]);
  j["paper_ratio"] = paper_greedy_ratio;
  cx.json["optimal_vs_greedy"] = j;
}

// ---------------------------------------------------------------- experiment 3
void leaf_strategies(Context& cx, const std::vector<nlohmann::json>& results) {
  NamedWorld leaf = leaf_world(cx, leaf_fraction(*cx.opt));
  const World& w = leaf.world;
  Table t;
  t.header = {"pair rule", "commands", "status", "CollectAB calls", "seconds", "verified", "paper"};
  render::Plot p(720, 460);
  p.set_title("Collecting the leaf (" + std::to_string(w.free_count()) + " free cells): five pair rules");
  p.set_x_label("commands");
  p.set_y_label("unique positions");
  p.set_log_x();
  p.set_log_y();
  p.set_legend(render::LegendPosition::BottomLeft);
  nlohmann::json j;
  j["world"] = leaf.name;
  j["free_cells"] = w.free_count();
  std::optional<Measured> best_first;
  std::size_t si = 0;
  for (auto s : plan::all_pair_strategies) {
    Measured r = measured_from_json(results.at(si++));
    ++cx.runs;
    std::string paper;
    if (s == plan::PairStrategy::ConnectToFirst && !leaf.stand_in && w.free_count() == paper_leaf_free)
      paper = std::to_string(paper_leaf_connect_first);
    else if (s == plan::PairStrategy::ConnectToFirst)
      paper = "best";
    else if (s == plan::PairStrategy::Furthest)
      paper = "poor";
    t.rows.push_back({std::string(plan::to_string(s)), r.result.has_plan ? std::to_string(r.checked.length) : "",
                      plan::to_string(r.result.status), std::to_string(r.pair_calls),
                      fmt_double(r.result.seconds, 1), r.checked.verified ? "yes" : "no", paper});
    // Curve: x = commands (1-based so that log x can show step 0 as 1), y = unique positions.
    std::vector<double> xs, ys;
    xs.reserve(r.unique.size());
    for (std::size_t k = 0; k < r.unique.size(); ++k) {
      xs.push_back(static_cast<double>(k + 1));
      ys.push_back(static_cast<double>(r.unique[k]));
    }
    p.add_series(std::string(plan::to_string(s)) + " (" + (r.result.has_plan ? std::to_string(r.checked.length) : "limit") + ")",
                 std::move(xs), std::move(ys), render::SeriesStyle::Line);
    j["commands"][std::string(plan::to_string(s))] = r.result.has_plan ? nlohmann::json(r.checked.length) : nlohmann::json();
    if (s == plan::PairStrategy::ConnectToFirst) best_first = std::move(r);
  }
  cx.save_plot(p, "leaf_convergence");
  std::string cap = "The five pair rules of Alg. 2 on " + leaf.name + " (" + std::to_string(w.free_count()) +
                    " free cells, small particles, discrete moves). Paper: connect to first needs 50,607 commands on "
                    "the 8,493-cell leaf and beats the others; furthest performs poorly.";
  t.write(cx.out, "leaf_strategies", cap);
  // A picture of the leaf collection by connect to first (start, a few steps, end).
  if (best_first && best_first->result.has_plan) {
    const Engine e(w, Model{});
    const auto& plan = best_first->result.plan;
    std::vector<std::size_t> steps{0};
    for (std::size_t k : {std::size_t{10}, std::size_t{100}, std::size_t{1000}, plan.size() / 2})
      if (k < plan.size() && k > steps.back()) steps.push_back(k);
    steps.push_back(plan.size());
    auto frames = render::replay_frames(e, plan, steps);
    render::PictureOptions o;
    o.max_side = 1400;
    o.title = "connect to first on " + leaf.name;
    o.columns = static_cast<int>(std::min<std::size_t>(3, steps.size()));
    render::draw_frames((cx.out / "leaf_connect_first_frames.png").string(), w, Model{}, frames, o);
  }
  cx.summary << "## The five pair rules on the leaf\n\n" << t.markdown(cap) << "\n![leaf](leaf_convergence.svg)\n\n"
             << "![frames](leaf_connect_first_frames.png)\n\n";
  cx.json["leaf_strategies"] = j;
}

// ---------------------------------------------------------------- experiment 4
void leaf_sizes(Context& cx, const std::vector<nlohmann::json>& results) {
  const std::vector<double> scales = leaf_scales(*cx.opt);
  std::size_t ui = 0;
  Table t;
  t.header = {"world", "free cells"};
  for (auto s : plan::all_pair_strategies) t.header.push_back(std::string(plan::to_string(s)));
  t.header.push_back("best");
  std::map<plan::PairStrategy, std::vector<double>> ys;
  std::vector<double> xs;
  nlohmann::json j = nlohmann::json::array();
  for (double sc : scales) {
    NamedWorld leaf = leaf_world(cx, sc);
    const World& w = leaf.world;
    std::vector<std::string> row{leaf.name, std::to_string(w.free_count())};
    xs.push_back(w.free_count());
    std::size_t best_len = SIZE_MAX;
    std::string best;
    nlohmann::json jr;
    jr["world"] = leaf.name;
    jr["free_cells"] = w.free_count();
    for (auto s : plan::all_pair_strategies) {
      Measured r = measured_from_json(results.at(ui++));
      ++cx.runs;
      if (r.result.status == plan::Status::Found) {
        row.push_back(std::to_string(r.checked.length));
        ys[s].push_back(static_cast<double>(r.checked.length));
        if (r.checked.length < best_len) {
          best_len = r.checked.length;
          best = std::string(plan::to_string(s));
        }
        jr[std::string(plan::to_string(s))] = r.checked.length;
      } else {
        row.push_back("limit");
        ys[s].push_back(std::nan(""));
      }
    }
    row.push_back(best);
    t.rows.push_back(row);
    j.push_back(jr);
  }
  std::string cap = "Alg. 2 on leaves of several sizes (centred windows of the leaf, largest component). Paper (Fig. ConvergenceGreedyUsingLeafsOfVaryingSizes, 500 to 8,493 free "
                    "cells): connect to first is best at every size.";
  t.write(cx.out, "leaf_sizes", cap);
  render::Plot p(680, 440);
  p.set_title("Commands to collect against leaf size");
  p.set_x_label("free cells");
  p.set_y_label("commands");
  p.set_log_x();
  p.set_log_y();
  for (auto s : plan::all_pair_strategies) p.add_series(std::string(plan::to_string(s)), xs, ys[s], render::SeriesStyle::LineMarkers);
  cx.save_plot(p, "leaf_sizes");
  cx.summary << "## Leaves of several sizes\n\n" << t.markdown(cap) << "\n![sizes](leaf_sizes.svg)\n\n";
  cx.json["leaf_sizes"] = j;
}

}  // namespace

PaperResult run_paper(const PaperRequest& o, const Budget& budget, const UnitMap& map) {
  const Budget::Scope scope(budget);
  Context cx;
  cx.opt = &o;
  cx.out = o.out;
  if (o.shared) {
    if (!fs::is_directory(fs::path(*o.shared) / "worlds"))
      throw InputError("--shared", 0, 0, "'" + *o.shared + "' has no worlds/ folder");
    cx.shared = fs::path(*o.shared);
  }
  if (!o.out.empty()) {  // before hours of measuring
    std::error_code ec;
    fs::create_directories(cx.out, ec);
    if (ec || !fs::is_directory(cx.out)) throw InputError(o.out, 0, 0, "cannot create the output folder");
  }
  Progress progress("experiment");
  cx.progress = &progress;
  const auto t0 = std::chrono::steady_clock::now();
  cx.summary << "# The paper's experiments, rerun by tiltlab\n\n"
             << "Mahadev, Krupke, Reinhardt, Fekete, Becker: \"Collecting a Swarm in a Grid Environment Using Shared, "
                "Global Inputs\", IEEE CASE 2016. Command: `tiltlab experiment paper"
             << (o.quick ? " --quick" : "") << "`. Worlds: "
             << (cx.shared ? "`" + cx.shared->string() + "`" : std::string("generated stand-ins (no ../shared found)"))
             << ". Every plan below was replayed by the independent validator (checkers/) before its length was "
                "reported.\n\n";
  // The measurements (through `map` when given), then the tables and figures from them.
  const auto units = paper_units(o);
  const auto work = [&](std::size_t i) { return run_unit(cx, units.at(i)); };
  std::vector<std::string> texts;
  if (map) {
    texts = map(units.size(), work);
  } else {
    for (std::size_t i = 0; i < units.size(); ++i) texts.push_back(work(i));
  }
  progress.finish();
  if (o.out.empty()) throw InputError("--out", 0, 0, "no output folder given");
  std::vector<nlohmann::json> results;
  for (const auto& t : texts) results.push_back(nlohmann::json::parse(t));
  const auto part = [&](std::size_t from, std::size_t to) {
    return std::vector<nlohmann::json>(results.begin() + static_cast<std::ptrdiff_t>(from),
                                       results.begin() + static_cast<std::ptrdiff_t>(to));
  };
  const std::size_t maps_end = paper_maps.size(), leaf_end = maps_end + std::size(plan::all_pair_strategies);
  try {
    optimal_vs_greedy(cx, part(0, maps_end));
    leaf_strategies(cx, part(maps_end, leaf_end));
    leaf_sizes(cx, part(leaf_end, results.size()));
  } catch (const nlohmann::json::exception& e) {  // a units file (--merge) written by another tiltlab
    throw InputError("--merge", 0, 0, std::string("a unit's result cannot be read: ") + e.what());
  }
  PaperResult r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  cx.summary << "_Total: " << cx.runs << " planner runs in " << fmt_double(r.seconds, 1) << " s._\n";
  r.summary = (cx.out / "summary.md").string();
  std::ofstream(r.summary) << cx.summary.str();
  r.out = cx.out.string();
  r.runs = cx.runs;
  r.numbers = std::move(cx.json);
  return r;
}

nlohmann::json paper_settings(const PaperRequest& o) {
  return {{"command", "experiment paper"},
          {"shared", o.shared ? nlohmann::json(*o.shared) : nlohmann::json()},
          {"quick", o.quick},
          {"max_seconds", o.seconds_per_run},
          {"seed", o.seed}};
}

nlohmann::json PaperResult::to_json(const PaperRequest& request) const {
  nlohmann::json j = numbers;
  j["out"] = out;
  j["shared"] = request.shared.value_or("");
  j["quick"] = request.quick;
  j["runs"] = runs;
  j["seconds"] = seconds;
  return j;
}

}  // namespace tilt::experiments
