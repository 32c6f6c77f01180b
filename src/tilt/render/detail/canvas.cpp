// RAII cairo surfaces for the three output formats, and text helpers.
#include "tilt/render/detail/canvas.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tilt/core/input_error.hpp"

namespace tilt::render::detail {

Canvas::Canvas(const std::string& path, double width, double height)
    : path_(path), format_(format_from_path(path)) {
  if (!(width >= 1 && height >= 1) || width > 32767 || height > 32767)
    throw InputError(path, 0, 0, "picture size out of range (1..32767 units per side)");
  switch (format_) {
    case ImageFormat::Svg: surface_ = cairo_svg_surface_create(path.c_str(), width, height); break;
    case ImageFormat::Pdf: surface_ = cairo_pdf_surface_create(path.c_str(), width, height); break;
    case ImageFormat::Png:
      surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(width)),
                                            static_cast<int>(std::ceil(height)));
      break;
  }
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    std::string why = cairo_status_to_string(cairo_surface_status(surface_));
    cairo_surface_destroy(surface_);
    surface_ = nullptr;
    throw InputError(path, 0, 0, "cannot create picture: " + why);
  }
  cr_ = cairo_create(surface_);
  // White page background: PNGs are opaque, SVG/PDF look the same in every viewer.
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

Canvas::~Canvas() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) {
    if (!finished_) cairo_surface_finish(surface_);
    cairo_surface_destroy(surface_);
  }
}

void Canvas::finish() {
  if (finished_) return;
  finished_ = true;
  cairo_surface_flush(surface_);
  cairo_status_t st = CAIRO_STATUS_SUCCESS;
  if (format_ == ImageFormat::Png) {
    st = cairo_surface_write_to_png(surface_, path_.c_str());
    cairo_surface_finish(surface_);
  } else {
    cairo_show_page(cr_);
    cairo_surface_finish(surface_);
    st = cairo_surface_status(surface_);
  }
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_status(cr_);
  if (st != CAIRO_STATUS_SUCCESS)
    throw InputError(path_, 0, 0, std::string("cannot write picture: ") + cairo_status_to_string(st));
}

static void select_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, const std::string& text, double size, bool bold) {
  select_font(cr, size, bold);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  return ext.x_advance;
}

TextMetrics measure_text(const std::string& text, double size, bool bold) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(s);
  TextMetrics m;
  m.width = text_width(cr, text, size, bold);
  cairo_font_extents_t fext;
  cairo_font_extents(cr, &fext);
  m.ascent = fext.ascent;
  m.descent = fext.descent;
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  return m;
}

double text_width(const std::string& text, double size, bool bold) { return measure_text(text, size, bold).width; }

WrappedText wrap_text(const std::string& text, double size, bool bold, double max_width, double min_size) {
  WrappedText out;
  out.size = size;
  std::string line;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    const std::string word = text.substr(i, j - i);
    i = j + 1;
    if (word.empty()) continue;
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(longer, size, bold) > max_width) {
      out.lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) out.lines.push_back(line);
  auto widest = [&](double at) {
    double w = 0;
    for (const auto& l : out.lines) w = std::max(w, text_width(l, at, bold));
    return w;
  };
  // Hinted glyph widths do not scale exactly with the size: shrink until it fits.
  while (out.size > min_size && widest(out.size) > max_width) out.size = std::max(min_size, out.size * 0.95);
  return out;
}

void draw_text(cairo_t* cr, const std::string& text, double x, double y, double size, HAlign h,
               VAlign v, bool bold, double angle) {
  if (text.empty()) return;
  select_font(cr, size, bold);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  cairo_font_extents_t fext;
  cairo_font_extents(cr, &fext);
  double dx = 0, dy = 0;
  switch (h) {
    case HAlign::Left: dx = 0; break;
    case HAlign::Center: dx = -ext.x_advance / 2; break;
    case HAlign::Right: dx = -ext.x_advance; break;
  }
  switch (v) {
    case VAlign::Top: dy = fext.ascent; break;
    case VAlign::Middle: dy = (fext.ascent - fext.descent) / 2; break;
    case VAlign::Baseline: dy = 0; break;
    case VAlign::Bottom: dy = -fext.descent; break;
  }
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, dx, dy);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

}  // namespace tilt::render::detail
