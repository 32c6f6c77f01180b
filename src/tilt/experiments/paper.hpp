#pragma once
// `tiltlab experiment paper` as one library call: reruns the experiments of Mahadev et al.
// (CASE 2016) on the worlds of a shared folder — or on generated stand-ins without one —
// and writes every table (CSV + Markdown) and figure (SVG + PNG) with tiltlab's numbers
// beside the paper's:
//   1. optimal (Alg. 1 BFS and the exact solver) against greedy (Alg. 2, five pair rules)
//      on the paper's 21 benchmark maps (paper: greedy needs 1.95x the optimum);
//   2. nodes expanded by Alg. 1 against free cells (paper: roughly exponential growth);
//   3. the five pair rules on the 8,493-cell leaf: unique positions against commands
//      (paper: "connect to first" wins, 50,607 commands);
//   4. the greedy rules on leaves of several sizes (paper: connect to first best at every size).
// Every plan is replayed by the independent validator before its length is reported.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tilt/core/limits.hpp"
#include "tilt/experiments/unit_sweep.hpp"

namespace tilt::experiments {

/// What to run and where to write it.
struct PaperRequest {
  /// Folder for the tables, figures and summary.md. Empty only for a shard's map (which
  /// keeps the results in its units file); InputError once the units are measured otherwise.
  std::string out = "experiment-paper";
  std::optional<std::string> shared;     ///< folder with worlds/ (none: generated stand-ins)
  bool quick = false;                    ///< small versions of every experiment (seconds)
  bool png = true;                       ///< PNG figures beside the SVG ones
  double seconds_per_run = 0;            ///< time limit per planner run; 0: 300 s, quick 10 s
  std::uint64_t seed = 1;                ///< the random pair rule's seed
};

/// What was written, with the headline numbers.
struct PaperResult {
  std::string out;          ///< the folder written
  std::string summary;      ///< its summary.md
  std::uint64_t runs = 0;   ///< planner runs
  double seconds = 0;
  nlohmann::json numbers;   ///< optimal_vs_greedy, leaf_strategies, leaf_sizes
  /// `tiltlab experiment paper --json`: the numbers plus out, shared, quick, runs, seconds.
  nlohmann::json to_json(const PaperRequest& request) const;
};

/// Runs the experiments under `budget` (its stop flag and deadline reach every search;
/// the per-run limit is the request's). The measurements are units — one map's runs
/// (Alg. 1, the exact solver, the five pair rules) or one pair rule on one leaf — run
/// through `map`; the tables and figures are built from their results, the same whichever
/// way they ran (the seconds aside); an empty map runs them one after another here. Throws InputError when the folder cannot be written,
/// std::runtime_error when a plan fails validation or two exact solvers disagree.
PaperResult run_paper(const PaperRequest& request, const Budget& budget, const UnitMap& map = {});

/// The options that decide the units and their results (shared, quick, the per-run limit,
/// the seed): the identity of a units file's lines (unit_sweep.hpp).
nlohmann::json paper_settings(const PaperRequest& request);

}  // namespace tilt::experiments
