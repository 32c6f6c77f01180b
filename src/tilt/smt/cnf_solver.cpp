// solve_cnf: one Z3 Boolean constant per DIMACS variable, one disjunction per clause.
#include "tilt/smt/cnf_solver.hpp"

#include <z3++.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace tilt::smt {

CnfAnswer solve_cnf(int variables, const std::vector<std::vector<int>>& clauses, double max_seconds) {
  if (variables < 0) throw std::invalid_argument("solve_cnf: negative variable count");
  for (const auto& clause : clauses)
    for (int lit : clause)
      if (lit == 0 || lit > variables || lit < -variables)
        throw std::invalid_argument("solve_cnf: literal " + std::to_string(lit) + " outside +-1.." +
                                    std::to_string(variables));
  z3::context ctx;
  z3::solver solver(ctx);
  if (max_seconds > 0) {
    z3::params p(ctx);
    double ms = std::ceil(max_seconds * 1000.0);
    p.set("timeout", static_cast<unsigned>(ms > 4.0e9 ? 4.0e9 : ms));
    solver.set(p);
  }
  z3::expr_vector vars(ctx);
  for (int v = 0; v <= variables; ++v) {
    std::string name = "x";
    name += std::to_string(v);
    vars.push_back(ctx.bool_const(name.c_str()));
  }
  for (const auto& clause : clauses) {
    z3::expr_vector lits(ctx);
    for (int lit : clause) lits.push_back(lit > 0 ? vars[static_cast<unsigned>(lit)] : !vars[static_cast<unsigned>(-lit)]);
    solver.add(z3::mk_or(lits));  // mk_or of nothing is false: an empty clause is unsat
  }
  CnfAnswer answer;
  switch (solver.check()) {
    case z3::sat: {
      answer.result = CnfAnswer::Result::Sat;
      z3::model m = solver.get_model();
      answer.model.assign(static_cast<std::size_t>(variables) + 1, false);
      for (int v = 1; v <= variables; ++v)
        answer.model[static_cast<std::size_t>(v)] =
            m.eval(vars[static_cast<unsigned>(v)], true).is_true();
      break;
    }
    case z3::unsat: answer.result = CnfAnswer::Result::Unsat; break;
    default: answer.result = CnfAnswer::Result::Unknown; break;
  }
  return answer;
}

CnfAnswer::Result check_smt2(const std::string& script, double max_seconds, std::string* error) {
  try {
    z3::context ctx;
    z3::solver solver(ctx);
    if (max_seconds > 0) {
      z3::params p(ctx);
      double ms = std::ceil(max_seconds * 1000.0);
      p.set("timeout", static_cast<unsigned>(ms > 4.0e9 ? 4.0e9 : ms));
      solver.set(p);
    }
    solver.add(ctx.parse_string(script.c_str()));
    switch (solver.check()) {
      case z3::sat: return CnfAnswer::Result::Sat;
      case z3::unsat: return CnfAnswer::Result::Unsat;
      default: return CnfAnswer::Result::Unknown;
    }
  } catch (const z3::exception& e) {
    if (error) *error = e.msg();
    return CnfAnswer::Result::Unknown;
  }
}

}  // namespace tilt::smt
