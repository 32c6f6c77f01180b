#pragma once
// A CNF formula in DIMACS terms (variables 1..V, literal v or -v) and the few facts about
// it that the reduction and its tests need: evaluation under an assignment, clause widths.
#include <cstdint>
#include <string>
#include <vector>

namespace tilt::reductions {

/// A formula in conjunctive normal form; literals are DIMACS integers (never 0).
struct Cnf {
  int variables = 0;                     ///< V of the `p cnf V C` header
  std::vector<std::vector<int>> clauses; ///< each clause: its literals in file order
};

/// An assignment: value[v] for v in 1..variables (value[0] unused).
using Assignment = std::vector<bool>;

/// Whether `a` (size variables+1) satisfies every clause of `f`.
bool satisfies(const Cnf& f, const Assignment& a);

/// Largest clause width (0 for no clauses).
std::size_t max_width(const Cnf& f);

/// Parses an assignment given as DIMACS literals ("1 -2 3", commas allowed, a final 0
/// ignored); unmentioned variables are false. Throws InputError("--assignment", 1, col, ...)
/// for a non-numeric token, a literal out of range, or a variable given both signs.
Assignment parse_assignment(const std::string& text, int variables);

/// "1 clause", "3 clauses": a count with its noun, for messages.
std::string counted(std::int64_t n, const std::string& noun);

/// The assignment as DIMACS literals "1 -2 3".
std::string to_string(const Assignment& a);

}  // namespace tilt::reductions
