#pragma once
// Helpers of the limits/determinism/replay tests: run tiltlab, parse its JSON, and write the
// scratch worlds the tests use (a generated 400-cell polyomino, a 22 x 22 room of large
// particles, a small CNF) into one per-process scratch folder.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <string>
#include <vector>
#include <unistd.h>

#include <gtest/gtest.h>

#include "cli/run_program.hpp"

namespace tilt::test::limits {

/// The scratch folder of this test process (created on first use).
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("tilt_limits_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Runs tiltlab with `args`.
inline ProgramResult tiltlab(std::vector<std::string> args, double timeout = 300) {
  args.insert(args.begin(), TILTLAB_EXE);
  return run_program(args, timeout);
}

/// A process that ended by itself: not killed by the test's timeout, nor by a signal.
inline void expect_stopped_by_itself(const ProgramResult& r) {
  EXPECT_FALSE(r.timed_out) << "killed by the test's timeout";
  EXPECT_EQ(r.signal, 0) << "ended by signal " << r.signal << "\nstderr: " << r.err;
}

/// Parses the one JSON object a --json command printed (fails the test on bad JSON).
inline nlohmann::json json_of(const ProgramResult& r) {
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON (" << e.what() << "): " << r.out << "\nstderr: " << r.err;
    return nlohmann::json::object();
  }
}

/// Writes `text` to scratch()/name and returns the path.
inline std::string write_file(const std::string& name, const std::string& text) {
  const auto p = scratch() / name;
  std::ofstream(p) << text;
  return p.string();
}

/// `tiltlab generate polyomino --size 400 --seed 1` (every free cell holds a particle).
inline std::string poly400() {
  static const std::string path = [] {
    const auto p = (scratch() / "poly400.tilt").string();
    const auto r = tiltlab({"generate", "polyomino", "--size", "400", "--seed", "1", "-o", p});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return p;
  }();
  return path;
}

/// A 22 x 22 walled room, obstacles with probability 0.12 and particles with 0.3 per inner
/// cell (fixed seed 5): 352 free cells, about 110 large particles, far beyond any full
/// configuration search.
inline std::string large_room() {
  static const std::string path = [] {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    std::string t;
    for (int y = 0; y < 22; ++y) {
      for (int x = 0; x < 22; ++x) {
        if (x == 0 || y == 0 || x == 21 || y == 21) t += '#';
        else if (u(rng) < 0.12) t += '#';
        else if (u(rng) < 0.3) t += 'o';
        else t += '.';
      }
      t += '\n';
    }
    return write_file("large_room.tilt", t);
  }();
  return path;
}

/// The 3 x 3 room with a pillar-free interior used by the determinism and replay tests.
inline std::string small_room() {
  static const std::string path = write_file("small_room.tilt", "######\n#o..o#\n#.#..#\n#o..o#\n######\n");
  return path;
}

/// Removes timing and machine-dependent fields (seconds, memory, solver statistics) at any
/// depth, so that two runs can be compared byte for byte. Free-text notes may quote a
/// duration ("pair graph built in 0.000085 s"): such "<number> s" spans become "<t> s".
inline void strip_timing(nlohmann::json& j) {
  if (j.is_string()) {
    static const std::regex duration(R"([0-9]+(\.[0-9]+)?(e-?[0-9]+)? s\b)");
    j = std::regex_replace(j.get<std::string>(), duration, "<t> s");
  } else if (j.is_object()) {
    for (const char* k : {"seconds", "peak_memory_mb", "memory_mb", "solver_stats"}) j.erase(k);
    for (auto& [k, v] : j.items()) strip_timing(v);
  } else if (j.is_array()) {
    for (auto& v : j) strip_timing(v);
  }
}

}  // namespace tilt::test::limits
