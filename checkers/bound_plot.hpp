#pragma once
// Log-log growth plots for the bound checkers: the runs of each family as markers, the
// fitted power law as a line, and the bound (each run's bound value, sorted by x) as a
// dashed line. Drawn with render::Plot (SVG, PNG or PDF by extension).
#include <string>
#include <vector>

#include "checkers/bound_checkers.hpp"

namespace tilt::checkers {

/// Draws one checker's growth plot to `path`; throws tilt::InputError on write errors.
void plot_report(const CheckerReport& report, const std::string& path);

/// The file for checker `name` when several plots share one --plot argument:
/// "out.svg" -> "out_theorem1_pair.svg".
std::string plot_path_for(const std::string& path, const std::string& name);

}  // namespace tilt::checkers
