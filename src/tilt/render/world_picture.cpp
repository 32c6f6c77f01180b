// World and frame pictures. Cells are drawn as horizontal runs (one rectangle per run of
// equal cells) so that SVG/PDF output stays small for large worlds such as maze512.
#include "tilt/render/world_picture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/render/detail/canvas.hpp"

namespace tilt::render {

using detail::draw_text;
using detail::HAlign;
using detail::set_color;
using detail::VAlign;

namespace {

using namespace world_colors;
const Rgb free_c = free_cell, obstacle_c = obstacle, target_c = target, grid_c = rgb_hex(0xdcdcdc),
          small_c = small_particle, large_c = large_particle, large_edge_c = large_edge, designated_c = designated,
          text_c = rgb_hex(0x202020), exit_c = world_colors::exit, sensitive_c = sensitive;

constexpr double margin = 8, panel_gap = 14, caption_h = 18, title_fs = 14, legend_row_h = 18;
// Coordinates: column numbers under each grid, row numbers left of it, tick_fs units high.
constexpr double tick_fs = 8, tick_len = 3, tick_pad = 1.5;

struct Layout {
  double cs = 1;           // cell size
  double layer_gap = 0;    // between the layers of a 3D world
  double layer_label_h = 0;
  double caption = 0;
  int columns = 1, rows = 1;
  double panel_w = 0, panel_h = 0;  // grid part of a panel
  int tick_step = 0;                // 0: no coordinates
  double axis_left = 0, axis_bottom = 0, axis_right = 0;  // room for them around a grid
  detail::WrappedText title;
  double top = 0;                   // where the first row of panels starts
  double legend_h = 0;
  double width = 0, height = 0;
  // Left and top of the grid of panel k.
  std::pair<double, double> grid_origin(std::size_t k) const {
    const int col = static_cast<int>(k) % columns, row = static_cast<int>(k) / columns;
    const double content_w = columns * (axis_left + panel_w) + (columns - 1) * panel_gap + axis_right;
    const double x0 = (width - content_w) / 2;
    return {x0 + col * (axis_left + panel_w + panel_gap) + axis_left,
            top + row * (caption + panel_h + axis_bottom + layer_label_h + panel_gap) + caption};
  }
};

struct LegendItem {
  std::string label;
  Rgb color;
  int shape;  // 0 square, 1 disc, 2 outline square
};

std::vector<LegendItem> legend_items(const World& w, const Model& m, const PictureOptions& o) {
  std::vector<LegendItem> items;
  items.push_back({"obstacle", obstacle_c, 0});
  if (!w.targets().empty()) items.push_back({m.large() && m.sticky ? "sticky target" : "target", target_c, 0});
  if (!w.exits().empty()) items.push_back({"exit (particles lost)", exit_c, 0});
  if (!w.sensitive_cells().empty()) items.push_back({"sensitive cell (no rest)", sensitive_c, 0});
  if (o.particles) {
    if (m.large()) {
      items.push_back({"large particle", large_c, 1});
      if (w.designated()) items.push_back({"designated particle", designated_c, 1});
    } else {
      items.push_back({"particles (size / number = merged count)", small_c, 1});
    }
  }
  for (std::size_t i = 0; i < o.highlights.size(); ++i)
    items.push_back({o.highlights[i].label, o.highlights[i].color.value_or(highlight_color(i)), o.highlights[i].outline_only ? 2 : 0});
  return items;
}

double estimate_width(const std::string& s, double size) { return detail::text_width(s, size); }

// Every k-th column and row is numbered: the smallest k of 1, 2, 5, 10, 20, ... whose labels
// do not touch at this cell size.
int tick_step(const World& w, double cs) {
  const double label = detail::text_width(std::to_string(std::max(w.width(), w.height()) - 1), tick_fs);
  const double need = std::max(label + 4, tick_fs + 3);
  for (long mag = 1;; mag *= 10)
    for (long m : {1, 2, 5})
      if (static_cast<double>(m * mag) * cs >= need || m * mag >= std::max(w.width(), w.height()))
        return static_cast<int>(m * mag);
}

// Legend rows needed for a given width.
int legend_rows(const std::vector<LegendItem>& items, double width) {
  int rows = 1;
  double x = margin;
  for (const auto& it : items) {
    double w = 20 + estimate_width(it.label, 11) + 14;
    if (x + w > width - margin && x > margin) {
      ++rows;
      x = margin;
    }
    x += w;
  }
  return rows;
}

int choose_columns(const World& w, std::size_t n, double layer_cells) {
  if (n <= 1) return 1;
  int best = 1;
  double best_score = 1e300;
  for (int c = 1; c <= static_cast<int>(n); ++c) {
    int r = static_cast<int>((n + c - 1) / c);
    double pw = c * (w.width() * w.layers() + layer_cells) + (c - 1) * 2.0;
    double ph = r * (w.height() + 3.0);
    double aspect = pw / ph;
    double score = std::abs(std::log(aspect / (4.0 / 3.0))) + 0.02 * (static_cast<double>(c) * r - n);
    if (score < best_score) {
      best_score = score;
      best = c;
    }
  }
  return best;
}

Layout make_layout(const World& w, const Model& m, std::size_t n, const PictureOptions& o, bool captions) {
  Layout L;
  const int layers = w.layers();
  L.columns = o.columns > 0 ? std::min<int>(o.columns, static_cast<int>(std::max<std::size_t>(n, 1)))
                            : choose_columns(w, n, layers > 1 ? (layers - 1) * 1.0 : 0.0);
  L.rows = static_cast<int>((std::max<std::size_t>(n, 1) + L.columns - 1) / L.columns);
  double cells_w = static_cast<double>(L.columns) * (w.width() * layers + (layers - 1) * 1.0);
  double cells_h = static_cast<double>(L.rows) * w.height();
  if (o.axes) {  // the widest row number (the last row at most) and one line of column numbers
    L.axis_left = detail::text_width(std::to_string(w.height() - 1), tick_fs) + tick_len + 2 * tick_pad;
    L.axis_bottom = tick_len + tick_pad + tick_fs * 1.2;
    L.axis_right = detail::text_width(std::to_string(w.width() - 1), tick_fs) / 2;
  }
  if (o.cell_size > 0) {
    L.cs = o.cell_size;
  } else {
    double avail = o.max_side - 2 * margin - std::max(L.columns, L.rows) * (panel_gap + caption_h) -
                   std::max(L.columns * L.axis_left, L.rows * L.axis_bottom);
    L.cs = std::floor(std::max(avail, 100.0) / std::max(cells_w, cells_h));
    L.cs = std::clamp(L.cs, 1.0, 40.0);
  }
  L.layer_gap = layers > 1 ? std::max(L.cs, 8.0) : 0;
  L.layer_label_h = layers > 1 ? 14 : 0;
  L.caption = captions ? caption_h : 0;
  L.panel_w = w.width() * L.cs * layers + (layers - 1) * L.layer_gap;
  L.panel_h = w.height() * L.cs;
  if (o.axes) L.tick_step = tick_step(w, L.cs);
  double content_w = L.columns * (L.axis_left + L.panel_w) + (L.columns - 1) * panel_gap + L.axis_right;
  double min_w = std::max(content_w + 2 * margin, 260.0);
  int lrows = legend_rows(legend_items(w, m, o), min_w);
  L.legend_h = lrows * legend_row_h + 4;
  L.width = min_w;
  L.title = detail::wrap_text(o.title, title_fs, true, L.width - 2 * margin);
  const double title_h = L.title.lines.empty() ? 0 : L.title.size * 1.25 * static_cast<double>(L.title.lines.size()) + 8;
  L.top = margin + title_h;
  L.height = L.top + L.rows * (L.caption + L.panel_h + L.axis_bottom + L.layer_label_h) + (L.rows - 1) * panel_gap +
             8 + L.legend_h + margin;
  return L;
}

// The coordinate labels of the panel whose grid starts at (gx, gy): column numbers under
// every layer, row numbers left of the first.
std::vector<AxisLabel> panel_axis_labels(const World& w, const Layout& L, double gx, double gy) {
  std::vector<AxisLabel> out;
  if (L.tick_step <= 0) return out;
  const detail::TextMetrics one = detail::measure_text("0", tick_fs);
  for (int z = 0; z < w.layers(); ++z) {
    const double ox = gx + z * (w.width() * L.cs + L.layer_gap);
    const double top = gy + L.panel_h + tick_len + tick_pad;
    for (int x = 0; x < w.width(); x += L.tick_step) {
      const std::string t = std::to_string(x);
      const double tw = detail::text_width(t, tick_fs), cx = ox + (x + 0.5) * L.cs;
      out.push_back({t, true, x, cx - tw / 2, top, cx + tw / 2, top + one.ascent + one.descent});
    }
  }
  for (int y = 0; y < w.height(); y += L.tick_step) {
    const std::string t = std::to_string(y);
    const double tw = detail::text_width(t, tick_fs), cy = gy + (y + 0.5) * L.cs;
    const double right = gx - tick_len - tick_pad, base = cy + (one.ascent - one.descent) / 2;
    out.push_back({t, false, y, right - tw, base - one.ascent, right, base + one.descent});
  }
  return out;
}

void draw_axes(cairo_t* cr, const World& w, const Layout& L, double gx, double gy) {
  const auto labels = panel_axis_labels(w, L, gx, gy);
  if (labels.empty()) return;
  set_color(cr, text_c);
  cairo_set_line_width(cr, 1);
  for (const AxisLabel& a : labels) {  // a tick from the grid's edge towards its label (on whole pixels)
    if (a.column) {
      const double cx = std::floor((a.x0 + a.x1) / 2) + 0.5;
      cairo_move_to(cr, cx, gy + L.panel_h);
      cairo_line_to(cr, cx, gy + L.panel_h + tick_len);
    } else {
      const double cy = std::floor(gy + (a.value + 0.5) * L.cs) + 0.5;
      cairo_move_to(cr, gx, cy);
      cairo_line_to(cr, gx - tick_len, cy);
    }
  }
  cairo_stroke(cr);
  for (const AxisLabel& a : labels) draw_text(cr, a.text, a.x0, a.y0, tick_fs, HAlign::Left, VAlign::Top);
}

// Draws runs of cells satisfying pred in one layer as rectangles.
template <class Pred>
void fill_runs(cairo_t* cr, const World& w, int z, double ox, double oy, double cs, Pred pred) {
  for (int y = 0; y < w.height(); ++y) {
    int x = 0;
    while (x < w.width()) {
      if (!pred(w.index(x, y, z))) {
        ++x;
        continue;
      }
      int x0 = x;
      while (x < w.width() && pred(w.index(x, y, z))) ++x;
      cairo_rectangle(cr, ox + x0 * cs, oy + y * cs, (x - x0) * cs, cs);
    }
  }
  cairo_fill(cr);
}

// Particle marks keep a minimum radius whatever the cell size, so that the few particles left
// late in a plan on a large world (cells of 1-3 units) stay visible; a mark wider than its
// cell gets a white halo that parts it from obstacles and other marks. Marks of one colour
// go into one path (small SVG/PDF files for worlds with many particles).
constexpr double min_mark_r = 2.0, min_mark_r_merged = 3.5;

void draw_particles(cairo_t* cr, const World& w, const Model& m, const PictureOptions& o, const Frame& frame, int z,
                    double ox, double oy, double cs) {
  std::int32_t maxm = 1;
  for (auto [i, c] : frame.occupied) maxm = std::max(maxm, c);
  struct Mark {
    double x, y, r;
    std::int32_t mult;
    bool designated, label;
  };
  std::vector<Mark> marks;
  bool halo = false;
  for (auto [i, mult] : frame.occupied) {
    const Cell p = w.cell(i);
    if (p.z != z) continue;
    Mark k{ox + (p.x + 0.5) * cs, oy + (p.y + 0.5) * cs, 0, mult,
           w.designated() && *w.designated() == i && frame.step == 0, !m.large() && o.counts && mult > 1 && cs >= 14};
    if (m.large()) {
      k.r = std::max(cs * 0.42, min_mark_r);
    } else {
      // Area grows with the merged count: relative to the cell, and in the minimum size.
      const double share = std::sqrt(static_cast<double>(mult) / maxm);
      const double merged = maxm > 1 ? std::sqrt(static_cast<double>(mult - 1) / (maxm - 1)) : 0.0;
      k.r = std::max(k.label ? cs * 0.42 : cs * (0.2 + 0.22 * share),
                     min_mark_r + (min_mark_r_merged - min_mark_r) * merged);
    }
    halo = halo || k.r > cs * 0.5;
    marks.push_back(k);
  }
  auto disc = [&](const Mark& k, double extra) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, k.x, k.y, k.r + extra, 0, 2 * M_PI);
  };
  if (halo) {
    for (const Mark& k : marks)
      if (k.r > cs * 0.5) disc(k, 1.0);
    set_color(cr, free_c);
    cairo_fill(cr);
  }
  for (int pass = 0; pass < 2; ++pass) {  // ordinary marks, then the designated particle on top
    bool any = false;
    for (const Mark& k : marks)
      if (k.designated == (pass == 1)) disc(k, 0), any = true;
    if (!any) continue;
    set_color(cr, !m.large() ? small_c : pass == 1 ? designated_c : large_c);
    if (m.large() && cs * 0.42 >= min_mark_r) {  // an edge where marks stay inside their cells
      cairo_fill_preserve(cr);
      set_color(cr, large_edge_c);
      cairo_set_line_width(cr, std::max(0.6, cs * 0.05));
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
  }
  for (const Mark& k : marks) {
    if (!k.label) continue;
    const std::string t = std::to_string(k.mult);
    const double fs = cs * (t.size() <= 2 ? 0.45 : t.size() == 3 ? 0.34 : 0.26);
    cairo_set_source_rgb(cr, 1, 1, 1);
    draw_text(cr, t, k.x, k.y, fs, HAlign::Center, VAlign::Middle, true);
  }
}

void draw_panel(cairo_t* cr, const World& w, const Model& m, const PictureOptions& o, const Layout& L, double px,
                double py, const Frame* frame) {
  const double cs = L.cs;
  for (int z = 0; z < w.layers(); ++z) {
    double ox = px + z * (w.width() * cs + L.layer_gap), oy = py;
    set_color(cr, free_c);
    cairo_rectangle(cr, ox, oy, w.width() * cs, w.height() * cs);
    cairo_fill(cr);
    if (o.grid_lines && cs >= 6) {
      set_color(cr, grid_c);
      cairo_set_line_width(cr, 0.6);
      for (int x = 1; x < w.width(); ++x) {
        cairo_move_to(cr, ox + x * cs, oy);
        cairo_line_to(cr, ox + x * cs, oy + w.height() * cs);
      }
      for (int y = 1; y < w.height(); ++y) {
        cairo_move_to(cr, ox, oy + y * cs);
        cairo_line_to(cr, ox + w.width() * cs, oy + y * cs);
      }
      cairo_stroke(cr);
    }
    set_color(cr, target_c);
    fill_runs(cr, w, z, ox, oy, cs, [&](std::int32_t i) { return w.is_target(i); });
    set_color(cr, exit_c);
    fill_runs(cr, w, z, ox, oy, cs, [&](std::int32_t i) { return w.is_exit(i); });
    set_color(cr, sensitive_c);
    fill_runs(cr, w, z, ox, oy, cs, [&](std::int32_t i) { return w.is_sensitive(i); });
    set_color(cr, obstacle_c);
    fill_runs(cr, w, z, ox, oy, cs, [&](std::int32_t i) { return !w.is_free(i); });
    // Highlights.
    for (std::size_t h = 0; h < o.highlights.size(); ++h) {
      const CellSet& set = o.highlights[h];
      Rgb c = set.color.value_or(highlight_color(h));
      for (auto i : set.cells) {
        if (i < 0 || i >= w.grid_size()) continue;
        Cell p = w.cell(i);
        if (p.z != z) continue;
        if (set.outline_only) {
          set_color(cr, c);
          double lw = std::max(1.0, cs * 0.12);
          cairo_set_line_width(cr, lw);
          cairo_rectangle(cr, ox + p.x * cs + lw / 2, oy + p.y * cs + lw / 2, cs - lw, cs - lw);
          cairo_stroke(cr);
        } else {
          set_color(cr, c, highlight_alpha);
          cairo_rectangle(cr, ox + p.x * cs, oy + p.y * cs, cs, cs);
          cairo_fill(cr);
        }
      }
    }
    if (frame && o.particles) draw_particles(cr, w, m, o, *frame, z, ox, oy, cs);
    if (w.layers() > 1) {
      set_color(cr, text_c);
      draw_text(cr, "z = " + std::to_string(z), ox + w.width() * cs / 2, oy + w.height() * cs + L.axis_bottom + 2, 10,
                HAlign::Center,
                VAlign::Top);
    }
  }
}

std::string caption_of(const Frame& f, const Model& m) {
  std::string s = f.step == 0 ? std::string("start") : "step " + std::to_string(f.step);
  if (f.command) s += std::string(" (") + to_letter(*f.command) + ")";
  s += " \u00b7 " + std::to_string(f.unique()) + (m.large() ? " particles" : " unique");
  if (f.delivered) s += " \u00b7 " + std::to_string(f.delivered) + " delivered";
  return s;
}

void draw_legend(cairo_t* cr, const std::vector<LegendItem>& items, double width, double y0) {
  double x = margin, y = y0;
  for (const auto& it : items) {
    double w = 20 + estimate_width(it.label, 11) + 14;
    if (x + w > width - margin && x > margin) {
      x = margin;
      y += legend_row_h;
    }
    double cy = y + legend_row_h / 2;
    if (it.shape == 1) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, x + 7, cy, 5.5, 0, 2 * M_PI);
      set_color(cr, it.color);
      cairo_fill(cr);
    } else if (it.shape == 2) {
      set_color(cr, it.color);
      cairo_set_line_width(cr, 2);
      cairo_rectangle(cr, x + 2, cy - 5, 10, 10);
      cairo_stroke(cr);
    } else {
      set_color(cr, it.color, it.color == obstacle_c || it.color == target_c || it.color == exit_c || it.color == sensitive_c ? 1.0 : highlight_alpha);
      cairo_rectangle(cr, x + 1, cy - 6, 12, 12);
      cairo_fill_preserve(cr);
      set_color(cr, rgb_hex(0x808080));
      cairo_set_line_width(cr, 0.6);
      cairo_stroke(cr);
    }
    set_color(cr, text_c);
    draw_text(cr, it.label, x + 18, cy, 11, HAlign::Left, VAlign::Middle);
    x += w;
  }
}

