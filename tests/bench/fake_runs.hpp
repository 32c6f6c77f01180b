#pragma once
// A stand-in for plan::collect in the runner's tests (bench_runner_test.cpp and the MPI
// probe program): a deterministic answer from the world and the run's settings, so that
// the runner's machinery is tested apart from the planners.
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "tilt/core/input_error.hpp"
#include "tilt/experiments/bench.hpp"

namespace tilt::test {

// A stand-in for plan::collect: a deterministic answer from the world and settings;
// algorithm "crash" dies in the run's process, "flaky" dies unless a marker file exists.
inline experiments::RunKind fake_runs(const std::string& marker = "") {
  experiments::RunKind k;
  k.check = [](const std::string& a) {
    if (a != "one" && a != "two" && a != "crash" && a != "flaky") throw InputError("--algorithms", 0, 0, "unknown '" + a + "'");
  };
  k.run = [marker](const World& w, const experiments::RunSpec& r, const experiments::BenchSettings&) {
    if (r.algorithm == "crash" || (r.algorithm == "flaky" && !std::filesystem::exists(marker))) std::raise(SIGSEGV);
    const std::size_t len = static_cast<std::size_t>(w.free_count()) % 5 + r.seed + (r.algorithm == "two" ? 1 : 0);
    nlohmann::json j;
    j["status"] = "found";
    j["length"] = len;
    j["plan"] = std::string(len, r.model == "maximal" ? 'r' : 'u');
    j["verified"] = true;
    j["seconds"] = 0.001 * static_cast<double>(len);
    j["algorithm"] = "not-the-key";  // a run may not rename its row
    return j;
  };
  return k;
}

/// The fake sweep of the tests: 4 worlds x the algorithms x 2 models x 2 seeds.
inline experiments::BenchSettings fake_settings(std::vector<std::string> algorithms) {
  experiments::BenchSettings s;
  s.inputs = {"maze:2..4", "comb:3"};
  s.algorithms = std::move(algorithms);
  s.models = {"discrete", "maximal"};
  s.seeds = {1, 2};
  return s;
}

}  // namespace tilt::test
