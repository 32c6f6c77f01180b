#pragma once
// DIMACS CNF reader for real files (SATLIB and competition style): `c` comment lines
// anywhere, a `p cnf V C` header with any spacing, clauses spanning lines, the SATLIB
// trailer (a line `%` then `0`: reading stops at `%`), a missing final `0`. Any clause
// width is accepted (the reduction supports every width directly, see docs/reductions.md).
// Errors are tilt::InputError with FILE:LINE:COL.
#include <cstdint>
#include <string>
#include <string_view>

#include "reductions/cnf.hpp"

namespace tilt::reductions {

/// Largest DIMACS file read_dimacs accepts (32 MiB). A clause costs the reader about 14
/// bytes per byte of text (a vector per clause), and a formula whose world fits the grid
/// limit has well under a million literal occurrences (a few MB of text).
inline constexpr std::uint64_t max_dimacs_bytes = std::uint64_t{1} << 25;
/// Most variables a header may declare (10^5): consumers size tables by the declared
/// count (Z3 in `reduce --verify` makes one constant per variable: 1.7 GB and 18 s for 10^6,
/// ~8 GB for 10^8), while a formula whose reduction fits a world has fewer than 200
/// occurring variables.
inline constexpr std::int64_t max_dimacs_variables = 100000;

/// Parses DIMACS CNF text; `name` appears in error messages. Throws InputError for: no
/// header, a malformed or second header, a non-numeric token, a literal out of range, an
/// empty clause (a `0` closing no literal), a clause count different from the header's.
Cnf parse_dimacs(std::string_view text, const std::string& name);

/// Reads a DIMACS CNF file (see parse_dimacs); throws InputError when it cannot be read or
/// is larger than max_dimacs_bytes.
Cnf read_dimacs(const std::string& path);

}  // namespace tilt::reductions
