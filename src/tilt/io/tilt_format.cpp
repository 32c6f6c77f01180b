// The native .tilt text format (SPEC.md "Native world format", docs/formats.md):
// `#` obstacle, `.` free, `o` free with a particle, `T` target, `*` target with a particle,
// `E` exit, `X` sensitive (no particle can be marked on these two);
// `;` comment lines (`; deliver X,Y[,Z]`, `; dimensions 3`, `; particles none`, other
// `; key value` kept as metadata); ragged rows padded with obstacles; `---` between layers.
#include <algorithm>
#include <optional>

#include "tilt/core/input_error.hpp"
#include "tilt/io/parse_util.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::io {
namespace {

using detail::Line;

bool is_key_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.';
}

// Blanks around a comment's key and value: spaces, tabs and carriage returns (a value that
// ended in '\r' was kept, written back before the newline and then lost as the line end on
// the next read: a round trip that changed the world, fuzz_tilt 2026-12-24).
std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

struct Designation {
  std::int64_t x = 0, y = 0, z = 0;
  int coords = 0;
  int line = 0, col = 0;
};

// "X,Y" or "X,Y,Z" with non-negative integers.
std::optional<Designation> parse_coords(std::string_view v) {
  Designation d;
  std::int64_t* slots[3] = {&d.x, &d.y, &d.z};
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = v.find(',', pos);
    const std::string_view part = trim(v.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
    if (d.coords == 3 || !detail::parse_small_uint(part, *slots[d.coords])) return std::nullopt;
    ++d.coords;
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  if (d.coords < 2) return std::nullopt;
  return d;
}

}  // namespace