void draw_all(const std::string& path, const World& w, const Model& m, const std::vector<Frame>& frames,
              const PictureOptions& o, bool captions) {
  Layout L = make_layout(w, m, frames.size(), o, captions);
  if (L.width > 32767 || L.height > 32767)
    throw InputError(path, 0, 0,
                     "picture too large (" + std::to_string(static_cast<long>(L.width)) + " x " +
                         std::to_string(static_cast<long>(L.height)) + "): use fewer frames or a smaller cell size");
  detail::Canvas canvas(path, L.width, L.height);
  cairo_t* cr = canvas.cr();
  set_color(cr, text_c);
  for (std::size_t k = 0; k < L.title.lines.size(); ++k)
    draw_text(cr, L.title.lines[k], L.width / 2, margin + 2 + L.title.size * 1.25 * static_cast<double>(k), L.title.size,
              HAlign::Center, VAlign::Top, true);
  for (std::size_t k = 0; k < std::max<std::size_t>(frames.size(), 1); ++k) {
    const auto [gx, gy] = L.grid_origin(k);
    const Frame* f = frames.empty() ? nullptr : &frames[k];
    if (captions && f) {  // shrunk to its panel's width so that it does not run into the next
      const std::string c = caption_of(*f, m);
      const double room = L.axis_left + L.panel_w + panel_gap - 4, cw = detail::text_width(c, 11);
      set_color(cr, text_c);
      draw_text(cr, c, gx - L.axis_left, gy - 5, cw > room ? std::max(7.0, 11 * room / cw) : 11.0, HAlign::Left,
                VAlign::Baseline);
    }
    draw_panel(cr, w, m, o, L, gx, gy, f);
    draw_axes(cr, w, L, gx, gy);
  }
  draw_legend(cr, legend_items(w, m, o), L.width, L.height - margin - L.legend_h);
  canvas.finish();
}

}  // namespace

