#pragma once
// Plan files for `render --plan-file` and `replay --plan-file`: move letters with any
// whitespace, and comment lines starting with ';' or '#'. (A plan reader belongs in io if
// more commands need one; this one keeps FILE:LINE:COL errors for the render commands.)
#include <string>

#include "tilt/core/direction.hpp"

namespace tilt::render {

/// Reads a plan file; throws InputError(path, line, col, ...) on a bad letter or when the
/// file cannot be read. `dimensions` (2 or 3) limits the alphabet.
Plan read_plan_file(const std::string& path, int dimensions);

/// Parses plan text as read_plan_file does; `name` appears in errors.
Plan parse_plan_text(const std::string& text, int dimensions, const std::string& name);

}  // namespace tilt::render
