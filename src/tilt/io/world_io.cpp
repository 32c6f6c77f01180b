// Format detection, file reading/writing and the largest-component filter (world_io.hpp).
#include "tilt/io/world_io.hpp"

#include <algorithm>
#include <filesystem>

#include "tilt/core/components.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/io/file_io.hpp"
#include "tilt/io/format_detect.hpp"

namespace tilt::io {
namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return s;
}

std::optional<Format> sniff(std::string_view b) {
  static constexpr unsigned char png_sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= 8 && std::equal(b.begin(), b.begin() + 8, reinterpret_cast<const char*>(png_sig))) return Format::Png;
  if (b.size() >= 3 && b[0] == 'P' && (b[2] == ' ' || b[2] == '\n' || b[2] == '\r' || b[2] == '\t' || b[2] == '#')) {
    if (b[1] == '1' || b[1] == '4') return Format::Pbm;
    if (b[1] == '2' || b[1] == '5') return Format::Pgm;
  }
  if (b.substr(0, 5) == "type ") return Format::Map;
  return std::nullopt;
}

}  // namespace

std::string_view to_string(Format f) {
  switch (f) {
    case Format::Tilt: return "tilt";
    case Format::Map: return "map";
    case Format::Pbm: return "pbm";
    case Format::Pgm: return "pgm";
    case Format::Png: return "png";
    case Format::Synchro: return "synchro";
  }
  return "?";
}

std::optional<Format> parse_format(std::string_view name) {
  const std::string n = lower(std::string(name));
  if (n == "tilt") return Format::Tilt;
  if (n == "map") return Format::Map;
  if (n == "pbm") return Format::Pbm;
  if (n == "pgm") return Format::Pgm;
  if (n == "png") return Format::Png;
  if (n == "synchro" || n == "aut") return Format::Synchro;
  return std::nullopt;
}

std::optional<Format> format_from_extension(const std::string& path) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext.size() < 2) return std::nullopt;
  return parse_format(std::string_view(ext).substr(1));
}

Format detect_format(std::string_view bytes, const std::string& name, std::optional<Format> forced) {
  if (forced) return *forced;
  if (const auto f = sniff(bytes)) return *f;
  return format_from_extension(name).value_or(Format::Tilt);
}

World parse_world(std::string_view bytes, const std::string& name, const ReadOptions& o) {
  const Format f = detect_format(bytes, name, o.format);
  World w = [&] {
    switch (f) {
      case Format::Map: return parse_map(bytes, name, o.swamp_water_blocked);
      case Format::Pbm:
      case Format::Pgm: return parse_pnm(bytes, name, o);
      case Format::Png: return parse_png(bytes, name, o);
      case Format::Synchro: throw InputError(name, 0, 0, "the synchro (.aut) format is write-only: it holds no grid");
      case Format::Tilt: break;
    }
    return parse_tilt(bytes, name);
  }();
  if (o.largest_component) w = keep_largest_component(w);
  return w;
}

World read_world(const std::string& path, const ReadOptions& o) { return parse_world(read_input(path), path, o); }

std::string format_world(const World& world, Format format, MoveKind move, const std::string& name) {
  switch (format) {
    case Format::Tilt: return format_tilt(world);
    case Format::Map: return format_map(world);
    case Format::Pbm: return format_pbm(world);
    case Format::Pgm: return format_pgm(world);
    case Format::Synchro: return format_synchro(world, move);
    case Format::Png: break;
  }
  throw InputError(name, 0, 0, "writing PNG is not supported (use .pbm or .pgm)");
}

void write_world(const World& world, const std::string& path, std::optional<Format> format, MoveKind move) {
  const Format f = format ? *format : format_from_extension(path).value_or(Format::Tilt);
  write_output(path, format_world(world, f, move, path));
}

World keep_largest_component(const World& world) {
  const Components comp = free_components(world);
  if (comp.count() <= 1) return world;
  // The first largest (components are numbered in order of their smallest cell).
  const auto best = static_cast<std::int32_t>(std::max_element(comp.sizes.begin(), comp.sizes.end()) - comp.sizes.begin());
  const auto in_best = [&](std::int32_t cell) { return comp.of(world, cell) == best; };
  const auto n = static_cast<std::size_t>(world.grid_size());
  std::vector<CellKind> kinds(n, CellKind::Obstacle);
  for (const auto i : world.free_cells())
    if (in_best(i)) kinds[static_cast<std::size_t>(i)] = world.kind(i);
  std::vector<std::int32_t> particles;
  for (const auto p : world.particles())
    if (in_best(p)) particles.push_back(p);
  World out(world.width(), world.height(), world.layers(), std::move(kinds), std::move(particles));
  if (world.dimensions() == 3) out.set_dimensions(3);
  for (const auto& [k, v] : world.metadata()) out.add_metadata(k, v);
  if (auto d = world.designated(); d && world.is_free(*d) && in_best(*d)) out.set_designated(d);
  return out;
}

}  // namespace tilt::io
