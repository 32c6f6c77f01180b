// Expanding the inputs of a sweep into loaded worlds (bench_inputs.hpp).
#include "tilt/experiments/bench_inputs.hpp"

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "tilt/core/input_error.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::experiments {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t max_list_values = 100000;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (true) {
    const auto at = s.find(sep, pos);
    out.push_back(s.substr(pos, at == std::string::npos ? std::string::npos : at - pos));
    if (at == std::string::npos) return out;
    pos = at + 1;
  }
}

std::uint64_t parse_number(const std::string& s, const std::string& what, const std::string& whole) {
  if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(what, 0, 0, "expected numbers like 1..3, 10,20 or 100..300/50, got '" + whole + "'");
  return std::stoull(s);
}

bool is_world_file(const fs::path& p) {
  const auto ext = p.extension().string();
  return ext == ".tilt" || ext == ".map" || ext == ".pbm" || ext == ".pgm" || ext == ".png";
}

WorldSource load_file(const std::string& path) { return {path, io::read_world(path)}; }

std::vector<WorldSource> expand_family(const std::string& input) {
  const auto parts = split(input, ':');
  const std::string& family = parts[0];
  if (parts.size() < 2 || parts[1].empty())
    throw InputError(input, 0, 0, "a family input needs sizes, e.g. " + family + ":10..30");
  const auto sizes = parse_number_list(parts[1], input);
  std::vector<std::uint64_t> seeds{1};
  generate::FamilyOptions options;
  for (std::size_t k = 2; k < parts.size(); ++k) {
    const auto eq = parts[k].find('=');
    const std::string key = parts[k].substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : parts[k].substr(eq + 1);
    try {
      if (key == "seeds" || key == "seed") {
        seeds = parse_number_list(value, input);
      } else if (key == "loops") {
        options.loops = std::stod(value);
      } else if (key == "density") {
        options.density = std::stod(value);
      } else if (key == "target") {
        options.target = generate::parse_target_placement(value);
        if (!options.target) throw InputError(input, 0, 0, "unknown target placement '" + value + "'");
      } else {
        throw InputError(input, 0, 0, "unknown family option '" + parts[k] + "' (expected seeds=, loops=, density= or target=)");
      }
    } catch (const std::logic_error&) {  // stod on bad text
      throw InputError(input, 0, 0, "bad value in '" + parts[k] + "'");
    }
  }
  if (sizes.size() * seeds.size() > max_list_values)
    throw InputError(input, 0, 0, "more than " + std::to_string(max_list_values) + " worlds");
  std::vector<WorldSource> out;
  for (const auto size : sizes) {
    for (const auto seed : seeds) {
      std::string name = family + ":" + std::to_string(size) + ":seed=" + std::to_string(seed);
      for (std::size_t k = 2; k < parts.size(); ++k)
        if (parts[k].rfind("seed", 0) != 0) name += ":" + parts[k];
      try {
        if (size > static_cast<std::uint64_t>(generate::max_family_size)) throw std::invalid_argument("size too large");
        out.push_back({name, generate::generate(family, static_cast<int>(size), seed, options)});
      } catch (const std::invalid_argument& e) {
        throw InputError(input, 0, 0, e.what());
      }
    }
  }
  return out;
}

std::vector<WorldSource> expand_list_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot read the list file");
  std::vector<WorldSource> out;
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    auto part = expand_input(line.substr(start));
    for (auto& w : part) out.push_back(std::move(w));
  }
  return out;
}

}  // namespace

