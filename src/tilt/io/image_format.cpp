// Images as worlds: PBM (P1/P4), PGM (P2/P5) and PNG (libpng). A pixel is free when its
// brightness / maxval is above ReadOptions::threshold (default 0.5). An image may first be
// cropped and resampled to a grid size (nearest pixel or box average, docs/formats.md).
// Every free cell holds a particle. Writers: P4 PBM and P5 PGM.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "tilt/core/input_error.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/io/parse_util.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::io {
namespace {

// Upper bound on decoded image pixels (before resampling); documented in docs/formats.md.
constexpr std::int64_t max_image_pixels = std::int64_t{1} << 28;

// A decoded grey image: values in [0, maxval], row-major.
struct Grey {
  std::int64_t width = 0, height = 0;
  double maxval = 1;
  std::vector<std::uint16_t> v;
};

// Box average of the pixels covering grid cell (gx, gy) when the image is stretched onto
// a gw x gh grid: each pixel contributes with the area it shares with the cell.
double box_average(const Grey& g, std::int64_t gw, std::int64_t gh, std::int64_t gx, std::int64_t gy) {
  const double sx = static_cast<double>(g.width) / static_cast<double>(gw);
  const double sy = static_cast<double>(g.height) / static_cast<double>(gh);
  const double x0 = static_cast<double>(gx) * sx, x1 = static_cast<double>(gx + 1) * sx;
  const double y0 = static_cast<double>(gy) * sy, y1 = static_cast<double>(gy + 1) * sy;
  double sum = 0, area = 0;
  for (auto py = static_cast<std::int64_t>(std::floor(y0)); static_cast<double>(py) < y1 && py < g.height; ++py) {
    const double wy = std::min(y1, static_cast<double>(py + 1)) - std::max(y0, static_cast<double>(py));
    if (wy <= 0) continue;
    for (auto px = static_cast<std::int64_t>(std::floor(x0)); static_cast<double>(px) < x1 && px < g.width; ++px) {
      const double wx = std::min(x1, static_cast<double>(px + 1)) - std::max(x0, static_cast<double>(px));
      if (wx <= 0) continue;
      sum += wx * wy * g.v[static_cast<std::size_t>(py * g.width + px)];
      area += wx * wy;
    }
  }
  return area > 0 ? sum / area : 0;
}

// Cuts the crop rectangle out of the image (checked against its size).
Grey crop(const Grey& g, const std::string& name, const ReadOptions& o) {
  if (o.crop_width == 0 && o.crop_height == 0) return g;
  if (o.crop_width <= 0 || o.crop_height <= 0 || o.crop_x < 0 || o.crop_y < 0)
    throw InputError("--crop", 0, 0, "expected X,Y,W,H with W and H positive");
  if (std::int64_t{o.crop_x} + o.crop_width > g.width || std::int64_t{o.crop_y} + o.crop_height > g.height)
    throw InputError(name, 1, 1, "crop rectangle " + std::to_string(o.crop_x) + "," + std::to_string(o.crop_y) + "," +
                                     std::to_string(o.crop_width) + "," + std::to_string(o.crop_height) +
                                     " does not fit the " + std::to_string(g.width) + " x " + std::to_string(g.height) +
                                     " image");
  Grey c;
  c.width = o.crop_width;
  c.height = o.crop_height;
  c.maxval = g.maxval;
  c.v.resize(static_cast<std::size_t>(c.width * c.height));
  for (std::int64_t y = 0; y < c.height; ++y)
    for (std::int64_t x = 0; x < c.width; ++x)
      c.v[static_cast<std::size_t>(y * c.width + x)] = g.v[static_cast<std::size_t>((y + o.crop_y) * g.width + x + o.crop_x)];
  return c;
}

World grey_to_world(const Grey& image, const std::string& name, const ReadOptions& o) {
  const Grey g = crop(image, name, o);
  if (!(o.threshold >= 0 && o.threshold < 1))
    throw InputError("--threshold", 0, 0, "threshold must be in [0, 1), got " + std::to_string(o.threshold));
  if ((o.resize_width > 0) != (o.resize_height > 0) || o.resize_width < 0 || o.resize_height < 0)
    throw InputError("--resize", 0, 0, "give both a width and a height (WxH), each positive");
  const std::int64_t w = o.resize_width > 0 ? o.resize_width : g.width;
  const std::int64_t h = o.resize_height > 0 ? o.resize_height : g.height;
  detail::check_grid_size(w, h, 1, name, 1, 1);
  const double cut = o.threshold * g.maxval;
  std::vector<CellKind> kinds(static_cast<std::size_t>(w * h), CellKind::Obstacle);
  std::int64_t free_cells = 0;
  for (std::int64_t y = 0; y < h; ++y) {
    if ((y & 255) == 0) check_budget_in_scope("reading the world");  // the question's deadline covers reading
    for (std::int64_t x = 0; x < w; ++x) {
      double value;
      if (w == g.width && h == g.height) {
        value = g.v[static_cast<std::size_t>(y * g.width + x)];
      } else if (o.resample == Resample::Nearest) {
        // Pixel containing the cell's centre.
        const auto px = std::min<std::int64_t>(g.width - 1, (2 * x + 1) * g.width / (2 * w));
        const auto py = std::min<std::int64_t>(g.height - 1, (2 * y + 1) * g.height / (2 * h));
        value = g.v[static_cast<std::size_t>(py * g.width + px)];
      } else {
        value = box_average(g, w, h, x, y);
      }
      if (value > cut) {
        kinds[static_cast<std::size_t>(y * w + x)] = CellKind::Free;
        ++free_cells;
      }
    }
  }
  if (free_cells == 0)
    throw InputError(name, 1, 1, "image has no free cell (no pixel brighter than the threshold " +
                                     std::to_string(o.threshold) + ")");
  return World(static_cast<int>(w), static_cast<int>(h), 1, std::move(kinds));
}

// Reader for the PNM header and ASCII data: whitespace and '#' comments between tokens.
class PnmScanner {
 public:
  PnmScanner(std::string_view b, const std::string& name) : b_(b), name_(name) {}
  std::size_t pos() const { return pos_; }
  void skip_space_and_comments() {
    while (pos_ < b_.size()) {
      const char c = b_[pos_];
      if (c == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n') ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f') {
        ++pos_;
      } else {
        break;
      }
    }
  }
  // A decimal number; `what` names it in the message.
  std::int64_t number(const char* what) {
    skip_space_and_comments();
    fail_at_end(what);
    const std::size_t start = pos_;
    while (pos_ < b_.size() && b_[pos_] >= '0' && b_[pos_] <= '9') ++pos_;
    std::int64_t v = 0;
    if (!detail::parse_small_uint(b_.substr(start, pos_ - start), v)) {
      if (pos_ > start) fail(start, std::string("absurd ") + what + " (more than 9 digits)");
      fail(start, std::string("expected ") + what + ", found " + detail::show_char(b_[start]));
    }
    return v;
  }
  // One ASCII bit of P1 (no separator needed).
  int bit() {
    skip_space_and_comments();
    fail_at_end("a pixel (0 or 1)");
    const char c = b_[pos_];
    if (c != '0' && c != '1') fail(pos_, "expected a pixel 0 or 1, found " + detail::show_char(c));
    ++pos_;
    return c - '0';
  }
  void fail_at_end(const char* what) {
    if (pos_ >= b_.size()) fail(pos_, std::string("truncated image: expected ") + what);
  }
  [[noreturn]] void fail(std::size_t at, const std::string& message) {
    const auto [line, col] = detail::position_of(b_, at);
    throw InputError(name_, line, col, message);
  }
  // Exactly one whitespace byte must end the header before binary data.
  void end_of_header() {
    if (pos_ >= b_.size()) fail(pos_, "truncated image: no pixel data");
    const char c = b_[pos_];
    if (!(c == ' ' || c == '\t' || c == '\r' || c == '\n')) fail(pos_, "expected whitespace after the header");
    ++pos_;
  }

