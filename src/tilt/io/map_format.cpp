// Moving AI .map (movingai.com/benchmarks/formats.html): header lines `type <name>`,
// `height H`, `width W` (either order), `map`, then H rows of exactly W characters.
// `.` `G` free; `@` `O` `T` blocked; `S` (swamp) `W` (water) free unless the reader is
// told otherwise. CRLF accepted. Every free cell holds a particle (the paper's setting).
#include <algorithm>

#include "tilt/core/input_error.hpp"
#include "tilt/io/parse_util.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::io {
namespace {

// Splits "key value" at the first space; both parts must be non-empty.
bool split_header(std::string_view line, std::string_view& key, std::string_view& value) {
  const auto sp = line.find(' ');
  if (sp == std::string_view::npos) return false;
  key = line.substr(0, sp);
  value = line.substr(sp + 1);
  while (!value.empty() && value.front() == ' ') value.remove_prefix(1);
  while (!value.empty() && (value.back() == ' ' || value.back() == '\t')) value.remove_suffix(1);
  return !key.empty() && !value.empty();
}

}  // namespace

World parse_map(std::string_view text, const std::string& name, bool swamp_water_blocked) {
  if (text.empty()) throw InputError(name, 1, 1, "empty file: expected a .map header 'type octile'");
  // Lines are read one at a time (no table of lines: a file of newlines costs nothing).
  detail::LineCursor cursor(text, false);
  detail::Line header[4];
  std::size_t have = 0;
  while (have < 4 && cursor.next(header[have])) ++have;
  for (std::size_t k = 0; k < have; ++k)
    for (std::size_t c = 0; c < header[k].text.size(); ++c)
      if (detail::is_binary_byte(header[k].text[c]))
        throw InputError(name, static_cast<int>(k) + 1, static_cast<int>(c) + 1,
                         "unexpected " + detail::show_char(header[k].text[c]) + " in the .map header (binary file?)");
  auto at = [&](std::size_t k) -> std::string_view { return k < have ? header[k].text : std::string_view{}; };
  std::string_view key, value;
  if (!split_header(at(0), key, value) || key != "type")
    throw InputError(name, 1, 1, "missing .map header: the first line must be 'type <name>' (e.g. 'type octile')");
  std::int64_t height = -1, width = -1;
  for (std::size_t k = 1; k <= 2; ++k) {
    const int ln = static_cast<int>(k) + 1;
    if (k >= have) throw InputError(name, ln, 1, "truncated .map header: expected 'height H' and 'width W'");
    if (!split_header(at(k), key, value) || (key != "height" && key != "width"))
      throw InputError(name, ln, 1, "bad .map header line: expected 'height H' or 'width W'");
    std::int64_t& slot = key == "height" ? height : width;
    if (slot >= 0) throw InputError(name, ln, 1, "duplicate '" + std::string(key) + "' in the .map header");
    const int vcol = static_cast<int>(value.data() - at(k).data()) + 1;
    if (!detail::parse_small_uint(value, slot)) {
      bool digits = !value.empty();
      for (char c : value) digits = digits && c >= '0' && c <= '9';
      throw InputError(name, ln, vcol,
                       digits ? "absurd " + std::string(key) + " '" + std::string(value) + "' (limit " +
                                    std::to_string(max_grid_cells) + " grid cells)"
                              : std::string(key) + " must be a positive integer, got '" + std::string(value) + "'");
    }
    if (slot == 0) throw InputError(name, ln, vcol, std::string(key) + " must be positive");
  }
  if (have < 4) throw InputError(name, 4, 1, "truncated .map header: expected the line 'map'");
  if (at(3) != "map") throw InputError(name, 4, 1, "bad .map header: expected the line 'map'");
  detail::check_grid_size(width, height, 1, name, 2, 1);

  // The cells grow row by row with the data present: a 42-byte file declaring 20,000,615 x 3
  // cells allocated 60 MB before it was found to hold no row (fuzz_map, 2026-12-24).
  std::vector<CellKind> kinds;
  kinds.reserve(static_cast<std::size_t>(std::min<std::int64_t>(width * height, static_cast<std::int64_t>(text.size()))));
  std::int64_t free_cells = 0;
  for (std::int64_t y = 0; y < height; ++y) {
    const int ln = static_cast<int>(5 + y);
    detail::Line line;
    // A missing row, or an empty last line (the file ends with a blank line), is a short map.
    if (!cursor.next(line) || (cursor.done() && line.text.empty()))
      throw InputError(name, ln, 1, "truncated map: expected " + detail::count_of(height, "row") + ", found " + std::to_string(y));
    kinds.resize(kinds.size() + static_cast<std::size_t>(width), CellKind::Obstacle);
    const auto row = line.text;
    for (std::size_t x = 0; x < row.size() && static_cast<std::int64_t>(x) < width; ++x) {
      const char c = row[x];
      CellKind kind = CellKind::Obstacle;
      switch (c) {
        case '.': case 'G': kind = CellKind::Free; break;
        case '@': case 'O': case 'T': break;
        case 'S': case 'W': kind = swamp_water_blocked ? CellKind::Obstacle : CellKind::Free; break;
        default:
          throw InputError(name, ln, static_cast<int>(x) + 1,
                           "unknown map character " + detail::show_char(c) + " (expected . G @ O T S W)");
      }
      kinds[static_cast<std::size_t>(static_cast<std::int64_t>(x) + width * y)] = kind;
      if (kind != CellKind::Obstacle) ++free_cells;
    }
    if (static_cast<std::int64_t>(row.size()) != width)
      throw InputError(name, ln, static_cast<int>(std::min<std::int64_t>(static_cast<std::int64_t>(row.size()), width)) + 1,
                       "row " + std::to_string(y) + " has " + detail::count_of(static_cast<std::int64_t>(row.size()), "cell") + ", expected width " +
                           std::to_string(width));
  }
  for (detail::Line rest; cursor.next(rest);)
    if (rest.text.find_first_not_of(" \t") != std::string_view::npos)
      throw InputError(name, rest.number, 1, "extra data after the " + detail::count_of(height, "row") + " the header announced");
  detail::require_free_cell(free_cells, name, 5, 1);
  return World(static_cast<int>(width), static_cast<int>(height), 1, std::move(kinds));
}

std::string format_map(const World& world) {
  if (world.layers() > 1 || world.dimensions() == 3)
    throw InputError("a .map file holds only 2D worlds (this one " +
                     (world.layers() == 1 ? std::string("is 3D with one layer")
                                          : "has " + std::to_string(world.layers()) + " layers") +
                     ")");
  std::string out = "type octile\nheight " + std::to_string(world.height()) + "\nwidth " +
                    std::to_string(world.width()) + "\nmap\n";
  for (int y = 0; y < world.height(); ++y) {
    for (int x = 0; x < world.width(); ++x) out += world.is_free(world.index(x, y)) ? '.' : '@';
    out += '\n';
  }
  return out;
}

}  // namespace tilt::io
