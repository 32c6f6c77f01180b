#pragma once
// `tiltlab bench report`: a sweep's rows summed up per algorithm (runs, solved, proven
// optimal, failed, mean ratio of its plan lengths to the best length known for the same
// problem, median time) and three plots drawn with tiltlab's own plotting: the Dolan–Moré
// performance profile over time, the length ratio to the best per world, and time against
// free cells on log–log axes. A *problem* is one world under one model, particle kind and
// seed; its best known length is the shortest verified plan any algorithm found for it.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tilt::experiments {

/// One algorithm's line of the table.
struct AlgorithmSummary {
  std::string algorithm;
  std::size_t runs = 0;
  std::size_t solved = 0;   ///< status found with a verified plan
  std::size_t optimal = 0;  ///< of those, proven shortest
  std::size_t failed = 0;   ///< status error or crashed
  double mean_ratio = 0;    ///< mean of length / best known length over its solved runs (NaN: none)
  double median_seconds = 0;///< over all its runs that ran (NaN: none)
};

/// The table, algorithms in the order they first appear in the rows.
std::vector<AlgorithmSummary> summarize(const std::vector<nlohmann::json>& rows);

/// The table as aligned text, one algorithm per line under a header.
std::string format_summary(const std::vector<AlgorithmSummary>& table);

/// The paths of the three plots for `prefix` (PREFIX.profile.png, PREFIX.ratio.png, PREFIX.time.png).
std::vector<std::string> report_plot_paths(const std::string& prefix);
/// Draws the three plots (see the header comment) to report_plot_paths(prefix).
void draw_report_plots(const std::vector<nlohmann::json>& rows, const std::string& prefix);

}  // namespace tilt::experiments
