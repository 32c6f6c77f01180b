// Shared option handling for the commands (common.hpp): motion-model options, limits,
// world-reading options mapped onto tilt::io::ReadOptions, cells as JSON, JSON printing.
#include "cli/common.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <limits>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "tilt/core/goal.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/model_choice.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/geometry/wkt.hpp"
#include "tilt/io/file_io.hpp"
#include "tilt/io/format_detect.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::cli {

namespace {

// The value as the message shows it: a long one (a 309-digit number) only by its length.
std::string shown(const std::string& text) {
  return text.size() <= 24 ? "'" + text + "'" : "a " + std::to_string(text.size()) + "-character value";
}

std::string real_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

bool digits_only(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

// Signed integer options (none has a range of its own today): the int64 range.
CLI::Validator signed_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool minus = !text.empty() && text[0] == '-';
        std::int64_t v = 0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        if (digits_only(minus ? text.substr(1) : text) && r.ec == std::errc() && r.ptr == end) return "";
        return "expected an integer from " + std::to_string(std::numeric_limits<std::int64_t>::min()) + " to " +
               std::to_string(std::numeric_limits<std::int64_t>::max()) + ", got " + shown(text);
      },
      "", "number");
}

}  // namespace

CLI::Validator integer_in(std::uint64_t lo, std::uint64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        if (digits_only(text) && r.ec == std::errc() && r.ptr == end && v >= lo && v <= hi) return "";
        return "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + shown(text);
      },
      std::to_string(lo) + ".." + std::to_string(hi), "number");
}

CLI::Validator real_in(double lo, double hi, bool above_lo) {
  return CLI::Validator(
      [lo, hi, above_lo](std::string& text) -> std::string {
        double v = 0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        if (r.ec == std::errc() && r.ptr == end && std::isfinite(v) && (above_lo ? v > lo : v >= lo) && v <= hi)
          return "";
        return "expected a number " + (above_lo ? "above " + real_text(lo) + " and at most " : "from " + real_text(lo) + " to ") +
               real_text(hi) + ", got " + shown(text);
      },
      (above_lo ? "(" : "[") + real_text(lo) + ", " + real_text(hi) + "]", "number");
}

void apply_number_rule(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    bool has_rule = true;
    try {
      opt->get_validator("number");
    } catch (const CLI::OptionNotFound&) {
      has_rule = false;
    }
    if (has_rule) continue;
    const std::string type = opt->get_type_name();
    if (type == "UINT") opt->check(integer_in(0, std::numeric_limits<std::uint64_t>::max()));
    else if (type == "INT") opt->check(signed_integer());
    else if (type == "FLOAT") opt->check(real_in(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max()));
  }
  for (CLI::App* sub : app.get_subcommands({})) apply_number_rule(*sub);
}

ModelChoice ModelOptions::choice() const {
  ModelChoice c;
  if (!move.empty()) {
    c.move = parse_move_kind(move);
    if (!c.move) throw InputError("--model", 0, 0, "unknown move kind '" + move + "' (expected discrete or maximal)");
  }
  if (!particles.empty()) {
    c.size = parse_particle_size(particles);
    if (!c.size) throw InputError("--particles", 0, 0, "unknown particle size '" + particles + "' (expected small or large)");
  }
  if (no_sticky) c.sticky = false;
  return c;
}

Model ModelOptions::model(const World& world) const { return choose_model(world, choice()); }

bool ModelOptions::conflict(const World& world) const { return !conflict_note(world).empty(); }

