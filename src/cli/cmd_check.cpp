// `tiltlab check bounds` and `tiltlab check worst` (issue 7): the paper's complexity
// bounds checked on generated worlds (checkers/bound_checkers.hpp) and the worst-case
// local search (checkers/worst_search.hpp). `check bounds` exits 0 when every bound
// holds and 1 (printing the offending world) when one does not.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "checkers/bound_plot.hpp"
#include "checkers/check_questions.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/experiments/bench.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/render/plot.hpp"

namespace tilt::cli {
namespace {

// "A..B" or "A" into [lo, hi] with 1 <= lo <= hi.
std::pair<int, int> parse_sizes(const std::string& text) {
  auto number = [&](const std::string& s) -> int {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
      throw InputError("--sizes", 0, 0, "expected A..B or A with positive integers, got '" + text + "'");
    return std::stoi(s);
  };
  const auto dots = text.find("..");
  const int lo = number(dots == std::string::npos ? text : text.substr(0, dots));
  const int hi = dots == std::string::npos ? lo : number(text.substr(dots + 2));
  if (lo < 1 || hi < lo) throw InputError("--sizes", 0, 0, "expected 1 <= A <= B, got '" + text + "'");
  return {lo, hi};
}

std::vector<std::string> split_list(const std::vector<std::string>& items) {
  std::vector<std::string> out;
  for (const auto& item : items) {
    std::stringstream ss(item);
    std::string part;
    while (std::getline(ss, part, ','))
      if (!part.empty()) out.push_back(part);
  }
  return out;
}

std::ofstream open_output(const std::string& path, const char* what) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, 0, std::string("cannot write the ") + what + " file");
  return out;
}

// ---------------------------------------------------------------- check bounds

struct BoundsOptions {
  std::vector<std::string> families, checkers;
  std::string sizes;
  int seeds = 3;
  bool quick = false, json = false, progress = false;
  std::string csv, plot;
  double max_seconds = 0;
  UnitCliOptions units;
};

// What decides the units of a `check bounds` sweep and their runs (a units file's "sweep").
nlohmann::json bounds_settings(const checkers::SweepOptions& s) {
  return {{"command", "check bounds"}, {"families", s.families}, {"checkers", s.checkers},
          {"min_size", s.min_size ? nlohmann::json(*s.min_size) : nlohmann::json()},
          {"max_size", s.max_size ? nlohmann::json(*s.max_size) : nlohmann::json()},
          {"seeds", s.seeds}, {"quick", s.quick}, {"max_seconds", s.limits.max_seconds}};
}

