#pragma once
// Test helpers for the render suite: read a PNG back with cairo's own reader and look at
// pixels; check that an SVG file is well-formed XML (balanced tags, quoted attributes).
#include <cairo.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace tilt::render::test {

/// A decoded PNG (ARGB32, premultiplied; we only draw opaque pictures).
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;  ///< 0xAARRGGBB, row-major
  bool ok = false;
  /// Pixel at (x, y).
  std::uint32_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  /// Red, green, blue of a pixel in 0..255.
  static int r(std::uint32_t p) { return (p >> 16) & 0xff; }
  static int g(std::uint32_t p) { return (p >> 8) & 0xff; }
  static int b(std::uint32_t p) { return p & 0xff; }
};

/// Reads a PNG with cairo_image_surface_create_from_png.
inline Image read_png(const std::string& path) {
  Image img;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    return img;
  }
  cairo_surface_t* conv = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, cairo_image_surface_get_width(s),
                                                     cairo_image_surface_get_height(s));
  cairo_t* cr = cairo_create(conv);
  cairo_set_source_surface(cr, s, 0, 0);
  cairo_paint(cr);
  cairo_destroy(cr);
  cairo_surface_flush(conv);
  img.width = cairo_image_surface_get_width(conv);
  img.height = cairo_image_surface_get_height(conv);
  int stride = cairo_image_surface_get_stride(conv);
  const unsigned char* data = cairo_image_surface_get_data(conv);
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      img.pixels[static_cast<std::size_t>(y) * img.width + x] =
          *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
  cairo_surface_destroy(conv);
  cairo_surface_destroy(s);
  img.ok = true;
  return img;
}

/// Top-left pixel of the first `cs` x `cs` block of exactly colour `rgb` in raster order
/// (the world's top-left cell when it is an obstacle), or (-1, -1). Lets tests find the grid
/// without knowing the margins around it.
inline std::pair<int, int> find_block(const Image& img, std::uint32_t rgb, int cs) {
  auto is = [&](int x, int y) { return (img.at(x, y) & 0xffffff) == rgb; };
  for (int y = 0; y + cs <= img.height; ++y)
    for (int x = 0; x + cs <= img.width; ++x) {
      bool all = true;
      for (int dy = 0; dy < cs && all; ++dy)
        for (int dx = 0; dx < cs && all; ++dx) all = is(x + dx, y + dy);
      if (all) return {x, y};
    }
  return {-1, -1};
}

/// Whole file as a string.
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Minimal XML well-formedness check: every start tag is closed in order, comments,
/// processing instructions and CDATA are skipped, attribute values are quoted, and there
/// is exactly one root element. Returns an empty string when fine, else the problem.
inline std::string xml_problem(const std::string& text) {
  std::vector<std::string> stack;
  int roots = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] != '<') {
      if (stack.empty() && !isspace(static_cast<unsigned char>(text[i]))) return "text outside the root";
      ++i;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) {
      auto e = text.find("-->", i + 4);
      if (e == std::string::npos) return "unclosed comment";
      i = e + 3;
      continue;
    }
    if (text.compare(i, 9, "<![CDATA[") == 0) {
      auto e = text.find("]]>", i);
      if (e == std::string::npos) return "unclosed CDATA";
      i = e + 3;
      continue;
    }
    if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0) {
      auto e = text.find('>', i);
      if (e == std::string::npos) return "unclosed declaration";
      i = e + 1;
      continue;
    }
    bool closing = i + 1 < text.size() && text[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    std::size_t name_begin = j;
    while (j < text.size() && !isspace(static_cast<unsigned char>(text[j])) && text[j] != '>' && text[j] != '/') ++j;
    std::string name = text.substr(name_begin, j - name_begin);
    if (name.empty()) return "empty tag name at " + std::to_string(i);
    bool self_closing = false;
    while (j < text.size() && text[j] != '>') {
      char c = text[j];
      if (c == '"' || c == '\'') {
        auto e = text.find(c, j + 1);
        if (e == std::string::npos) return "unclosed attribute value";
        j = e + 1;
        continue;
      }
      if (c == '=') {
        std::size_t k = j + 1;
        while (k < text.size() && isspace(static_cast<unsigned char>(text[k]))) ++k;
        if (k >= text.size() || (text[k] != '"' && text[k] != '\'')) return "unquoted attribute in <" + name + ">";
      }
      if (c == '/' && j + 1 < text.size() && text[j + 1] == '>') self_closing = true;
      ++j;
    }
    if (j >= text.size()) return "unclosed tag <" + name + ">";
    i = j + 1;
    if (closing) {
      if (stack.empty() || stack.back() != name) return "mismatched </" + name + ">";
      stack.pop_back();
    } else if (!self_closing) {
      if (stack.empty()) ++roots;
      stack.push_back(name);
    } else if (stack.empty()) {
      ++roots;
    }
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  if (roots != 1) return "expected one root element, found " + std::to_string(roots);
  return "";
}

}  // namespace tilt::render::test
