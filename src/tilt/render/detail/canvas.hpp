#pragma once
// Internal: an RAII cairo surface + context writing SVG, PNG or PDF by extension. Only the
// render module's .cpp files include this header (cairo stays out of the public headers).
#include <cairo.h>

#include <string>
#include <vector>

#include "tilt/render/color.hpp"
#include "tilt/render/image_format.hpp"

namespace tilt::render::detail {

/// A drawing surface of width x height units (pixels for PNG, points for SVG/PDF).
class Canvas {
 public:
  /// Opens the output; throws InputError when the file cannot be created.
  Canvas(const std::string& path, double width, double height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  /// The cairo context to draw with.
  cairo_t* cr() const { return cr_; }
  /// Writes the file (PNG) / flushes it (SVG, PDF); throws InputError on failure.
  void finish();

 private:
  std::string path_;
  ImageFormat format_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  bool finished_ = false;
};

/// Sets the source colour.
inline void set_color(cairo_t* cr, const Rgb& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

/// Horizontal anchor of a text.
enum class HAlign { Left, Center, Right };
/// Vertical anchor of a text.
enum class VAlign { Top, Middle, Baseline, Bottom };

/// Draws `text` at (x, y) with the given anchor, size and weight (sans-serif).
void draw_text(cairo_t* cr, const std::string& text, double x, double y, double size,
               HAlign h = HAlign::Left, VAlign v = VAlign::Baseline, bool bold = false,
               double angle = 0.0);
/// Width of `text` at the given size.
double text_width(cairo_t* cr, const std::string& text, double size, bool bold = false);
/// Width (advance) of a text and the font's ascent and descent at its size.
struct TextMetrics {
  double width = 0, ascent = 0, descent = 0;
};
/// Measured on a scratch surface (for layouts computed before the canvas exists).
TextMetrics measure_text(const std::string& text, double size, bool bold = false);
/// measure_text(...).width.
double text_width(const std::string& text, double size, bool bold = false);

/// A text broken into lines that fit a width, and the font size that makes them fit.
struct WrappedText {
  std::vector<std::string> lines;
  double size = 0;
};
/// Breaks `text` at spaces so that each line is at most `max_width` wide at `size`; a line
/// that still does not fit (one long word) shrinks the font (down to `min_size`) for all.
WrappedText wrap_text(const std::string& text, double size, bool bold, double max_width, double min_size = 7);

}  // namespace tilt::render::detail
