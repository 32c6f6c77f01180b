#pragma once
// `check bounds` and `check worst` as library calls (issue 17), with their JSON built once
// for the program and the Python package (`tiltlab check bounds|worst --json`).
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "checkers/bound_checkers.hpp"
#include "checkers/bound_stats.hpp"
#include "checkers/worst_search.hpp"

namespace tilt::checkers {

/// Runs the bound checkers over the sweep. Throws InputError for an unknown family
/// (--family) or checker (--checker, listing the valid names), a size a family refuses, and
/// a sweep in which no world ran (--sizes: the checkers, families and sizes have nothing in
/// common).
std::vector<CheckerReport> run_bounds(const SweepOptions& sweep);
/// "theorem1_pair, theorem1_swarm, ...".
std::string checker_list();
/// `tiltlab check bounds --json`: holds, quick, seeds, and one object per checker.
nlohmann::json bounds_json(const std::vector<CheckerReport>& reports, const SweepOptions& sweep);

/// The worst case found in each square box of side min_side..max_side.
struct WorstSweep {
  WorstOptions options;  ///< the search's settings (width and height: the last side)
  struct Row {
    int side = 0;
    WorstResult result;
  };
  std::vector<Row> rows;
  LogLogFit fit;  ///< commands against n = side^2 over the valid rows with commands
};
/// Runs worst_search for every side (InputError naming --sizes unless 1 <= min_side <=
/// max_side <= 64).
WorstSweep run_worst(const WorstOptions& options, int min_side, int max_side);
/// `tiltlab check worst --json`: objective, strategy (collect_ab objectives), iterations,
/// seed, exponent, worlds (side, n, free_cells, commands, score, cerny, cubic_bound, valid,
/// optimal), the fit and bound_exponent.
nlohmann::json worst_json(const WorstSweep& sweep);

}  // namespace tilt::checkers
