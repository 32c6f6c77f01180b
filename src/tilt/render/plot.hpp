#pragma once
// Plots drawn with the same cairo library as the worlds: line and scatter series over
// linear or logarithmic axes, with nice ticks, axis labels, a title and a legend. Used for
// the paper's figures (unique positions against commands, optimal against greedy, nodes
// against free cells) and by the bound checkers (log-log growth plots).
//
//   tilt::render::Plot p;
//   p.set_title("nodes against free cells");
//   p.set_log_y(true);
//   p.add_series("tiltlab", xs, ys, tilt::render::SeriesStyle::LineMarkers);
//   p.save("nodes.svg");   // .svg, .png or .pdf
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tilt/render/color.hpp"

namespace tilt::render {

/// How a series is drawn.
enum class SeriesStyle {
  Line,         ///< a polyline through the points in the given order
  Scatter,      ///< markers only
  LineMarkers,  ///< polyline plus markers
  Dashed        ///< a dashed polyline (reference curves such as y = c x^3)
};

/// Marker shapes for scatter series.
enum class Marker { Circle, Square, Triangle, Diamond, Cross };

/// Where the legend box goes (inside the plotting area).
enum class LegendPosition { TopLeft, TopRight, BottomLeft, BottomRight, None };

/// One data series.
struct Series {
  std::string name;            ///< legend text (empty: not listed in the legend)
  std::vector<double> xs, ys;  ///< same length
  SeriesStyle style = SeriesStyle::Line;
  std::optional<Rgb> color;    ///< default: palette(index)
  std::optional<Marker> marker;///< default: cycles with the index
  double line_width = 1.6;
};

/// A 2D plot with any number of series; saved as SVG, PNG or PDF by extension.
class Plot {
 public:
  /// A plot of width x height units (pixels for PNG, points for SVG/PDF).
  explicit Plot(double width = 640, double height = 420) : width_(width), height_(height) {}

  /// Title drawn above the plotting area.
  void set_title(std::string t) { title_ = std::move(t); }
  /// Label of the x axis.
  void set_x_label(std::string l) { x_label_ = std::move(l); }
  /// Label of the y axis.
  void set_y_label(std::string l) { y_label_ = std::move(l); }
  /// Logarithmic x axis (base 10); points with x <= 0 are skipped.
  void set_log_x(bool on = true) { log_x_ = on; }
  /// Logarithmic y axis (base 10); points with y <= 0 are skipped.
  void set_log_y(bool on = true) { log_y_ = on; }
  /// Fixes the x range (data coordinates); otherwise it fits the data.
  void set_x_range(double lo, double hi) { x_range_ = {lo, hi}; }
  /// Fixes the y range (data coordinates); otherwise it fits the data.
  void set_y_range(double lo, double hi) { y_range_ = {lo, hi}; }
  /// Replaces the automatic x ticks by labelled positions (e.g. map names).
  void set_x_tick_labels(std::vector<std::pair<double, std::string>> ticks) { x_ticks_ = std::move(ticks); }
  /// Legend placement (default top left).
  void set_legend(LegendPosition p) { legend_ = p; }
  /// Draws a light grid at the major ticks (default on).
  void set_grid(bool on) { grid_ = on; }

  /// Adds a series; throws std::invalid_argument when xs and ys differ in length.
  Series& add_series(std::string name, std::vector<double> xs, std::vector<double> ys,
                     SeriesStyle style = SeriesStyle::Line);
  /// The series added so far.
  const std::vector<Series>& series() const { return series_; }

  /// Draws the plot to `path` (.svg, .png, .pdf); throws tilt::InputError when the file
  /// cannot be written or the extension is unknown.
  void save(const std::string& path) const;

  /// Plot width in units.
  double width() const { return width_; }
  /// Plot height in units.
  double height() const { return height_; }

 private:
  double width_, height_;
  std::string title_, x_label_, y_label_;
  bool log_x_ = false, log_y_ = false, grid_ = true;
  std::optional<std::pair<double, double>> x_range_, y_range_;
  std::vector<std::pair<double, std::string>> x_ticks_;
  LegendPosition legend_ = LegendPosition::TopLeft;
  std::vector<Series> series_;
};

/// Tick positions for an axis over [lo, hi]: "nice" steps (1, 2, 5 x 10^k) on a linear
/// axis, powers of ten (plus 2 and 5 multiples over short ranges) on a log axis. Exposed
/// for tests.
std::vector<double> axis_ticks(double lo, double hi, bool log_scale);

/// Short tick label: plain numbers ("0.5", "20", "15000") below 10^5, exponent form
/// ("1e5", "2.5e-4") for very large or very small magnitudes.
std::string tick_label(double v, bool log_scale);

}  // namespace tilt::render
