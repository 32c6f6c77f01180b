// Tables and plots of a sweep's rows (bench_report.hpp).
#include "tilt/experiments/bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <numeric>

#include "tilt/render/plot.hpp"

namespace tilt::experiments {
namespace {

using nlohmann::json;

std::string text(const json& row, const char* key) {
  const auto it = row.find(key);
  return it != row.end() && it->is_string() ? it->get<std::string>() : std::string();
}

bool solved(const json& row) {
  return text(row, "status") == "found" && row.value("verified", json(false)) == json(true) && row.value("length", json()).is_number();
}

// The problem a row answers: one world under one model, particle kind and seed.
std::string problem(const json& row) {
  return text(row, "world") + '\x1f' + text(row, "world_hash") + '\x1f' + text(row, "model") + '\x1f' + text(row, "particles") +
         '\x1f' + row.value("seed", json(nullptr)).dump();
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::vector<std::string> algorithms_of(const std::vector<json>& rows) {
  std::vector<std::string> out;
  for (const auto& r : rows)
    if (std::find(out.begin(), out.end(), text(r, "algorithm")) == out.end()) out.push_back(text(r, "algorithm"));
  return out;
}

std::map<std::string, double> best_lengths(const std::vector<json>& rows) {
  std::map<std::string, double> best;
  for (const auto& r : rows) {
    if (!solved(r)) continue;
    const double len = r["length"].get<double>();
    const auto [it, inserted] = best.emplace(problem(r), len);
    if (!inserted) it->second = std::min(it->second, len);
  }
  return best;
}

// length / best; an empty plan (already collected) is as good as the best.
double ratio(double length, double best) { return best > 0 ? length / best : (length > 0 ? length : 1.0); }

// "becker_map07.map" -> "becker_map07"; family names stay as they are.
std::string short_name(const std::string& world) {
  if (world.find(':') != std::string::npos && !std::filesystem::exists(world)) return world;
  return std::filesystem::path(world).stem().string();
}

}  // namespace

std::vector<AlgorithmSummary> summarize(const std::vector<json>& rows) {
  const auto best = best_lengths(rows);
  std::vector<AlgorithmSummary> table;
  for (const auto& a : algorithms_of(rows)) {
    AlgorithmSummary s;
    s.algorithm = a;
    std::vector<double> ratios, seconds;
    for (const auto& r : rows) {
      if (text(r, "algorithm") != a) continue;
      ++s.runs;
      const std::string status = text(r, "status");
      if (status == "error" || status == "crashed") ++s.failed;
      else if (r.value("seconds", json()).is_number()) seconds.push_back(r["seconds"].get<double>());
      if (!solved(r)) continue;
      ++s.solved;
      if (r.value("optimal", json(false)) == json(true)) ++s.optimal;
      ratios.push_back(ratio(r["length"].get<double>(), best.at(problem(r))));
    }
    s.mean_ratio = ratios.empty() ? std::numeric_limits<double>::quiet_NaN()
                                  : std::accumulate(ratios.begin(), ratios.end(), 0.0) / static_cast<double>(ratios.size());
    s.median_seconds = median(seconds);
    table.push_back(s);
  }
  return table;
}

std::string format_summary(const std::vector<AlgorithmSummary>& table) {
  std::size_t width = 9;
  for (const auto& s : table) width = std::max(width, s.algorithm.size());
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-*s %6s %7s %8s %7s %11s %12s\n", static_cast<int>(width), "algorithm", "runs", "solved",
                "optimal", "failed", "mean_ratio", "median_time");
  out += buf;
  for (const auto& s : table) {
    char ratio_text[32], time_text[32];
    if (std::isnan(s.mean_ratio)) std::snprintf(ratio_text, sizeof ratio_text, "-");
    else std::snprintf(ratio_text, sizeof ratio_text, "%.3f", s.mean_ratio);
    if (std::isnan(s.median_seconds)) std::snprintf(time_text, sizeof time_text, "-");
    else std::snprintf(time_text, sizeof time_text, "%.3g s", s.median_seconds);
    std::snprintf(buf, sizeof buf, "%-*s %6zu %7zu %8zu %7zu %11s %12s\n", static_cast<int>(width), s.algorithm.c_str(), s.runs,
                  s.solved, s.optimal, s.failed, ratio_text, time_text);
    out += buf;
  }
  return out;
}

std::vector<std::string> report_plot_paths(const std::string& prefix) {
  return {prefix + ".profile.png", prefix + ".ratio.png", prefix + ".time.png"};
}

void draw_report_plots(const std::vector<json>& rows, const std::string& prefix) {
  const auto paths = report_plot_paths(prefix);
  const auto algorithms = algorithms_of(rows);
  const auto best = best_lengths(rows);
  constexpr double min_seconds = 1e-6;  // a run timed at 0 s counts as 1 µs

  // Dolan–Moré performance profile over time: for each algorithm, the fraction of problems
  // it solved within a factor tau of the fastest algorithm on that problem.
  {
    std::map<std::string, double> fastest;
    std::vector<std::string> problems;
    for (const auto& r : rows) {
      const auto p = problem(r);
      if (std::find(problems.begin(), problems.end(), p) == problems.end()) problems.push_back(p);
      if (!solved(r)) continue;
      const double t = std::max(min_seconds, r["seconds"].get<double>());
      const auto [it, inserted] = fastest.emplace(p, t);
      if (!inserted) it->second = std::min(it->second, t);
    }
    render::Plot plot(720, 460);
    plot.set_title("Performance profile (Dolan-More) over " + std::to_string(problems.size()) + " problems");
    plot.set_x_label("tau: time within this factor of the fastest algorithm's");
    plot.set_y_label("fraction of problems solved");
    plot.set_log_x(true);
    plot.set_legend(render::LegendPosition::BottomRight);
    double tau_max = 2;
    std::map<std::string, std::vector<double>> ratios;
    for (const auto& r : rows) {
      if (!solved(r)) continue;
      const double t = std::max(min_seconds, r["seconds"].get<double>());
      const double q = t / fastest.at(problem(r));
      ratios[text(r, "algorithm")].push_back(q);
      tau_max = std::max(tau_max, q * 1.5);
    }
    const double n = static_cast<double>(std::max<std::size_t>(1, problems.size()));
    for (std::size_t s = 0; s < algorithms.size(); ++s) {
      auto& q = ratios[algorithms[s]];
      std::sort(q.begin(), q.end());
      std::vector<double> xs{1}, ys{0};
      for (std::size_t k = 0; k < q.size(); ++k) {  // a step up at each ratio
        xs.push_back(q[k]);
        ys.push_back(ys.back());
        xs.push_back(q[k]);
        ys.push_back(static_cast<double>(k + 1) / n);
      }
      xs.push_back(tau_max);
      ys.push_back(ys.back());
      // Earlier algorithms drawn wider, so that equal profiles stay visible under later ones.
      plot.add_series(algorithms[s], xs, ys, render::SeriesStyle::Line).line_width =
          1.6 + 1.1 * static_cast<double>(algorithms.size() - 1 - s);
    }
    plot.set_x_range(1, tau_max);
    plot.set_y_range(0, 1.05);
    plot.save(paths[0]);
  }

  // Length ratio to the best known length, per world (worlds ordered by free cells).
  {
    std::vector<std::pair<std::int64_t, std::string>> worlds;
    for (const auto& r : rows) {
      const std::pair<std::int64_t, std::string> w{r.value("cells", json(0)).is_number() ? r["cells"].get<std::int64_t>() : 0,
                                                   text(r, "world")};
      if (std::find(worlds.begin(), worlds.end(), w) == worlds.end()) worlds.push_back(w);
    }
    std::sort(worlds.begin(), worlds.end());
    std::map<std::string, double> position;
    std::vector<std::pair<double, std::string>> ticks;
    for (std::size_t k = 0; k < worlds.size(); ++k) {
      position[worlds[k].second] = static_cast<double>(k + 1);
      ticks.emplace_back(static_cast<double>(k + 1), short_name(worlds[k].second));
    }
    render::Plot plot(std::max(720.0, 26.0 * static_cast<double>(worlds.size()) + 160), 460);
    plot.set_title("Plan length / best known length, per world (by free cells)");
    plot.set_y_label("length ratio to the best (1 = best)");
    plot.set_x_label(std::string(worlds.size() <= 60 ? "world" : "world number, by free cells") +
                     " (no marker: the algorithm found no plan)");
    if (worlds.size() <= 60) plot.set_x_tick_labels(ticks);
    plot.set_legend(render::LegendPosition::TopLeft);
    double top = 1.1;
    // Algorithms side by side within a world's slot, so equal ratios do not hide each other.
    const double spread = algorithms.size() > 1 ? 0.5 : 0;
    for (std::size_t a = 0; a < algorithms.size(); ++a) {
      std::vector<double> xs, ys;
      const double offset = algorithms.size() > 1 ? spread * (static_cast<double>(a) / static_cast<double>(algorithms.size() - 1) - 0.5) : 0;
      for (const auto& r : rows) {
        if (text(r, "algorithm") != algorithms[a] || !solved(r)) continue;
        xs.push_back(position[text(r, "world")] + offset);
        ys.push_back(ratio(r["length"].get<double>(), best.at(problem(r))));
        top = std::max(top, ys.back() * 1.08);
      }
      plot.add_series(algorithms[a], xs, ys, render::SeriesStyle::Scatter);
    }
    plot.set_y_range(0.95, top);
    if (worlds.size() > 60) plot.set_x_range(0, static_cast<double>(worlds.size()) + 1);
    plot.save(paths[1]);
  }

  // Time against free cells, log-log.
  {
    render::Plot plot(720, 460);
    plot.set_title("Time against free cells (every run that ran)");
    plot.set_x_label("free cells");
    plot.set_y_label("seconds");
    plot.set_log_x(true);
    plot.set_log_y(true);
    plot.set_legend(render::LegendPosition::TopLeft);
    for (const auto& a : algorithms) {
      std::vector<double> xs, ys;
      for (const auto& r : rows) {
        if (text(r, "algorithm") != a || !r.value("seconds", json()).is_number() || !r.value("cells", json()).is_number()) continue;
        const std::string status = text(r, "status");
        if (status == "error" || status == "crashed") continue;
        xs.push_back(r["cells"].get<double>());
        ys.push_back(std::max(min_seconds, r["seconds"].get<double>()));
      }
      plot.add_series(a, xs, ys, render::SeriesStyle::Scatter);
    }
    plot.save(paths[2]);
  }
}

}  // namespace tilt::experiments
