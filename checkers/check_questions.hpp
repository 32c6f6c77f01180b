#pragma once
// `check bounds` and `check worst` as library calls (issue 17), with their JSON built once
// for the program and the Python package (`tiltlab check bounds|worst --json`).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "checkers/bound_checkers.hpp"
#include "checkers/bound_stats.hpp"
#include "checkers/worst_search.hpp"

namespace tilt::checkers {

/// Runs work(i) for every i < n and returns the outputs in index order: how a sweep's
/// independent units are spread over processes (experiments::map_in_children, MPI ranks)
/// without the checkers knowing how. Empty: one after another in this process, no text.
using TaskMap = std::function<std::vector<std::string>(std::size_t n, const std::function<std::string(std::size_t)>& work)>;

/// Runs the bound checkers over the sweep, its units through `map` when given (each
/// unit's runs travel as JSON; the reports are the same as without). Throws InputError for an unknown family
/// (--family) or checker (--checker, listing the valid names), a size a family refuses, and
/// a sweep in which no world ran (--sizes: the checkers, families and sizes have nothing in
/// common).
std::vector<CheckerReport> run_bounds(const SweepOptions& sweep, const TaskMap& map = {});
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
/// Runs worst_search for every side, the sides through `map` when given (the sides are
/// independent chains; the same answer as without for a seed) (InputError naming --sizes unless 1 <= min_side <=
/// max_side <= 64).
WorstSweep run_worst(const WorstOptions& options, int min_side, int max_side, const TaskMap& map = {});
/// `tiltlab check worst --json`: objective, strategy (collect_ab objectives), iterations,
/// seed, exponent, worlds (side, n, free_cells, commands, score, cerny, cubic_bound, valid,
/// optimal), the fit and bound_exponent.
nlohmann::json worst_json(const WorstSweep& sweep);

/// A unit's runs as JSON and back (what a child or a rank sends); lossless, an infinite
/// ratio included.
nlohmann::json unit_runs_json(const BoundUnitRuns& runs);
BoundUnitRuns unit_runs_from_json(const nlohmann::json& j);
/// A worst_search result as JSON and back (the world as .tilt text); lossless.
nlohmann::json worst_result_json(const WorstResult& r);
WorstResult worst_result_from_json(const nlohmann::json& j);

}  // namespace tilt::checkers
