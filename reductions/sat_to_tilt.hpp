#pragma once
// The reduction 3SAT (any clause width) -> delivery of one designated particle among large
// particles under maximal moves (full tilt), after the idea of Becker et al. 2013 that the
// paper cites as [Becker2013f] and draws in its figure fig:NPc. The gadgets are our own;
// docs/reductions.md draws each one, states its invariant and proves both directions:
//  * chooser (one per literal occurrence): a staircase of `rank` levels that the copy's
//    particle descends one level per "horizontal, down" round, so that variable of rank r
//    decides in round r (left = true, right = false) and is then committed into a valve
//    (a column it can never leave). All copies of one variable are congruent and isolated,
//    so they always take the same decision at the same time (no wires needed).
//  * branch (one per occurrence): the door column is the chooser's valve on the literal's
//    side, extended up to a selector cell and down to a bottom cell B; D enters it from the
//    selector and can stop at the exit cell X just above B only if the literal's particle
//    sits on B, i.e. only if the copy committed to the literal's side.
//  * clause: a selector chain that lets D enter exactly one branch; exits merge and a tall
//    column leads to the next clause. One gate clause (v ∨ ¬v) per variable comes first,
//    in rank order, so D reaches the formula's clauses only when every variable has
//    committed (this keeps the reachable configurations close to the assignments).
//  * final check: the target is the top of the column after the last clause.
#include <cstdint>
#include <string>
#include <vector>

#include "reductions/cnf.hpp"
#include "tilt/core/world.hpp"

namespace tilt::reductions {

/// One chooser copy (a literal occurrence of the formula or of a gate).
struct ChooserCopy {
  int variable = 0;             ///< DIMACS variable
  int rank = 0;                 ///< decision round (1..ranks)
  int clause = 0;               ///< index into Reduction::clauses (gates first)
  int branch = 0;               ///< branch index within the clause
  bool positive = true;         ///< literal sign: the door is on the left (true) valve if positive
  std::int32_t start = 0;       ///< the copy's particle at the start
  std::vector<std::int32_t> left_valve, right_valve;  ///< valve column cells (true / false side)
};

/// One branch of a clause gadget (the door of one literal).
struct Branch {
  int literal = 0;              ///< DIMACS literal
  std::size_t copy = 0;         ///< index into Reduction::copies
  std::int32_t top = 0;         ///< selector cell L where D enters the door column
  std::int32_t a = 0;           ///< the valve entry E where the literal's particle enters
  std::int32_t c = 0;           ///< the exit cell X (one above the bottom)
  std::int32_t s = 0;           ///< the door column's bottom B (the stopper's cell)
  std::int32_t exit_bottom = 0; ///< the exit row's end Y (middle of the one-way drop)
};

/// One clause gadget; the first `ranks` are the gates (v ∨ ¬v), one per variable in rank order.
struct ClauseGadget {
  int formula_clause = -1;      ///< index into the formula's clauses, -1 for the gate
  std::int32_t entry = 0;       ///< top of the tall column where D enters the gadget
  std::vector<Branch> branches;
};

/// The generated world and everything the certificates need to know about it.
struct Reduction {
  Cnf formula;                  ///< the input formula
  World world{1, 1, 1, {CellKind::Free}};  ///< designated particle and target included
  std::vector<int> rank_of;     ///< rank_of[v]: decision round of variable v, 0 if v occurs nowhere
  std::vector<int> variable_of; ///< variable_of[q] for q in 1..ranks
  int ranks = 0;                ///< number of occurring variables (ranks 1..ranks)
  std::int32_t designated = 0;  ///< D's start cell
  std::int32_t target = 0;      ///< the single target cell
  std::vector<ChooserCopy> copies;
  std::vector<ClauseGadget> clauses;
  // Layout rows (see docs/reductions.md), for tests and the documentation.
  int row_top = 0, row_choosers = 0, row_exit = 0, row_merge = 0;
};

/// Builds the world for `f` (any clause widths; empty clauses are rejected with
/// std::invalid_argument since the reader never produces them). A formula whose world would
/// exceed max_grid_cells is bad input: InputError(name, ...) naming the size and the limit,
/// raised before anything of that size is allocated.
Reduction reduce(const Cnf& f, const std::string& name = {});

/// Size of a reduction: the numbers `tiltlab reduce --json` reports.
struct ReductionSize {
  std::int64_t width = 0, height = 0;   ///< bounding box
  std::int64_t cells = 0;               ///< free cells
  std::int64_t particles = 0;           ///< 1 + number of chooser copies
  std::int64_t occurrences = 0;         ///< literal occurrences in the formula
  int occurring_variables = 0;          ///< variables that occur in some clause
};
/// The size of a reduction's world.
ReductionSize size_of(const Reduction& r);

}  // namespace tilt::reductions
