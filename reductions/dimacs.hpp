#pragma once
// DIMACS CNF reader for real files (SATLIB and competition style): `c` comment lines
// anywhere, a `p cnf V C` header with any spacing, clauses spanning lines, the SATLIB
// trailer (a line `%` then `0`: reading stops at `%`), a missing final `0`. Any clause
// width is accepted (the reduction supports every width directly, see docs/reductions.md).
// Errors are tilt::InputError with FILE:LINE:COL.
#include <string>
#include <string_view>

#include "reductions/cnf.hpp"

namespace tilt::reductions {

/// Parses DIMACS CNF text; `name` appears in error messages. Throws InputError for: no
/// header, a malformed or second header, a non-numeric token, a literal out of range, an
/// empty clause (a `0` closing no literal), a clause count different from the header's.
Cnf parse_dimacs(std::string_view text, const std::string& name);

/// Reads a DIMACS CNF file (see parse_dimacs); throws InputError when it cannot be read.
Cnf read_dimacs(const std::string& path);

}  // namespace tilt::reductions
