#pragma once
// Growth statistics for the bound checkers: least-squares fit of log y = a·log x + b
// (natural logs) with a 95% confidence interval for the slope a from its standard error
// and Student's t quantile. The fitted slope is the "measured exponent" compared with a
// theorem's exponent (3 for O(n^3), 1 for O(m·D), 1.5 for O(m^{3/2})).
#include <cstddef>
#include <vector>

namespace tilt::checkers {

/// A fitted log-log line.
struct LogLogFit {
  std::size_t points = 0;  ///< points used (x > 0 and y > 0)
  double slope = 0;        ///< fitted exponent a
  double intercept = 0;    ///< b in log y = a log x + b
  double ci_low = 0;       ///< 95% confidence interval of the slope (equal to slope when < 3 points)
  double ci_high = 0;
  bool valid = false;      ///< at least two points with distinct x
};

/// Fits log y = a log x + b over the points with x > 0 and y > 0.
LogLogFit fit_log_log(const std::vector<double>& xs, const std::vector<double>& ys);

/// Two-sided 95% Student t quantile t_{0.975, df} (df >= 1).
double student_t_975(std::size_t df);

}  // namespace tilt::checkers
