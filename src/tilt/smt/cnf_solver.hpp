#pragma once
// Satisfiability of a CNF formula by Z3: the oracle the reductions use to check that a
// gadget world's verdict agrees with its formula. z3++.h stays inside tilt_smt.
#include <string>
#include <vector>

namespace tilt::smt {

/// Result of solve_cnf: Sat with a model, Unsat, or Unknown (time limit or Z3 gave up).
struct CnfAnswer {
  /// Z3's answer.
  enum class Result { Sat, Unsat, Unknown } result = Result::Unknown;
  /// For Sat: model[v] is the value of variable v, v in 1..variables (model[0] unused).
  std::vector<bool> model;
};

/// Satisfiability of a CNF (DIMACS literals, variables 1..variables) by Z3.
/// Returns Sat with a model (model[v] for v in 1..variables), Unsat, or Unknown.
/// `max_seconds` > 0 bounds Z3's time. Throws std::invalid_argument for a literal outside
/// ±1..variables or a zero literal. An empty clause makes the formula unsat.
CnfAnswer solve_cnf(int variables, const std::vector<std::vector<int>>& clauses, double max_seconds = 0);

/// Satisfiability of an SMT-LIB 2 script (its assertions; `check-sat` lines are ignored) by
/// Z3 — used to re-check queries written by `tiltlab smt --smt2-out`. Sat, Unsat or Unknown
/// (also for a script Z3 cannot parse; `error` then receives the message).
CnfAnswer::Result check_smt2(const std::string& script, double max_seconds = 0, std::string* error = nullptr);

}  // namespace tilt::smt
