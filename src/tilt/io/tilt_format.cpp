// The native .tilt text format (SPEC.md "Native world format", docs/formats.md):
// `#` obstacle, `.` free, `o` free with a particle, `T` target, `*` target with a particle;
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

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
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
  const auto lines = detail::split_lines(text, true);
  std::vector<std::vector<Line>> layers(1);
  std::vector<int> layer_start{1};  // line where each layer begins (for messages)
  std::vector<std::pair<std::string, std::string>> metadata;
  std::optional<Designation> deliver;
  bool declared_3d = false, no_particles = false;

  for (const auto& l : lines) {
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
      layers.emplace_back();
      layer_start.push_back(l.number + 1);
      continue;
    }
    layers.back().push_back(l);
  }
  // Empty lines at the end of a layer (e.g. before `---` or at the end of the file) are not rows.
  for (auto& layer : layers)
    while (!layer.empty() && layer.back().text.empty()) layer.pop_back();

  const std::int64_t height = static_cast<std::int64_t>(layers.front().size());
  if (layers.size() == 1 && height == 0) throw InputError(name, 1, 1, "empty world: no grid rows");
  std::int64_t width = 0;
  for (std::size_t z = 0; z < layers.size(); ++z) {
    if (layers[z].empty())
      throw InputError(name, layer_start[z], 1, "layer " + std::to_string(z + 1) + " has no grid rows");
    if (static_cast<std::int64_t>(layers[z].size()) != height)
      throw InputError(name, layers[z].front().number, 1,
                       "layer " + std::to_string(z + 1) + " has " + std::to_string(layers[z].size()) +
                           " rows but layer 1 has " + std::to_string(height) + " (all layers need the same height)");
    for (const auto& row : layers[z]) width = std::max<std::int64_t>(width, static_cast<std::int64_t>(row.text.size()));
  }
  const auto depth = static_cast<std::int64_t>(layers.size());
  if (width == 0) throw InputError(name, layers.front().front().number, 1, "world has no free cell");
  detail::check_grid_size(width, height, depth, name, 1, 1);

  std::vector<CellKind> kinds(static_cast<std::size_t>(width * height * depth), CellKind::Obstacle);
  std::vector<std::int32_t> particles;
  std::int64_t free_cells = 0;
  for (std::int64_t z = 0; z < depth; ++z) {
    for (std::int64_t y = 0; y < height; ++y) {
      const Line& row = layers[static_cast<std::size_t>(z)][static_cast<std::size_t>(y)];
      for (std::size_t x = 0; x < row.text.size(); ++x) {
        const auto i = static_cast<std::int32_t>(static_cast<std::int64_t>(x) + width * (y + height * z));
        const char c = row.text[x];
        switch (c) {
          case '#': break;
          case '.': kinds[static_cast<std::size_t>(i)] = CellKind::Free; break;
          case 'o': kinds[static_cast<std::size_t>(i)] = CellKind::Free; particles.push_back(i); break;
          case 'T': kinds[static_cast<std::size_t>(i)] = CellKind::Target; break;
          case '*': kinds[static_cast<std::size_t>(i)] = CellKind::Target; particles.push_back(i); break;
          default:
            throw InputError(name, row.number, static_cast<int>(x) + 1,
                             "unknown character " + detail::show_char(c) + " (expected # . o T * or ; comment)");
        }
        if (c != '#') ++free_cells;
      }
    }
  }
  detail::require_free_cell(free_cells, name, layers.front().front().number, 1);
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
  // Marks are needed unless every free cell holds a particle (the file's default).
  const bool mark = world.particles().size() != world.free_cells().size();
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
        }
      }
      out += '\n';
    }
  }
  return out;
}

}  // namespace tilt::io
