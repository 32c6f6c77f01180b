// Plot drawing: axis ranges and ticks, grid, series (polyline / markers), legend, labels.
#include "tilt/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "tilt/render/detail/canvas.hpp"

namespace tilt::render {

using detail::draw_text;
using detail::HAlign;
using detail::set_color;
using detail::text_width;
using detail::VAlign;

Series& Plot::add_series(std::string name, std::vector<double> xs, std::vector<double> ys,
                         SeriesStyle style) {
  if (xs.size() != ys.size()) throw std::invalid_argument("Plot::add_series: xs and ys differ in length");
  Series s;
  s.name = std::move(name);
  s.xs = std::move(xs);
  s.ys = std::move(ys);
  s.style = style;
  series_.push_back(std::move(s));
  return series_.back();
}

std::vector<double> axis_ticks(double lo, double hi, bool log_scale) {
  std::vector<double> out;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  if (log_scale) {  // lo, hi are decades (log10 values)
    int d0 = static_cast<int>(std::floor(lo + 1e-9)), d1 = static_cast<int>(std::ceil(hi - 1e-9));
    int decades = d1 - d0;
    int every = std::max(1, (decades + 7) / 8);
    for (int d = d0; d <= d1; ++d) {
      if ((d - d0) % every == 0 && d >= lo - 1e-9 && d <= hi + 1e-9) out.push_back(std::pow(10.0, d));
      if (decades <= 2)
        for (double m : {2.0, 5.0}) {
          double v = std::log10(m) + d;
          if (v >= lo - 1e-9 && v <= hi + 1e-9) out.push_back(m * std::pow(10.0, d));
        }
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  double raw = (hi - lo) / 6.0;
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  double first = std::ceil(lo / step - 1e-9) * step;
  for (double v = first; v <= hi + step * 1e-9; v += step) out.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return out;
}

std::string tick_label(double v, bool /*log_scale*/) {
  char buf[32];
  double a = std::abs(v);
  if (a != 0 && (a >= 1e5 || a < 1e-3)) {
    int e = static_cast<int>(std::floor(std::log10(a)));
    double m = v / std::pow(10.0, e);
    if (std::abs(m - std::round(m)) < 1e-9)
      std::snprintf(buf, sizeof buf, "%.0fe%d", m, e);
    else
      std::snprintf(buf, sizeof buf, "%.2ge%d", m, e);
  } else {
    std::snprintf(buf, sizeof buf, "%.6g", v);
  }
  return buf;
}

namespace {

struct Axis {
  bool log = false;
  double lo = 0, hi = 1;  // in transformed coordinates (log10 for log axes)
  double t(double v) const { return log ? std::log10(v) : v; }
  bool usable(double v) const { return std::isfinite(v) && (!log || v > 0); }
};

// Fits an axis to the data (or the fixed range), rounding outwards to ticks.
Axis fit_axis(bool log, const std::optional<std::pair<double, double>>& fixed, std::vector<double> values) {
  Axis a;
  a.log = log;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  if (fixed) {
    lo = fixed->first;
    hi = fixed->second;
    if (log && (lo <= 0 || hi <= 0)) {
      lo = 1;
      hi = 10;
    }
    a.lo = a.t(lo);
    a.hi = a.t(hi);
    if (!(a.hi > a.lo)) a.hi = a.lo + 1;
    return a;
  }
  for (double v : values)
    if (a.usable(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!std::isfinite(lo)) {
    lo = log ? 1 : 0;
    hi = log ? 10 : 1;
  }
  if (log) {
    a.lo = std::floor(std::log10(lo) + 1e-9);
    a.hi = std::ceil(std::log10(hi) - 1e-9);
    if (a.hi <= a.lo) a.hi = a.lo + 1;
    return a;
  }
  if (hi == lo) {
    double pad = lo == 0 ? 1 : std::abs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  double pad = (hi - lo) * 0.02;  // keep markers on the edge inside the frame
  if (lo != 0) lo -= pad;       // a zero minimum stays the axis origin
  hi += pad;
  auto ticks = axis_ticks(lo, hi, false);
  double step = ticks.size() >= 2 ? ticks[1] - ticks[0] : (hi - lo);
  a.lo = std::floor(lo / step + 1e-9) * step;
  a.hi = std::ceil(hi / step - 1e-9) * step;
  if (a.hi <= a.lo) a.hi = a.lo + step;
  return a;
}

void draw_marker(cairo_t* cr, Marker m, double x, double y, double r) {
  switch (m) {
    case Marker::Circle: cairo_new_sub_path(cr); cairo_arc(cr, x, y, r, 0, 2 * M_PI); cairo_fill(cr); break;
    case Marker::Square: cairo_rectangle(cr, x - r * 0.85, y - r * 0.85, r * 1.7, r * 1.7); cairo_fill(cr); break;
    case Marker::Triangle:
      cairo_move_to(cr, x, y - r * 1.1);
      cairo_line_to(cr, x + r, y + r * 0.8);
      cairo_line_to(cr, x - r, y + r * 0.8);
      cairo_close_path(cr);
      cairo_fill(cr);
      break;
    case Marker::Diamond:
      cairo_move_to(cr, x, y - r * 1.2);
      cairo_line_to(cr, x + r, y);
      cairo_line_to(cr, x, y + r * 1.2);
      cairo_line_to(cr, x - r, y);
      cairo_close_path(cr);
      cairo_fill(cr);
      break;
    case Marker::Cross:
      cairo_set_line_width(cr, 1.6);
      cairo_move_to(cr, x - r, y - r);
      cairo_line_to(cr, x + r, y + r);
      cairo_move_to(cr, x - r, y + r);
      cairo_line_to(cr, x + r, y - r);
      cairo_stroke(cr);
      break;
  }
}

Marker marker_of(const Series& s, std::size_t i) {
  if (s.marker) return *s.marker;
  static constexpr Marker order[] = {Marker::Circle, Marker::Square, Marker::Triangle, Marker::Diamond, Marker::Cross};
  return order[i % 5];
}

bool has_line(SeriesStyle s) { return s != SeriesStyle::Scatter; }
bool has_markers(SeriesStyle s) { return s == SeriesStyle::Scatter || s == SeriesStyle::LineMarkers; }

}  // namespace

void Plot::save(const std::string& path) const {
  detail::Canvas canvas(path, width_, height_);
  cairo_t* cr = canvas.cr();

  std::vector<double> all_x, all_y;
  for (const auto& s : series_) {
    all_x.insert(all_x.end(), s.xs.begin(), s.xs.end());
    all_y.insert(all_y.end(), s.ys.begin(), s.ys.end());
  }
  for (const auto& [x, label] : x_ticks_) all_x.push_back(x);
  Axis ax = fit_axis(log_x_, x_range_, all_x);
  Axis ay = fit_axis(log_y_, y_range_, all_y);
  if (!x_ticks_.empty() && !x_range_ && !log_x_) {  // categorical axis: half a slot of padding
    ax.lo = all_x.empty() ? 0 : *std::min_element(all_x.begin(), all_x.end()) - 0.5;
    ax.hi = all_x.empty() ? 1 : *std::max_element(all_x.begin(), all_x.end()) + 0.5;
  }

  std::vector<double> yt = axis_ticks(ay.lo, ay.hi, ay.log);
  std::vector<double> xt;
  if (x_ticks_.empty()) xt = axis_ticks(ax.lo, ax.hi, ax.log);

  const double tick_size = 11, label_size = 12.5, title_size = 14;
  double y_label_w = 0;
  for (double v : yt) y_label_w = std::max(y_label_w, text_width(cr, tick_label(v, ay.log), tick_size));
  double left = 10 + (y_label_.empty() ? 0 : label_size + 8) + y_label_w + 8;
  double right = width_ - 24;  // room for the last x tick label
  // A long title (the bound checkers' theorem and bound) wraps onto more lines instead of
  // running off the canvas.
  const detail::WrappedText title = detail::wrap_text(title_, title_size, true, width_ - 20);
  const double title_line = title.size * 1.25;
  double top = title.lines.empty() ? 14 : 14 + title_line * static_cast<double>(title.lines.size()) + 8;
  double x_tick_rot = 0;
  double x_tick_h = tick_size + 6;
  if (!x_ticks_.empty()) {  // rotate labelled ticks when they would overlap
    double maxw = 0;
    for (const auto& [x, label] : x_ticks_) maxw = std::max(maxw, text_width(cr, label, tick_size));
    double slot = (right - left) / std::max<std::size_t>(1, x_ticks_.size());
    if (maxw + 4 > slot) {
      x_tick_rot = -M_PI / 4;
      x_tick_h = maxw * 0.72 + tick_size;
    }
  }
  double bottom = height_ - 10 - (x_label_.empty() ? 0 : label_size + 8) - x_tick_h - 6;
  if (bottom - top < 40 || right - left < 40) {  // too small for the decorations: plot area only
    left = 4; right = width_ - 4; top = 4; bottom = height_ - 4;
  }
  auto px = [&](double v) { return left + (ax.t(v) - ax.lo) / (ax.hi - ax.lo) * (right - left); };
  auto py = [&](double v) { return bottom - (ay.t(v) - ay.lo) / (ay.hi - ay.lo) * (bottom - top); };

  // Frame, grid, ticks.
  cairo_set_line_width(cr, 1);
  const Rgb grid_c{0.88, 0.88, 0.88}, axis_c{0.2, 0.2, 0.2};
  auto in_x = [&](double t) { return t >= ax.lo - 1e-9 && t <= ax.hi + 1e-9; };
  auto in_y = [&](double t) { return t >= ay.lo - 1e-9 && t <= ay.hi + 1e-9; };
  if (grid_) {
    set_color(cr, grid_c);
    for (double v : yt)
      if (in_y(ay.t(v))) {
        cairo_move_to(cr, left, std::round(py(v)) + 0.5);
        cairo_line_to(cr, right, std::round(py(v)) + 0.5);
      }
    for (double v : xt)
      if (in_x(ax.t(v))) {
        cairo_move_to(cr, std::round(px(v)) + 0.5, top);
        cairo_line_to(cr, std::round(px(v)) + 0.5, bottom);
      }
    cairo_stroke(cr);
  }
  set_color(cr, axis_c);
  cairo_rectangle(cr, left + 0.5, top + 0.5, right - left, bottom - top);
  cairo_stroke(cr);
  for (double v : yt) {
    if (!in_y(ay.t(v))) continue;
    double y = std::round(py(v)) + 0.5;
    cairo_move_to(cr, left, y);
    cairo_line_to(cr, left - 4, y);
    cairo_stroke(cr);
    draw_text(cr, tick_label(v, ay.log), left - 6, y, tick_size, HAlign::Right, VAlign::Middle);
  }
  if (x_ticks_.empty()) {
    for (double v : xt) {
      if (!in_x(ax.t(v))) continue;
      double x = std::round(px(v)) + 0.5;
      cairo_move_to(cr, x, bottom);
      cairo_line_to(cr, x, bottom + 4);
      cairo_stroke(cr);
      draw_text(cr, tick_label(v, ax.log), x, bottom + 6, tick_size, HAlign::Center, VAlign::Top);
    }
  } else {
    for (const auto& [v, label] : x_ticks_) {
      if (!ax.usable(v) || !in_x(ax.t(v))) continue;
      double x = std::round(px(v)) + 0.5;
      cairo_move_to(cr, x, bottom);
      cairo_line_to(cr, x, bottom + 4);
      cairo_stroke(cr);
      if (x_tick_rot != 0)
        draw_text(cr, label, x + 3, bottom + 8, tick_size, HAlign::Right, VAlign::Middle, false, x_tick_rot);
      else
        draw_text(cr, label, x, bottom + 6, tick_size, HAlign::Center, VAlign::Top);
    }
  }
  for (std::size_t k = 0; k < title.lines.size(); ++k)
    draw_text(cr, title.lines[k], width_ / 2, 12 + title_line * static_cast<double>(k), title.size, HAlign::Center,
              VAlign::Top, true);
  if (!x_label_.empty())
    draw_text(cr, x_label_ + (log_x_ ? " (log)" : ""), (left + right) / 2, height_ - 8, label_size, HAlign::Center, VAlign::Bottom);
  if (!y_label_.empty())
    draw_text(cr, y_label_ + (log_y_ ? " (log)" : ""), 10, (top + bottom) / 2, label_size, HAlign::Center, VAlign::Top,
              false, -M_PI / 2);

  // Series, clipped to the plotting area.
  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  for (std::size_t si = 0; si < series_.size(); ++si) {
    const Series& s = series_[si];
    Rgb c = s.color.value_or(palette(si));
    set_color(cr, c);
    if (has_line(s.style)) {
      cairo_set_line_width(cr, s.line_width);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      if (s.style == SeriesStyle::Dashed) {
        double dash[] = {6, 4};
        cairo_set_dash(cr, dash, 2, 0);
      }
      bool pen = false;
      double lastx = -1e300, lasty = -1e300;
      for (std::size_t i = 0; i < s.xs.size(); ++i) {
        if (!ax.usable(s.xs[i]) || !ay.usable(s.ys[i])) {
          pen = false;
          continue;
        }
        double x = px(s.xs[i]), y = py(s.ys[i]);
        if (!pen) {
          cairo_move_to(cr, x, y);
          pen = true;
        } else if (std::abs(x - lastx) >= 0.25 || std::abs(y - lasty) >= 0.25) {
          cairo_line_to(cr, x, y);  // sub-pixel steps are skipped (long convergence curves)
        } else {
          continue;
        }
        lastx = x;
        lasty = y;
      }
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    if (has_markers(s.style)) {
      Marker m = marker_of(s, si);
      for (std::size_t i = 0; i < s.xs.size(); ++i)
        if (ax.usable(s.xs[i]) && ay.usable(s.ys[i])) draw_marker(cr, m, px(s.xs[i]), py(s.ys[i]), 3.6);
    }
  }
  cairo_restore(cr);

  // Legend.
  std::vector<std::size_t> listed;
  for (std::size_t i = 0; i < series_.size(); ++i)
    if (!series_[i].name.empty()) listed.push_back(i);
  if (legend_ != LegendPosition::None && !listed.empty()) {
    const double fs = 11, row = 16, sw = 26;
    double w = 0;
    for (auto i : listed) w = std::max(w, text_width(cr, series_[i].name, fs));
    w += sw + 18;
    double h = row * listed.size() + 8;
    double lx = (legend_ == LegendPosition::TopLeft || legend_ == LegendPosition::BottomLeft) ? left + 8 : right - 8 - w;
    double ly = (legend_ == LegendPosition::TopLeft || legend_ == LegendPosition::TopRight) ? top + 8 : bottom - 8 - h;
    cairo_rectangle(cr, lx, ly, w, h);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
    cairo_fill_preserve(cr);
    set_color(cr, Rgb{0.6, 0.6, 0.6});
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    for (std::size_t k = 0; k < listed.size(); ++k) {
      const Series& s = series_[listed[k]];
      double y = ly + 4 + row * (k + 0.5);
      Rgb c = s.color.value_or(palette(listed[k]));
      set_color(cr, c);
      if (has_line(s.style)) {
        cairo_set_line_width(cr, s.line_width);
        if (s.style == SeriesStyle::Dashed) {
          double dash[] = {6, 4};
          cairo_set_dash(cr, dash, 2, 0);
        }
        cairo_move_to(cr, lx + 6, y);
        cairo_line_to(cr, lx + 6 + sw, y);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
      }
      if (has_markers(s.style)) draw_marker(cr, marker_of(s, listed[k]), lx + 6 + sw / 2, y, 3.6);
      set_color(cr, axis_c);
      draw_text(cr, s.name, lx + 12 + sw, y, fs, HAlign::Left, VAlign::Middle);
    }
  }
  canvas.finish();
}

}  // namespace tilt::render
