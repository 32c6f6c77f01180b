#include "checkers/bound_plot.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "tilt/render/plot.hpp"

namespace tilt::checkers {

std::string plot_path_for(const std::string& path, const std::string& name) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + "_" + name;
  return path.substr(0, dot) + "_" + name + path.substr(dot);
}

void plot_report(const CheckerReport& report, const std::string& path) {
  render::Plot p(720, 480);
  p.set_title(report.theorem + ": " + report.bound);
  p.set_x_label(report.x_label);
  p.set_y_label(report.y_label);
  p.set_log_x(true);
  p.set_log_y(true);
  p.set_legend(render::LegendPosition::TopLeft);
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> by_family;
  std::vector<std::pair<double, double>> bound;
  for (const auto& r : report.runs) {
    by_family[r.family].first.push_back(r.x);
    by_family[r.family].second.push_back(r.observed);
    bound.emplace_back(r.x, r.bound);
  }
  for (auto& [family, xy] : by_family) p.add_series(family, xy.first, xy.second, render::SeriesStyle::Scatter);
  if (report.fit.valid && !report.runs.empty()) {
    double lo = INFINITY, hi = 0;
    for (const auto& r : report.runs)
      if (r.x > 0) lo = std::min(lo, r.x), hi = std::max(hi, r.x);
    std::vector<double> xs, ys;
    for (int k = 0; k <= 20; ++k) {
      const double x = lo * std::pow(hi / lo, k / 20.0);
      xs.push_back(x);
      ys.push_back(std::exp(report.fit.intercept) * std::pow(x, report.fit.slope));
    }
    char name[96];
    std::snprintf(name, sizeof name, "fit: slope %.2f [%.2f, %.2f]", report.fit.slope, report.fit.ci_low,
                  report.fit.ci_high);
    auto& s = p.add_series(name, xs, ys, render::SeriesStyle::Line);
    s.color = render::Rgb{0, 0, 0};
  }
  if (!bound.empty()) {
    std::sort(bound.begin(), bound.end());
    // the upper envelope of the per-run bounds, so the line stays monotone
    std::vector<double> xs, ys;
    for (const auto& [x, b] : bound) {
      if (!xs.empty() && xs.back() == x) {
        ys.back() = std::max(ys.back(), b);
        continue;
      }
      xs.push_back(x), ys.push_back(b);
    }
    auto& s = p.add_series("bound: " + report.bound.substr(report.bound.find("<=") == std::string::npos ? 0 : report.bound.find("<=")),
                           xs, ys, render::SeriesStyle::Dashed);
    s.color = render::Rgb{0.8, 0.1, 0.1};
  }
  p.save(path);
}

}  // namespace tilt::checkers
