// Shared option handling for the commands (common.hpp): motion-model options, limits,
// world-reading options mapped onto tilt::io::ReadOptions, cells as JSON, JSON printing.
#include "cli/common.hpp"

#include <algorithm>
#include <charconv>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "tilt/core/goal.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/geometry/wkt.hpp"
#include "tilt/io/file_io.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::cli {

namespace {

DeclaredModel declared(const World& w) {
  for (const auto& [k, v] : w.metadata())
    if (k == "model") return parse_declared_model(v, "; model");
  return {};
}

}  // namespace

Model ModelOptions::model() const { return resolve({}); }

Model ModelOptions::model(const World& world) const { return resolve(declared(world)); }

Model ModelOptions::resolve(const DeclaredModel& d) const {
  Model m;
  if (!move.empty()) {
    const auto mk = parse_move_kind(move);
    if (!mk) throw InputError("--model", 0, 0, "unknown move kind '" + move + "' (expected discrete or maximal)");
    m.move = *mk;
  } else if (d.move) {
    m.move = *d.move;
  }
  if (!particles.empty()) {
    const auto ps = parse_particle_size(particles);
    if (!ps) throw InputError("--particles", 0, 0, "unknown particle size '" + particles + "' (expected small or large)");
    m.size = *ps;
  } else if (d.size) {
    m.size = *d.size;
  }
  // Sticky targets apply to large particles; the engine ignores the flag without targets.
  m.sticky = m.size == ParticleSize::Large && !no_sticky && d.sticky.value_or(true);
  return m;
}

bool ModelOptions::conflict(const World& world) const { return !conflict_note(world).empty(); }

std::string ModelOptions::conflict_note(const World& world) const {
  const DeclaredModel d = declared(world);
  if (d.text.empty()) return "";
  std::string given;
  const auto add = [&](const std::string& s) { given += (given.empty() ? "" : " ") + s; };
  if (!move.empty() && d.move && parse_move_kind(move) != d.move) add("--model " + move);
  if (!particles.empty() && d.size && parse_particle_size(particles) != d.size) add("--particles " + particles);
  if (no_sticky && d.sticky.value_or(true) && d.size == ParticleSize::Large) add("--no-sticky");
  if (given.empty()) return "";
  return given + " overrides the world's '; model " + d.text + "'";
}

void add_model_options(CLI::App* cmd, ModelOptions& o) {
  cmd->add_option("--model", o.move,
                  "Move kind: discrete (one cell per command) or maximal (slide until blocked); default: the world's "
                  "'; model' line, else discrete")
      ->check(CLI::IsMember({"discrete", "maximal"}));
  cmd->add_option("--particles", o.particles,
                  "Particle size: small (merge) or large (block each other); default: the world's '; model' line, else small")
      ->check(CLI::IsMember({"small", "large"}));
  cmd->add_flag("--no-sticky", o.no_sticky, "Large particles: target cells do not absorb particles");
}

std::size_t GoalOptions::loss() const {
  if (allow_loss.empty()) return 0;
  if (allow_loss == "all") return any_loss;
  std::size_t k = 0;
  const auto* end = allow_loss.data() + allow_loss.size();
  const auto [p, ec] = std::from_chars(allow_loss.data(), end, k);
  if (ec != std::errc() || p != end || k == any_loss)
    throw InputError("--allow-loss", 0, 0, "expected a number of particles or 'all', got '" + allow_loss + "'");
  return k;
}

void add_goal_options(CLI::App* cmd, GoalOptions& o) {
  cmd->add_option("--allow-loss", o.allow_loss,
                  "Worlds with exits: allow up to K particles lost (all: any number, at least one remains); default 0");
  cmd->add_flag("--ignore-sensitive", o.ignore_sensitive, "Worlds with sensitive cells: particles may rest on them");
}

void add_limit_options(CLI::App* cmd, Limits& limits, std::uint64_t memory_default_mb) {
  cmd->add_option("--max-nodes", limits.max_nodes, "Stop after expanding this many configurations (0 = no limit)")
      ->capture_default_str();
  cmd->add_option("--max-memory-mb", limits.max_memory_mb,
                  memory_default_mb ? "Stop when the search's storage exceeds this (MiB; 0 or not given = " +
                                          std::to_string(memory_default_mb) + ")"
                                    : std::string("Stop when the search's storage exceeds this (MiB, 0 = no limit)"))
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
      ->check(CLI::IsMember({"tilt", "map", "pbm", "pgm", "png", "wkt"}));
  g->add_option("--wkt-cell-size", o.cell_size,
                "WKT input (.wkt, POLYGON/MULTIPOLYGON): grid cell size; a cell is free when its square lies inside a polygon")
      ->check(CLI::PositiveNumber);
}

World load_world(const std::string& path, const WorldOptions& o) {
  const bool wkt = o.input_format == "wkt" || (path.size() > 4 && path.compare(path.size() - 4, 4, ".wkt") == 0);
  if (wkt) {
    if (!(o.cell_size > 0)) throw InputError("--wkt-cell-size", 0, 0, "WKT input needs --wkt-cell-size S (S > 0; convert: --cell-size S)");
    return geometry::read_wkt_world(path, o.cell_size);
  }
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

void print_json(const nlohmann::json& j) {
  std::cout << j.dump() << "\n";
  io::finish_stdout();
}

void print_text(const nlohmann::json& j, std::initializer_list<const char*> keys) {
  for (const char* k : keys) {
    const auto it = j.find(k);
    if (it == j.end() || it->is_null()) continue;
    const std::string key = k;
    std::cout << key << ": ";
    if (it->is_string()) {
      const auto& v = it->get_ref<const std::string&>();
      std::cout << (v.empty() && key == "plan" ? "(empty)" : v);
    } else if (key == "seconds" && it->is_number()) {
      std::cout << format_seconds(it->get<double>());
    } else if (key == "upper_bounds" && it->is_array()) {
      std::string s;
      for (const auto& u : *it) s += (s.empty() ? "" : ", ") + std::to_string(u["length"].get<std::uint64_t>()) + " (" + u["algorithm"].get<std::string>() + ")";
      std::cout << (s.empty() ? "none" : s);
    } else {
      std::cout << it->dump();
    }
    std::cout << "\n";
  }
  io::finish_stdout();
}

namespace {
std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) {
  if (interrupted.exchange(true)) std::_Exit(130);  // the second Ctrl-C ends the process
}
}  // namespace

const std::atomic<bool>& interrupt_flag() { return interrupted; }

void install_interrupt_handler() { std::signal(SIGINT, on_interrupt); }

Budget command_budget(const Limits& limits) { return Budget(limits, &interrupted); }

void write_text_file(const std::string& path, const std::string& option, const std::string& text) {
  if (path == "-") {
    std::cout << text;
    io::finish_stdout();
    return;
  }
  (void)option;
  io::write_output(path, text);
}

}  // namespace tilt::cli