int run_bounds(const BoundsOptions& o) {
  checkers::SweepOptions s;
  s.families = split_list(o.families);
  s.checkers = split_list(o.checkers);
  if (!o.sizes.empty()) {
    const auto [lo, hi] = parse_sizes(o.sizes);
    s.min_size = lo, s.max_size = hi;
  }
  s.seeds = o.seeds;
  s.quick = o.quick;
  s.limits.max_seconds = o.max_seconds;
  if (o.progress)
    s.progress = [](const std::string& c, const std::string& f, int size) {
      // one write per line: with --jobs, children report at once
      std::cerr << ("check bounds: " + c + " " + f + " size " + std::to_string(size) + "\n");
    };
  const auto found = run_units(
      [&] { return checkers::run_bounds(s, experiments::unit_map(o.units.options(), "check bounds", bounds_settings(s))); });
  if (!found) return exit_ok;
  const std::vector<checkers::CheckerReport>& reports = *found;
  bool holds = true;
  for (const auto& r : reports) holds = holds && r.holds;

  if (!o.csv.empty()) {
    auto out = open_output(o.csv, "CSV");
    out << "checker,family,size,seed,strategy,width,height,free_cells,particles,x,observed,bound,ratio,valid,holds\n";
    for (const auto& r : reports)
      for (const auto& run : r.runs)
        out << r.name << ',' << run.family << ',' << run.size << ',' << run.seed << ',' << run.strategy << ','
            << run.width << ',' << run.height << ',' << run.free_cells << ',' << run.particles << ','
            << fmt::format("{:.17g},{:.17g},{:.17g},{:.6g}", run.x, run.observed, run.bound, run.ratio) << ','
            << (run.valid ? "true" : "false") << ',' << (run.holds ? "true" : "false") << '\n';
  }
  if (!o.plot.empty()) {
    for (const auto& r : reports) {
      if (r.runs.empty()) continue;
      checkers::plot_report(r, reports.size() == 1 ? o.plot : checkers::plot_path_for(o.plot, r.name));
    }
  }

  if (o.json) {
    const nlohmann::json j = checkers::bounds_json(reports, s);
    print_json(j);
  } else {
    for (const auto& r : reports) {
      std::cout << fmt::format("{} ({}): {}\n", r.name, r.theorem, r.bound);
      std::cout << fmt::format("  holds: {}   runs: {}   max observed/bound: {:.3g}", r.holds ? "yes" : "NO",
                               r.runs.size(), r.max_ratio);
      if (r.fit.valid)
        std::cout << fmt::format("   exponent: {:.2f} [{:.2f}, {:.2f}] (bound {:g})", r.fit.slope, r.fit.ci_low,
                                 r.fit.ci_high, r.bound_exponent);
      std::cout << "\n";
      for (const auto& g : r.families) {
        std::cout << fmt::format("    {:<14} runs {:>4}  x {:>8.4g}..{:<8.4g} max ratio {:<9.3g}", g.family, g.runs,
                                 g.x_min, g.x_max, g.max_ratio);
        if (g.fit.valid)
          std::cout << fmt::format(" exponent {:.2f} [{:.2f}, {:.2f}]", g.fit.slope, g.fit.ci_low, g.fit.ci_high);
        if (g.exceeds_bound_exponent) std::cout << "  GROWS FASTER THAN x^" << fmt::format("{:g}", r.bound_exponent);
        std::cout << "\n";
      }
      if (!r.note.empty()) std::cout << "  note: " << r.note << "\n";
    }
    std::cout << (holds ? "every bound holds\n" : "A BOUND DOES NOT HOLD\n");
  }
  if (!holds) {
    for (const auto& r : reports)
      for (const auto& run : r.runs)
        if (!run.holds) {
          std::cerr << fmt::format("{}: {} size {} seed {} {}: {}\n", r.name, run.family, run.size, run.seed,
                                   run.strategy, run.note)
                    << run.world_tilt;
          return exit_bad_input;
        }
  }
  return exit_ok;
}

// ---------------------------------------------------------------- check worst

struct WorstCliOptions {
  std::string objective = "collect_ab";
  std::string strategy = "connect_to_first";
  std::string sizes = "3..6";
  int iterations = 1000;
  std::uint64_t seed = 1;
  double exponent = 3;
  std::string save, csv, plot;
  bool json = false;
  UnitCliOptions units;
  Limits limits;
};

// What decides the units of a `check worst` sweep and their results (a units file's "sweep").
nlohmann::json worst_settings(const WorstCliOptions& o, int lo, int hi) {
  return {{"command", "check worst"}, {"objective", o.objective}, {"strategy", o.strategy}, {"min_side", lo},
          {"max_side", hi}, {"iterations", o.iterations}, {"seed", o.seed}, {"exponent", o.exponent},
          {"max_nodes", o.limits.max_nodes}, {"max_seconds", o.limits.max_seconds}};
}