 private:
  std::string_view b_;
  const std::string& name_;
  std::size_t pos_ = 2;
};

void check_image_size(std::int64_t w, std::int64_t h, PnmScanner& s, std::size_t at) {
  if (w == 0 || h == 0) s.fail(at, "image width and height must be positive");
  if (w * h > max_image_pixels)
    s.fail(at, "image too large: " + std::to_string(w) + " x " + std::to_string(h) + " pixels (limit " +
                   std::to_string(max_image_pixels) + ")");
}

// The grid the options make of a w x h image (crop, then resize), checked against the grid
// limit before the pixels are decoded: decoding first cost 1.3 GB for a 302 KB PNG whose
// world is then refused.
void check_grid_before_decoding(std::int64_t w, std::int64_t h, const std::string& name, const ReadOptions& o) {
  if (o.crop_width > 0 && o.crop_height > 0) w = o.crop_width, h = o.crop_height;
  if (o.resize_width > 0 && o.resize_height > 0) w = o.resize_width, h = o.resize_height;
  detail::check_grid_size(w, h, 1, name, 1, 1);
}

}  // namespace

World parse_pnm(std::string_view b, const std::string& name, const ReadOptions& o) {
  if (b.size() < 2 || b[0] != 'P' || (b[1] != '1' && b[1] != '2' && b[1] != '4' && b[1] != '5'))
    throw InputError(name, 1, 1, "not a PBM/PGM image: expected magic P1, P2, P4 or P5");
  const char kind = b[1];
  PnmScanner s(b, name);
  s.skip_space_and_comments();
  const std::size_t size_at = s.pos();
  const std::int64_t w = s.number("image width");
  const std::int64_t h = s.number("image height");
  check_image_size(w, h, s, size_at);
  Grey g;
  g.width = w;
  g.height = h;
  const bool bitmap = kind == '1' || kind == '4';
  std::int64_t maxval = 1;
  if (!bitmap) {
    const std::size_t at = (s.skip_space_and_comments(), s.pos());
    maxval = s.number("maxval");
    if (maxval < 1 || maxval > 65535) s.fail(at, "PGM maxval must be 1..65535, got " + std::to_string(maxval));
  }
  g.maxval = static_cast<double>(maxval);
  // Pixel storage grows with the data actually present (text) or is allocated only after the
  // byte count is checked (binary): a short file declaring a huge image must not allocate it.
  const auto pixels = static_cast<std::size_t>(w * h);
  if (kind == '1') {
    g.v.reserve(std::min(pixels, b.size()));
    for (std::size_t i = 0; i < pixels; ++i) g.v.push_back(static_cast<std::uint16_t>(1 - s.bit()));  // 1 = black
  } else if (kind == '2') {
    g.v.reserve(std::min(pixels, b.size()));
    for (std::size_t i = 0; i < pixels; ++i) {
      const std::size_t at = (s.skip_space_and_comments(), s.pos());
      const auto v = s.number("a pixel value");
      if (v > maxval) s.fail(at, "pixel value " + std::to_string(v) + " above maxval " + std::to_string(maxval));
      g.v.push_back(static_cast<std::uint16_t>(v));
    }
  } else {
    s.end_of_header();
    const std::size_t start = s.pos();
    const std::size_t row_bytes =
        kind == '4' ? static_cast<std::size_t>((w + 7) / 8) : static_cast<std::size_t>(w) * (maxval > 255 ? 2 : 1);
    const std::size_t need = row_bytes * static_cast<std::size_t>(h);
    if (b.size() - start < need)
      s.fail(b.size(), "truncated image: expected " + std::to_string(need) + " bytes of pixel data, found " +
                           std::to_string(b.size() - start));
    // One image per file, as .map rejects data after its rows (a second image or garbage).
    if (const std::size_t extra = b.size() - start - need; extra > 0)
      s.fail(start + need, "extra data after the pixel data of the " + std::to_string(w) + " x " + std::to_string(h) +
                               " image (" + std::to_string(extra) + (extra == 1 ? " byte" : " bytes") + " more)");
    check_grid_before_decoding(w, h, name, o);
    g.v.resize(pixels);
    const auto* d = reinterpret_cast<const unsigned char*>(b.data() + start);
    for (std::int64_t y = 0; y < h; ++y) {
      if ((y & 255) == 0) check_budget_in_scope("reading the world");
      const unsigned char* row = d + static_cast<std::size_t>(y) * row_bytes;
      for (std::int64_t x = 0; x < w; ++x) {
        std::uint16_t v;
        if (kind == '4') {
          v = static_cast<std::uint16_t>(1 - ((row[x >> 3] >> (7 - (x & 7))) & 1));
        } else if (maxval > 255) {
          v = static_cast<std::uint16_t>((row[2 * x] << 8) | row[2 * x + 1]);
        } else {
          v = row[x];
        }
        if (kind == '5' && v > maxval)
          s.fail(start + static_cast<std::size_t>(y) * row_bytes, "pixel value above maxval " + std::to_string(maxval));
        g.v[static_cast<std::size_t>(y * w + x)] = v;
      }
    }
  }
  if (kind == '1' || kind == '2') {
    s.skip_space_and_comments();
    if (s.pos() < b.size())
      s.fail(s.pos(), "extra data after the last pixel of the " + std::to_string(w) + " x " + std::to_string(h) + " image");
  }
  return grey_to_world(g, name, o);
}

