// Shared option handling for the commands (common.hpp): motion-model options, limits,
// world-reading options mapped onto tilt::io::ReadOptions, cells as JSON, JSON printing.
#include "cli/common.hpp"

#include <algorithm>
#include <iostream>

#include "tilt/core/input_error.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::cli {

Model ModelOptions::model() const {
  Model m;
  const auto mk = parse_move_kind(move);
  if (!mk) throw InputError("--model", 0, 0, "unknown move kind '" + move + "' (expected discrete or maximal)");
  const auto ps = parse_particle_size(particles);
  if (!ps) throw InputError("--particles", 0, 0, "unknown particle size '" + particles + "' (expected small or large)");
  m.move = *mk;
  m.size = *ps;
  // Sticky targets apply to large particles; the engine ignores the flag without targets.
  m.sticky = m.size == ParticleSize::Large && !no_sticky;
  return m;
}

void add_model_options(CLI::App* cmd, ModelOptions& o) {
  cmd->add_option("--model", o.move, "Move kind: discrete (one cell per command) or maximal (slide until blocked)")
      ->check(CLI::IsMember({"discrete", "maximal"}))
      ->capture_default_str();
  cmd->add_option("--particles", o.particles, "Particle size: small (merge) or large (block each other)")
      ->check(CLI::IsMember({"small", "large"}))
      ->capture_default_str();
  cmd->add_flag("--no-sticky", o.no_sticky, "Large particles: target cells do not absorb particles");
}

void add_limit_options(CLI::App* cmd, Limits& limits) {
  cmd->add_option("--max-nodes", limits.max_nodes, "Stop after expanding this many configurations (0 = no limit)")
      ->capture_default_str();
  cmd->add_option("--max-memory-mb", limits.max_memory_mb, "Stop when the search's storage exceeds this (MiB, 0 = no limit)")
      ->capture_default_str();
  cmd->add_option("--max-seconds", limits.max_seconds, "Stop after this many wall-clock seconds (0 = no limit)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

void add_world_options(CLI::App* cmd, WorldOptions& o) {
  auto* g = cmd;
  g->add_option("--threshold", o.threshold, "Images: a pixel is free when brightness/max is above this")
      ->check(CLI::Range(0.0, 0.999999))
      ->capture_default_str();
  g->add_flag("--largest-component", o.largest_component, "Keep only the largest connected component of free space");
  g->add_option("--swamp-water", o.swamp_water, ".map files: whether S and W cells are free or blocked")
      ->check(CLI::IsMember({"free", "blocked"}))
      ->capture_default_str();
  g->add_option("--crop", o.crop, "Images: keep only the rectangle X,Y,W,H (pixels) before anything else");
  g->add_option("--resize", o.resize, "Images: resample to a W x H grid first, e.g. 133x148");
  g->add_option("--resample", o.resample, "Images: how --resize samples: nearest (pixel at the cell centre) or average")
      ->check(CLI::IsMember({"nearest", "average"}))
      ->capture_default_str();
  g->add_option("--input-format", o.input_format, "Read the world as this format instead of detecting it")
      ->check(CLI::IsMember({"tilt", "map", "pbm", "pgm", "png"}));
}

World load_world(const std::string& path, const WorldOptions& o) {
  io::ReadOptions r;
  r.threshold = o.threshold;
  r.largest_component = o.largest_component;
  r.swamp_water_blocked = o.swamp_water == "blocked";
  r.resample = o.resample == "average" ? io::Resample::Average : io::Resample::Nearest;
  if (!o.resize.empty()) {
    const auto x = o.resize.find_first_of("xX");
    auto number = [&](const std::string& s) -> int {
      if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) return -1;
      return std::stoi(s);
    };
    const int w = x == std::string::npos ? -1 : number(o.resize.substr(0, x));
    const int h = x == std::string::npos ? -1 : number(o.resize.substr(x + 1));
    if (w <= 0 || h <= 0) throw InputError("--resize", 0, 0, "expected WxH with positive integers, got '" + o.resize + "'");
    r.resize_width = w;
    r.resize_height = h;
  }
  if (!o.crop.empty()) {
    std::vector<int> v;
    std::size_t pos = 0;
    while (v.size() < 5) {
      const auto comma = o.crop.find(',', pos);
      const std::string part = o.crop.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
      if (part.empty() || part.size() > 6 || part.find_first_not_of("0123456789") != std::string::npos) break;
      v.push_back(std::stoi(part));
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
    if (v.size() != 4 || v[2] <= 0 || v[3] <= 0 ||
        std::count(o.crop.begin(), o.crop.end(), ',') != 3)
      throw InputError("--crop", 0, 0, "expected X,Y,W,H (non-negative integers, W and H positive), got '" + o.crop + "'");
    r.crop_x = v[0];
    r.crop_y = v[1];
    r.crop_width = v[2];
    r.crop_height = v[3];
  }
  if (!o.input_format.empty()) r.format = io::parse_format(o.input_format);
  return io::read_world(path, r);
}

nlohmann::json cell_json(const World& w, std::int32_t i) {
  const Cell c = w.cell(i);
  if (w.dimensions() == 3) return nlohmann::json::array({c.x, c.y, c.z});
  return nlohmann::json::array({c.x, c.y});
}

std::int32_t parse_cell(const World& w, const std::string& text, const std::string& what) {
  std::vector<long> v;
  std::size_t pos = 0;
  while (true) {
    const auto comma = text.find(',', pos);
    const std::string part = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(what, 0, 0, "expected a cell X,Y" + std::string(w.dimensions() == 3 ? ",Z" : "") + ", got '" + text + "'");
    v.push_back(std::stol(part));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  const bool three = w.dimensions() == 3;
  if (v.size() != 2 && !(three && v.size() == 3) && !(!three && v.size() == 3 && v[2] == 0))
    throw InputError(what, 0, 0, "expected a cell X,Y" + std::string(three ? ",Z" : "") + ", got '" + text + "'");
  const long z = v.size() == 3 ? v[2] : 0;
  if (v[0] >= w.width() || v[1] >= w.height() || z >= w.layers())
    throw InputError(what, 0, 0, "cell " + text + " is outside the " + std::to_string(w.width()) + " x " +
                                     std::to_string(w.height()) +
                                     (w.layers() > 1 ? " x " + std::to_string(w.layers()) : std::string()) + " grid");
  const auto i = w.index(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(z));
  if (!w.is_free(i)) throw InputError(what, 0, 0, "cell " + text + " is an obstacle");
  return i;
}

std::size_t parse_frames_every(const std::string& s, std::size_t plan_length) {
  if (s == "auto") return plan_length <= 8 ? 1 : plan_length / 8 + (plan_length % 8 != 0);
  if (s == "all") return 1;
  if (s == "ends") return 0;
  if (s.rfind("every:", 0) == 0) {
    const std::string k = s.substr(6);
    if (!k.empty() && k.size() <= 9 && k.find_first_not_of("0123456789") == std::string::npos) {
      const std::size_t v = std::stoul(k);
      if (v > 0) return v;
    }
  }
  throw InputError("--frames", 0, 0, "expected every:K (K >= 1), all, ends or auto, got '" + s + "'");
}

void print_json(const nlohmann::json& j) { std::cout << j.dump() << "\n"; }

}  // namespace tilt::cli