std::vector<std::uint64_t> parse_number_list(const std::string& text, const std::string& what) {
  std::vector<std::uint64_t> out;
  for (const auto& item : split(text, ',')) {
    const auto dots = item.find("..");
    if (dots == std::string::npos) {
      out.push_back(parse_number(item, what, text));
      continue;
    }
    const auto slash = item.find('/', dots);
    const auto lo = parse_number(item.substr(0, dots), what, text);
    const auto hi = parse_number(item.substr(dots + 2, slash == std::string::npos ? std::string::npos : slash - dots - 2), what, text);
    const auto step = slash == std::string::npos ? 1 : parse_number(item.substr(slash + 1), what, text);
    if (hi < lo || step == 0) throw InputError(what, 0, 0, "empty range in '" + text + "'");
    if ((hi - lo) / step + 1 + out.size() > max_list_values)
      throw InputError(what, 0, 0, "more than " + std::to_string(max_list_values) + " values in '" + text + "'");
    for (std::uint64_t v = lo; v <= hi; v += step) out.push_back(v);
  }
  if (out.size() > max_list_values) throw InputError(what, 0, 0, "more than " + std::to_string(max_list_values) + " values");
  return out;
}

bool is_family_input(const std::string& input) {
  const auto colon = input.find(':');
  return colon != std::string::npos && generate::is_family(input.substr(0, colon)) && !fs::exists(input);
}

std::vector<WorldSource> expand_input(const std::string& input) {
  if (input.empty()) throw InputError("WORLD", 0, 0, "empty input name");
  if (input[0] == '@') return expand_list_file(input.substr(1));
  if (is_family_input(input)) return expand_family(input);
  std::error_code ec;
  if (fs::is_directory(input, ec)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(input, ec))
      if (e.is_regular_file() && is_world_file(e.path())) files.push_back(e.path());
    if (ec) throw InputError(input, 0, 0, "cannot read the folder: " + ec.message());
    if (files.empty()) throw InputError(input, 0, 0, "no world files (.tilt .map .pbm .pgm .png) in this folder");
    std::sort(files.begin(), files.end());
    std::vector<WorldSource> out;
    for (const auto& f : files) out.push_back(load_file(f.lexically_normal().string()));
    return out;
  }
  if (fs::exists(input, ec)) return {load_file(input)};
  if (input.find_first_of("*?[") != std::string::npos) {
    glob_t g{};
    const int rc = ::glob(input.c_str(), 0, nullptr, &g);
    std::vector<std::string> files;
    for (std::size_t k = 0; rc == 0 && k < g.gl_pathc; ++k) files.emplace_back(g.gl_pathv[k]);
    ::globfree(&g);
    if (files.empty()) throw InputError(input, 0, 0, "no file matches this pattern");
    std::vector<WorldSource> out;  // glob(3) sorts the names
    for (const auto& f : files)
      if (fs::is_regular_file(f)) out.push_back(load_file(f));
    return out;
  }
  const auto colon = input.find(':');
  if (colon != std::string::npos && colon > 0) {
    std::string names;
    for (const auto& n : generate::family_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(input, 0, 0, "no such file, and '" + input.substr(0, colon) + "' is not a family (" + names + ")");
  }
  throw InputError(input, 0, 0, "no such file or folder");
}

std::vector<WorldSource> expand_inputs(const std::vector<std::string>& inputs) {
  std::vector<WorldSource> out;
  std::set<std::string> seen;
  for (const auto& input : inputs)
    for (auto& w : expand_input(input))
      if (seen.insert(w.name).second) out.push_back(std::move(w));
  return out;
}

std::string world_hash(const World& w) {
  // FNV-1a over the content; fixed-width little-endian fields, so every platform agrees.
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](std::uint64_t v, int bytes) {
    for (int k = 0; k < bytes; ++k) {
      h ^= (v >> (8 * k)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  mix(static_cast<std::uint64_t>(w.width()), 4);
  mix(static_cast<std::uint64_t>(w.height()), 4);
  mix(static_cast<std::uint64_t>(w.layers()), 4);
  mix(static_cast<std::uint64_t>(w.dimensions()), 1);
  for (std::int32_t i = 0; i < w.grid_size(); ++i) mix(static_cast<std::uint64_t>(w.kind(i)), 1);
  mix(w.particles().size(), 8);
  for (const auto p : w.particles()) mix(static_cast<std::uint64_t>(p), 4);
  mix(w.designated() ? static_cast<std::uint64_t>(*w.designated()) + 1 : 0, 4);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace tilt::experiments
