// Moving AI .map (movingai.com/benchmarks/formats.html): header lines `type <name>`,
// `height H`, `width W` (either order), `map`, then H rows of exactly W characters.
// `.` `G` free; `@` `O` `T` blocked; `S` (swamp) `W` (water) free unless the reader is
// told otherwise. CRLF accepted. Every free cell holds a particle (the paper's setting).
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
  const auto lines = detail::split_lines(text, false);
  auto at = [&](std::size_t k) -> std::string_view { return k < lines.size() ? lines[k].text : std::string_view{}; };
  if (text.empty()) throw InputError(name, 1, 1, "empty file: expected a .map header 'type octile'");
  for (std::size_t k = 0; k < lines.size() && k < 4; ++k)
    for (std::size_t c = 0; c < lines[k].text.size(); ++c)
      if (detail::is_binary_byte(lines[k].text[c]))
        throw InputError(name, static_cast<int>(k) + 1, static_cast<int>(c) + 1,
                         "unexpected " + detail::show_char(lines[k].text[c]) + " in the .map header (binary file?)");
  std::string_view key, value;
  if (!split_header(at(0), key, value) || key != "type")
    throw InputError(name, 1, 1, "missing .map header: the first line must be 'type <name>' (e.g. 'type octile')");
  std::int64_t height = -1, width = -1;
  for (std::size_t k = 1; k <= 2; ++k) {
    const int ln = static_cast<int>(k) + 1;
    if (k >= lines.size()) throw InputError(name, ln, 1, "truncated .map header: expected 'height H' and 'width W'");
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
  if (lines.size() < 4) throw InputError(name, 4, 1, "truncated .map header: expected the line 'map'");
  if (at(3) != "map") throw InputError(name, 4, 1, "bad .map header: expected the line 'map'");
  detail::check_grid_size(width, height, 1, name, 2, 1);

  std::vector<CellKind> kinds(static_cast<std::size_t>(width * height), CellKind::Obstacle);
  std::int64_t free_cells = 0;
  for (std::int64_t y = 0; y < height; ++y) {
    const std::size_t k = static_cast<std::size_t>(4 + y);
    if (k >= lines.size() || (k + 1 == lines.size() && lines[k].text.empty() && y < height))
      throw InputError(name, static_cast<int>(k) + 1, 1,
                       "truncated map: expected " + std::to_string(height) + " rows, found " + std::to_string(y));
    const auto row = lines[k].text;
    for (std::size_t x = 0; x < row.size() && static_cast<std::int64_t>(x) < width; ++x) {
      const char c = row[x];
      CellKind kind = CellKind::Obstacle;
      switch (c) {
        case '.': case 'G': kind = CellKind::Free; break;
        case '@': case 'O': case 'T': break;
        case 'S': case 'W': kind = swamp_water_blocked ? CellKind::Obstacle : CellKind::Free; break;
        default:
          throw InputError(name, static_cast<int>(k) + 1, static_cast<int>(x) + 1,
                           "unknown map character " + detail::show_char(c) + " (expected . G @ O T S W)");
      }
      kinds[static_cast<std::size_t>(static_cast<std::int64_t>(x) + width * y)] = kind;
      if (kind != CellKind::Obstacle) ++free_cells;
    }
    if (static_cast<std::int64_t>(row.size()) != width)
      throw InputError(name, static_cast<int>(k) + 1,
                       static_cast<int>(std::min<std::int64_t>(static_cast<std::int64_t>(row.size()), width)) + 1,
                       "row " + std::to_string(y) + " has " + std::to_string(row.size()) + " cells, expected width " +
                           std::to_string(width));
  }
  for (std::size_t k = static_cast<std::size_t>(4 + height); k < lines.size(); ++k) {
    const auto rest = lines[k].text;
    if (rest.find_first_not_of(" \t") != std::string_view::npos)
      throw InputError(name, static_cast<int>(k) + 1, 1,
                       "extra data after the " + std::to_string(height) + " rows the header announced");
  }
  detail::require_free_cell(free_cells, name, 5, 1);
  return World(static_cast<int>(width), static_cast<int>(height), 1, std::move(kinds));
}

std::string format_map(const World& world) {
  if (world.layers() > 1 || world.dimensions() == 3)
    throw InputError("a .map file holds only 2D worlds (this one has " + std::to_string(world.layers()) + " layers)");
  std::string out = "type octile\nheight " + std::to_string(world.height()) + "\nwidth " +
                    std::to_string(world.width()) + "\nmap\n";
  for (int y = 0; y < world.height(); ++y) {
    for (int x = 0; x < world.width(); ++x) out += world.is_free(world.index(x, y)) ? '.' : '@';
    out += '\n';
  }
  return out;
}

}  // namespace tilt::io