World parse_tilt(std::string_view text, const std::string& name) {
  // Two passes over the lines, keeping no table of them (memory: the grid, not the text).
  // Pass 1 reads the comments and measures the layers; the first bad layer is remembered
  // and reported only after every line was checked for binary data, as a table of lines
  // would have it.
  std::vector<std::pair<std::string, std::string>> metadata;
  std::optional<Designation> deliver;
  bool declared_3d = false, no_particles = false;
  std::int64_t width = 0, height = 0, depth = 0;
  int first_row_line = 0;  // the first row of layer 1 (for messages)
  std::optional<InputError> bad_layer;
  // The layer being read: where it starts, its first row, its rows up to the last non-empty
  // one (empty lines at the end of a layer, e.g. before `---` or at the end, are not rows).
  int layer_start = 1, layer_first_row = 0;
  std::int64_t rows = 0, rows_kept = 0;
  auto close_layer = [&] {
    ++depth;
    if (depth == 1) height = rows_kept, first_row_line = layer_first_row;
    if (bad_layer) return;
    const std::string z = std::to_string(depth);
    if (rows_kept == 0) {
      bad_layer = InputError(name, layer_start, 1, "layer " + z + " has no grid rows");
    } else if (rows_kept != height) {
      bad_layer = InputError(name, layer_first_row, 1,
                             "layer " + z + " has " + detail::count_of(rows_kept, "row") + " but layer 1 has " +
                                 std::to_string(height) + " (all layers need the same height)");
    }
  };
  detail::LineCursor cursor(text, true);
  for (Line l; cursor.next(l);) {
    // Binary data anywhere gives one clear message at the first bad byte.
    for (std::size_t c = 0; c < l.text.size(); ++c)
      if (detail::is_binary_byte(l.text[c]))
        throw InputError(name, l.number, static_cast<int>(c) + 1,
                         "unexpected " + detail::show_char(l.text[c]) + ": binary data, not a .tilt text world");
    if (!l.text.empty() && l.text.front() == ';') {
      const std::string_view rest = trim(l.text.substr(1));
      std::size_t k = 0;
      while (k < rest.size() && is_key_char(rest[k])) ++k;
      const std::string_view key = rest.substr(0, k);
      const std::string_view value = trim(rest.substr(k));
      const int value_col = static_cast<int>(value.data() - l.text.data()) + 1;
      if (key.empty() || (k < rest.size() && rest[k] != ' ' && rest[k] != '\t')) continue;  // plain comment
      if (key == "deliver") {
        if (deliver)
          throw InputError(name, l.number, 1, "second '; deliver' line (only one designated particle)");
        auto d = parse_coords(value);
        if (!d) throw InputError(name, l.number, value_col, "'; deliver' expects X,Y or X,Y,Z (non-negative integers)");
        d->line = l.number;
        d->col = value_col;
        deliver = d;
      } else if (key == "dimensions") {
        if (value == "3") {
          declared_3d = true;
        } else if (value != "2") {
          throw InputError(name, l.number, value_col, "'; dimensions' must be 2 or 3");
        }
      } else if (key == "particles" && value == "none") {
        no_particles = true;
      } else if (!value.empty()) {
        metadata.emplace_back(std::string(key), std::string(value));
      }
      continue;
    }
    if (l.text == "---") {
      close_layer();
      layer_start = l.number + 1;
      layer_first_row = 0;
      rows = rows_kept = 0;
      continue;
    }
    if (rows++ == 0) layer_first_row = l.number;
    if (!l.text.empty()) rows_kept = rows;
    width = std::max<std::int64_t>(width, static_cast<std::int64_t>(l.text.size()));
  }
  close_layer();
  if (depth == 1 && height == 0) throw InputError(name, 1, 1, "empty world: no grid rows");
  if (bad_layer) throw *bad_layer;
  if (width == 0) throw InputError(name, first_row_line, 1, "world has no free cell");
  detail::check_grid_size(width, height, depth, name, 1, 1);

  // Pass 2: the cells.
  std::vector<CellKind> kinds(static_cast<std::size_t>(width * height * depth), CellKind::Obstacle);
  std::vector<std::int32_t> particles;
  std::int64_t free_cells = 0, z = 0, y = 0;
  detail::LineCursor cells(text, true);
  for (Line row; cells.next(row);) {
    if (!row.text.empty() && row.text.front() == ';') continue;
    if (row.text == "---") {
      ++z, y = 0;
      continue;
    }
    for (std::size_t x = 0; x < row.text.size(); ++x) {  // only kept rows are non-empty: y < height
      const auto i = static_cast<std::int32_t>(static_cast<std::int64_t>(x) + width * (y + height * z));
      const char c = row.text[x];
      switch (c) {
        case '#': break;
        case '.': kinds[static_cast<std::size_t>(i)] = CellKind::Free; break;
        case 'o': kinds[static_cast<std::size_t>(i)] = CellKind::Free; particles.push_back(i); break;
        case 'T': kinds[static_cast<std::size_t>(i)] = CellKind::Target; break;
        case '*': kinds[static_cast<std::size_t>(i)] = CellKind::Target; particles.push_back(i); break;
        case 'E': kinds[static_cast<std::size_t>(i)] = CellKind::Exit; break;
        case 'X': kinds[static_cast<std::size_t>(i)] = CellKind::Sensitive; break;
        default:
          throw InputError(name, row.number, static_cast<int>(x) + 1,
                           "unknown character " + detail::show_char(c) + " (expected # . o T * E X or ; comment)");
      }
      if (c != '#') ++free_cells;
    }
    ++y;
  }
  detail::require_free_cell(free_cells, name, first_row_line, 1);
  if (no_particles && !particles.empty())
    throw InputError(name, 1, 1, "'; particles none' but the grid marks particles (o or *)");

  World world = (particles.empty() && !no_particles)
                    ? World(static_cast<int>(width), static_cast<int>(height), static_cast<int>(depth), std::move(kinds))
                    : World(static_cast<int>(width), static_cast<int>(height), static_cast<int>(depth), std::move(kinds),
                            std::move(particles));
  if (declared_3d) world.set_dimensions(3);
  for (auto& [k, v] : metadata) world.add_metadata(k, v);
  if (deliver) {
    if (deliver->coords == 3 && world.dimensions() != 3 && deliver->z != 0)
      throw InputError(name, deliver->line, deliver->col, "'; deliver' names layer " + std::to_string(deliver->z) +
                                                              " but the world has one layer");
    const std::int32_t i = (deliver->x >= width || deliver->y >= height || deliver->z >= depth)
                               ? no_cell
                               : world.index(static_cast<int>(deliver->x), static_cast<int>(deliver->y),
                                             static_cast<int>(deliver->z));
    if (i == no_cell)
      throw InputError(name, deliver->line, deliver->col, "'; deliver' cell is outside the grid");
    if (!std::binary_search(world.particles().begin(), world.particles().end(), i))
      throw InputError(name, deliver->line, deliver->col, "'; deliver' cell holds no particle");
    world.set_designated(i);
  }
  return world;
}

std::string format_tilt(const World& world) {
  std::string out;
  for (const auto& [k, v] : world.metadata()) out += "; " + k + " " + v + "\n";
  if (world.dimensions() == 3 && world.layers() == 1) out += "; dimensions 3\n";
  if (world.particles().empty()) out += "; particles none\n";
  if (auto d = world.designated()) {
    const Cell c = world.cell(*d);
    out += "; deliver " + std::to_string(c.x) + "," + std::to_string(c.y);
    if (world.dimensions() == 3) out += "," + std::to_string(c.z);
    out += "\n";
  }
  // Marks are needed unless every free cell except exits holds a particle (the default).
  const bool mark = world.particles() != world.default_particles();
  const Bitset occupied = world.initial();
  for (int z = 0; z < world.layers(); ++z) {
    if (z > 0) out += "---\n";
    for (int y = 0; y < world.height(); ++y) {
      for (int x = 0; x < world.width(); ++x) {
        const std::int32_t i = world.index(x, y, z);
        const bool p = mark && occupied.test(static_cast<std::size_t>(i));
        switch (world.kind(i)) {
          case CellKind::Obstacle: out += '#'; break;
          case CellKind::Free: out += p ? 'o' : '.'; break;
          case CellKind::Target: out += p ? '*' : 'T'; break;
          case CellKind::Exit: out += 'E'; break;
          case CellKind::Sensitive: out += 'X'; break;
        }
      }
      out += '\n';
    }
  }
  return out;
}

}  // namespace tilt::io