World parse_png(std::string_view bytes, const std::string& name, const ReadOptions& o) {
  struct Image {  // frees libpng's state on every exit (png_image_free is safe to repeat)
    png_image png;
    Image() {
      std::memset(&png, 0, sizeof png);
      png.version = PNG_IMAGE_VERSION;
    }
    ~Image() { png_image_free(&png); }
  } image;
  if (!png_image_begin_read_from_memory(&image.png, bytes.data(), bytes.size()))
    throw InputError(name, 1, 1, std::string("bad PNG image: ") + image.png.message);
  const std::int64_t w = image.png.width, h = image.png.height;
  if (w <= 0 || h <= 0 || w * h > max_image_pixels)
    throw InputError(name, 1, 1, "PNG too large: " + std::to_string(w) + " x " + std::to_string(h) +
                                     " pixels (limit " + std::to_string(max_image_pixels) + ")");
  // Before allocating the decoded image: its rows cannot be in the file when the file is
  // too short to hold them at deflate's best ratio (1032:1) and one bit per pixel (a 96-byte
  // file declaring 16384 x 16384 allocated 268 MB before libpng found the data missing).
  if (h * (1 + (w + 7) / 8) > 1032 * static_cast<std::int64_t>(bytes.size()))
    throw InputError(name, 1, 1, "truncated PNG: " + std::to_string(w) + " x " + std::to_string(h) +
                                     " pixels cannot be held in " + std::to_string(bytes.size()) + " bytes");
  check_grid_before_decoding(w, h, name, o);
  image.png.format = PNG_FORMAT_GRAY;  // 8-bit grey; alpha (if any) is composited onto black
  Grey g;
  g.width = w;
  g.height = h;
  g.maxval = 255;
  {
    std::vector<png_byte> buffer(PNG_IMAGE_SIZE(image.png));
    if (!png_image_finish_read(&image.png, nullptr, buffer.data(), 0, nullptr))
      throw InputError(name, 1, 1, std::string("bad PNG image: ") + image.png.message);
    g.v.assign(buffer.begin(), buffer.end());
  }
  check_budget_in_scope("reading the world");
  return grey_to_world(g, name, o);
}

std::string format_pbm(const World& world) {
  if (world.layers() > 1) throw InputError("a PBM image holds only 2D worlds");
  std::string out = "P4\n" + std::to_string(world.width()) + " " + std::to_string(world.height()) + "\n";
  const std::size_t row_bytes = static_cast<std::size_t>((world.width() + 7) / 8);
  for (int y = 0; y < world.height(); ++y) {
    std::string row(row_bytes, '\0');
    for (int x = 0; x < world.width(); ++x)
      if (!world.is_free(world.index(x, y))) row[static_cast<std::size_t>(x >> 3)] |= static_cast<char>(0x80 >> (x & 7));
    out += row;
  }
  return out;
}

std::string format_pgm(const World& world) {
  if (world.layers() > 1) throw InputError("a PGM image holds only 2D worlds");
  std::string out = "P5\n" + std::to_string(world.width()) + " " + std::to_string(world.height()) + "\n255\n";
  for (int y = 0; y < world.height(); ++y)
    for (int x = 0; x < world.width(); ++x) {
      const auto k = world.kind(world.index(x, y));
      out += static_cast<char>(k == CellKind::Obstacle ? 0 : k == CellKind::Target ? 128 : 255);
    }
  return out;
}

}  // namespace tilt::io
