#include "checkers/bound_stats.hpp"

#include <cmath>

namespace tilt::checkers {

double student_t_975(std::size_t df) {
  static const double table[] = {0,      12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201,  2.179,  2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080,
                                 2.074,  2.069,  2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df == 0) return INFINITY;
  if (df <= 30) return table[df];
  // Cornish-Fisher style expansion around the normal quantile; < 1e-3 off for df > 30.
  const double z = 1.959964, v = static_cast<double>(df);
  return z + (z * z * z + z) / (4 * v) + (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * v * v);
}

LogLogFit fit_log_log(const std::vector<double>& xs, const std::vector<double>& ys) {
  LogLogFit f;
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i)
    if (xs[i] > 0 && ys[i] > 0) lx.push_back(std::log(xs[i])), ly.push_back(std::log(ys[i]));
  f.points = lx.size();
  if (f.points < 2) return f;
  const double n = static_cast<double>(f.points);
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) mx += lx[i], my += ly[i];
  mx /= n, my /= n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) sxx += (lx[i] - mx) * (lx[i] - mx), sxy += (lx[i] - mx) * (ly[i] - my);
  if (sxx <= 1e-12) return f;
  f.valid = true;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.ci_low = f.ci_high = f.slope;
  if (f.points >= 3) {
    double sse = 0;
    for (std::size_t i = 0; i < lx.size(); ++i) {
      const double r = ly[i] - (f.intercept + f.slope * lx[i]);
      sse += r * r;
    }
    const double se = std::sqrt(sse / (n - 2) / sxx);
    const double t = student_t_975(f.points - 2);
    f.ci_low = f.slope - t * se;
    f.ci_high = f.slope + t * se;
  }
  return f;
}

}  // namespace tilt::checkers