int run_worst(const WorstCliOptions& o) {
  const auto objective = checkers::parse_worst_objective(o.objective);
  if (!objective) throw InputError("--objective", 0, 0, "unknown objective '" + o.objective + "'");
  const auto strategy = plan::parse_pair_strategy(o.strategy);
  if (!strategy) throw InputError("--strategy", 0, 0, "unknown pair strategy '" + o.strategy + "'");
  const auto [lo, hi] = parse_sizes(o.sizes);
  checkers::WorstOptions w;
  w.objective = *objective;
  w.strategy = *strategy;
  w.exponent = o.exponent;
  w.iterations = o.iterations;
  w.seed = o.seed;
  w.limits = o.limits;
  const auto found = run_units([&] {
    return checkers::run_worst(w, lo, hi, experiments::unit_map(o.units.options(), "check worst", worst_settings(o, lo, hi)));
  });
  if (!found) return exit_ok;
  const checkers::WorstSweep& sweep = *found;
  if (!o.save.empty()) std::filesystem::create_directories(o.save);
  struct Row {
    int side;
    std::int64_t n, free_cells;
    std::uint64_t commands;
    double score;
    bool valid, optimal;
    std::string file;
  };
  std::vector<Row> rows;
  for (const auto& [side, r] : sweep.rows) {
    Row row{side, static_cast<std::int64_t>(side) * side, r.free_cells, r.commands, r.score, r.valid, r.optimal, ""};
    if (!o.save.empty()) {
      std::string name = std::string(checkers::to_string(*objective));
      if (*objective == checkers::WorstObjective::CollectAbSwarm || *objective == checkers::WorstObjective::CollectAbPair)
        name += "_" + o.strategy;
      row.file = (std::filesystem::path(o.save) / fmt::format("{}_{}x{}.tilt", name, side, side)).string();
      io::write_world(r.world, row.file);
    }
    rows.push_back(row);
  }
  const auto& fit = sweep.fit;
  if (!o.csv.empty()) {
    auto out = open_output(o.csv, "CSV");
    out << "objective,strategy,side,n,free_cells,commands,score,cerny,cubic,valid,optimal,file\n";
    for (const auto& r : rows) {
      const double f = static_cast<double>(r.free_cells);
      out << o.objective << ',' << o.strategy << ',' << r.side << ',' << r.n << ',' << r.free_cells << ','
          << r.commands << ',' << fmt::format("{:.6g}", r.score) << ',' << (f - 1) * (f - 1) << ','
          << (f * f * f - f) / 6 << ',' << (r.valid ? "true" : "false") << ',' << (r.optimal ? "true" : "false")
          << ',' << r.file << '\n';
    }
  }
  if (!o.plot.empty() && !rows.empty()) {
    render::Plot p(720, 480);
    p.set_title("worst case found: " + o.objective + (o.objective.rfind("collect_ab", 0) == 0 ? " (" + o.strategy + ")" : ""));
    p.set_x_label("n = width x height");
    p.set_y_label("commands");
    p.set_log_x(true);
    p.set_log_y(true);
    std::vector<double> nx, worst, cerny, cube;
    for (const auto& r : rows) {
      const double f = static_cast<double>(r.free_cells);
      nx.push_back(static_cast<double>(r.n));
      worst.push_back(static_cast<double>(r.commands));
      cerny.push_back((f - 1) * (f - 1));
      cube.push_back(static_cast<double>(r.n) * r.n * r.n);
    }
    p.add_series("worst found", nx, worst, render::SeriesStyle::LineMarkers);
    p.add_series("Cerny (F-1)^2", nx, cerny, render::SeriesStyle::Dashed);
    p.add_series("Theorem 1 bound n^3", nx, cube, render::SeriesStyle::Dashed);
    p.save(o.plot);
  }
  if (o.json) {
    nlohmann::json j = checkers::worst_json(sweep);
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (!rows[k].file.empty()) j["worlds"][k]["file"] = rows[k].file;
    print_json(j);
  } else {
    std::cout << fmt::format("worst-case search: {}{}, {} iterations per size, seed {}\n", o.objective,
                             o.objective.rfind("collect_ab", 0) == 0 ? " (" + o.strategy + ")" : "", o.iterations, o.seed);
    std::cout << " side     n     F  commands   commands/n^k  (F-1)^2  (F^3-F)/6  valid\n";
    for (const auto& r : rows) {
      const double f = static_cast<double>(r.free_cells);
      std::cout << fmt::format("{:>5} {:>5} {:>5} {:>9} {:>14.4g} {:>8.0f} {:>10.0f}  {}{}\n", r.side, r.n, r.free_cells,
                               r.commands, r.score, (f - 1) * (f - 1), (f * f * f - f) / 6, r.valid ? "yes" : "NO",
                               r.optimal ? "" : " (not proven optimal)");
    }
    if (fit.valid)
      std::cout << fmt::format("growth of the worst found: exponent {:.2f} [{:.2f}, {:.2f}] in n (Theorem 1: 3)\n",
                               fit.slope, fit.ci_low, fit.ci_high);
  }
  for (const auto& r : rows)
    if (!r.valid) return exit_internal;  // a plan that failed validation is a bug
  return exit_ok;
}

}  // namespace