double effective_cell_size(const World& world, std::size_t frame_count, const PictureOptions& options) {
  return make_layout(world, Model{}, frame_count, options, true).cs;
}

std::pair<double, double> frames_picture_size(const World& world, const Model& model, std::size_t frame_count,
                                              const PictureOptions& options) {
  Layout L = make_layout(world, model, frame_count, options, true);
  return {L.width, L.height};
}

std::pair<double, double> world_picture_size(const World& world, const Model& model, const PictureOptions& options) {
  Layout L = make_layout(world, model, 1, options, false);
  return {L.width, L.height};
}

std::vector<AxisLabel> frames_axis_labels(const World& world, const Model& model, std::size_t frame_count,
                                          const PictureOptions& options) {
  Layout L = make_layout(world, model, frame_count, options, true);
  std::vector<AxisLabel> out;
  for (std::size_t k = 0; k < std::max<std::size_t>(frame_count, 1); ++k) {
    const auto [gx, gy] = L.grid_origin(k);
    const auto labels = panel_axis_labels(world, L, gx, gy);
    out.insert(out.end(), labels.begin(), labels.end());
  }
  return out;
}

std::vector<AxisLabel> world_axis_labels(const World& world, const Model& model, const PictureOptions& options) {
  Layout L = make_layout(world, model, 1, options, false);
  const auto [gx, gy] = L.grid_origin(0);
  return panel_axis_labels(world, L, gx, gy);
}

void draw_world(const std::string& path, const World& world, const Model& model, const PictureOptions& options) {
  Engine engine(world, model);
  Replayer r(engine);
  std::vector<Frame> frames{r.frame()};
  draw_all(path, world, model, frames, options, false);
}

void draw_frames(const std::string& path, const World& world, const Model& model, const std::vector<Frame>& frames,
                 const PictureOptions& options) {
  draw_all(path, world, model, frames, options, true);
}

}  // namespace tilt::render