std::string ModelOptions::conflict_note(const World& world) const {
  return override_note(world, choice(), "--model", "--particles", "--no-sticky");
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
      ->check(integer_in(0, std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  cmd->add_option("--max-memory-mb", limits.max_memory_mb,
                  memory_default_mb ? "Stop when the search's storage exceeds this (MiB; 0 or not given = " +
                                          std::to_string(memory_default_mb) + ")"
                                    : std::string("Stop when the search's storage exceeds this (MiB, 0 = no limit)"))
      ->check(integer_in(0, max_memory_mb_option))
      ->capture_default_str();
  cmd->add_option("--max-seconds", limits.max_seconds, "Stop after this many wall-clock seconds (0 = no limit)")
      ->check(real_in(0, max_seconds_option))
      ->capture_default_str();
}

void add_world_options(CLI::App* cmd, WorldOptions& o) {
  auto* g = cmd;
  g->add_option("--threshold", o.threshold, "Images: a pixel is free when brightness/max is above this")
      ->check(real_in(0.0, 0.999999))
      ->each([&o](const std::string&) { o.threshold_given = true; })
      ->capture_default_str();
  g->add_flag("--largest-component", o.largest_component, "Keep only the largest connected component of free space");
  g->add_option("--swamp-water", o.swamp_water, ".map files: whether S and W cells are free or blocked")
      ->check(CLI::IsMember({"free", "blocked"}))
      ->each([&o](const std::string&) { o.swamp_water_given = true; })
      ->capture_default_str();
  g->add_option("--crop", o.crop, "Images: keep only the rectangle X,Y,W,H (pixels) before anything else");
  g->add_option("--resize", o.resize, "Images: resample to a W x H grid first, e.g. 133x148");
  g->add_option("--resample", o.resample, "Images: how --resize samples: nearest (pixel at the cell centre) or average")
      ->check(CLI::IsMember({"nearest", "average"}))
      ->each([&o](const std::string&) { o.resample_given = true; })
      ->capture_default_str();
  g->add_option("--input-format", o.input_format, "Read the world as this format instead of detecting it")
      ->check(CLI::IsMember({"tilt", "map", "pbm", "pgm", "png", "wkt"}));
  g->add_option("--wkt-cell-size", o.cell_size,
                "WKT input (.wkt, POLYGON/MULTIPOLYGON): grid cell size; a cell is free when its square lies inside a polygon")
      ->check(real_in(0, std::numeric_limits<double>::max(), true));
}

namespace {

// An option the reader would ignore is refused (issue 24: --crop on .tilt was ignored).
void check_applies(const WorldOptions& o, const std::string& format) {
  const bool image = format == "pbm" || format == "pgm" || format == "png";
  const auto refuse = [&](const char* option, const char* applies) {
    throw InputError(option, 0, 0, std::string("applies to ") + applies + ", not to a " + format + " world");
  };
  if (!image) {
    if (!o.crop.empty()) refuse("--crop", "images (.pbm, .pgm, .png)");
    if (!o.resize.empty()) refuse("--resize", "images (.pbm, .pgm, .png)");
    if (o.resample_given) refuse("--resample", "images (.pbm, .pgm, .png)");
    if (o.threshold_given) refuse("--threshold", "images (.pbm, .pgm, .png)");
  }
  if (o.swamp_water_given && format != "map") refuse("--swamp-water", ".map files");
}

// The world as the options ask (WKT, or the readers with the image and map options).
World read_world_as_asked(const std::string& path, const WorldOptions& o) {
  const bool wkt = o.input_format == "wkt" || (path.size() > 4 && path.compare(path.size() - 4, 4, ".wkt") == 0);
  if (wkt) {
    check_applies(o, "wkt");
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
  const std::string bytes = io::read_input(path);
  check_applies(o, std::string(io::to_string(io::detect_format(bytes, path, r.format))));
  return io::parse_world(bytes, path, r);
}
}  // namespace

World load_world(const std::string& path, const WorldOptions& o) {
  try {
    return read_world_as_asked(path, o);
  } catch (const LimitReached& e) {  // the readers do not know the file's name
    throw LimitReached(e.reason, path + ": " + e.what());
  }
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

std::pair<unsigned, unsigned> parse_shard(const std::string& s) {
  const auto slash = s.find('/');
  auto number = [&](const std::string& t) -> unsigned {
    if (t.empty() || t.size() > 6 || t.find_first_not_of("0123456789") != std::string::npos)
      throw InputError("--shard", 0, 0, "expected K/N (1 <= K <= N), got '" + s + "'");
    return static_cast<unsigned>(std::stoul(t));
  };
  if (slash == std::string::npos) throw InputError("--shard", 0, 0, "expected K/N (1 <= K <= N), got '" + s + "'");
  const unsigned k = number(s.substr(0, slash)), n = number(s.substr(slash + 1));
  if (k == 0 || n == 0 || k > n) throw InputError("--shard", 0, 0, "expected K/N (1 <= K <= N), got '" + s + "'");
  return {k, n};
}

experiments::UnitOptions UnitCliOptions::options() const {
  experiments::UnitOptions u;
  u.jobs = jobs;
  if (!shard.empty()) std::tie(u.shard, u.shards) = parse_shard(shard);
  u.units_out = units_out;
  u.merge = merge;
  return u;
}

void add_unit_options(CLI::App* cmd, UnitCliOptions& o, const std::string& jobs_help) {
  cmd->add_option("--jobs", o.jobs, jobs_help)->check(integer_in(1, 1024))->capture_default_str();
  cmd->add_option("--shard", o.shard,
                  "Job arrays: run only the K-th of N shares of the units (K/N) into --units-out, then stop; "
                  "join the shards with --merge");
  cmd->add_option("--units-out", o.units_out,
                  "Write each unit's result as a JSON line to FILE.jsonl and stop (no other output); a rerun skips "
                  "the units already there");
  cmd->add_option("--merge", o.merge,
                  "Run nothing: take every unit from these --units-out files (the same options as the shards) "
                  "and write the outputs of one serial run")
      ->expected(1, -1);
}

}  // namespace tilt::cli