void add_check(CLI::App& app, Runner& run) {
  auto* check = app.add_subcommand("check", "Check the paper's bounds on generated worlds, or search for worst cases");
  check->require_subcommand(1);

  auto b = std::make_shared<BoundsOptions>();
  auto* bounds = check->add_subcommand("bounds", "Run the bound checkers (Theorems 1-4, Corollaries 5-6) over world families");
  bounds->add_option("--family", b->families, "Families to sweep (repeat or comma-separate; default: each checker's own)");
  bounds->add_option("--checker", b->checkers, "Checkers to run (repeat or comma-separate; default: all): " + checkers::checker_list());
  bounds->add_option("--sizes", b->sizes,
                     "Family size range A..B (the family's own parameter; default per family; families with odd sides "
                     "only, such as filled_square, skip the even sizes)");
  bounds->add_option("--seeds", b->seeds, "Seeds per size")->check(integer_in(1, 1000))->capture_default_str();
  bounds->add_flag("--quick", b->quick, "Small sizes only (seconds to a minute; part of the test suite)");
  bounds->add_option("--csv", b->csv, "Write every run as a CSV row to FILE");
  bounds->add_option("--plot", b->plot, "Log-log growth plots: FILE.svg|png (one per checker, FILE_<checker>.svg)");
  bounds->add_option("--max-seconds", b->max_seconds, "Time limit per planner run (0 = none; stopped runs are skipped)")
      ->check(real_in(0, max_seconds_option));
  add_unit_options(bounds, b->units, "Units (a family at one size, all its checkers) at once, each in its own process");
  bounds->add_flag("--progress", b->progress, "Report progress on stderr");
  bounds->add_flag("--json", b->json, "Print one JSON object");
  bounds->callback([b, &run] { run = [b] { return run_bounds(*b); }; });

  auto w = std::make_shared<WorstCliOptions>();
  auto* worst = check->add_subcommand("worst", "Local search for the worlds (square boxes) that need the most commands");
  worst->add_option("--objective", w->objective, "collect_ab | collect_ab_pair | best_heuristic | exact")
      ->check(CLI::IsMember({"collect_ab", "collect_ab_pair", "best_heuristic", "exact"}))
      ->capture_default_str();
  worst->add_option("--strategy", w->strategy, "Pair rule for collect_ab objectives (closest, furthest, connect_to_first, "
                                                "random, first_to_last)")
      ->capture_default_str();
  worst->add_option("--sizes", w->sizes, "Box sides A..B (square boxes)")->capture_default_str();
  worst->add_option("--iterations", w->iterations, "Cell flips proposed per size")
      ->check(integer_in(0, 10000000))
      ->capture_default_str();
  worst->add_option("--seed", w->seed, "Random seed")->check(integer_in(0, std::numeric_limits<std::uint64_t>::max()))->capture_default_str();
  worst->add_option("--exponent", w->exponent, "k in the score commands / n^k")->check(real_in(0, 10))->capture_default_str();
  worst->add_option("--save", w->save, "Save the worst world of each size as DIR/<objective>_<W>x<H>.tilt");
  worst->add_option("--csv", w->csv, "Write one CSV row per size to FILE");
  worst->add_option("--plot", w->plot, "Log-log plot of the worst found against n, with (F-1)^2 and n^3");
  worst->add_option("--max-nodes", w->limits.max_nodes, "Per evaluation: node limit (exact objective)")
      ->check(integer_in(0, std::numeric_limits<std::uint64_t>::max()));
  worst->add_option("--max-seconds", w->limits.max_seconds, "Per evaluation: time limit")->check(real_in(0, max_seconds_option));
  add_unit_options(worst, w->units, "Units (box sides) searched at once, each in its own process (the same answer for a seed)");
  worst->add_flag("--json", w->json, "Print one JSON object");
  worst->callback([w, &run] { run = [w] { return run_worst(*w); }; });
}

}  // namespace tilt::cli
