// solve_cnf against brute force on random small CNFs (fixed seeds), and on the shared
// DIMACS files (uf* satisfiable, uuf*/hole* unsatisfiable by their names' convention).
#include "tilt/smt/cnf_solver.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "support/test_support.hpp"

namespace {

using Clauses = std::vector<std::vector<int>>;
using tilt::smt::CnfAnswer;
using tilt::smt::solve_cnf;

bool satisfies(const Clauses& clauses, const std::vector<bool>& model) {
  for (const auto& c : clauses) {
    bool ok = false;
    for (int lit : c)
      if (model[static_cast<std::size_t>(lit > 0 ? lit : -lit)] == (lit > 0)) ok = true;
    if (!ok) return false;
  }
  return true;
}

bool brute_force_sat(int n, const Clauses& clauses) {
  std::vector<bool> m(static_cast<std::size_t>(n) + 1);
  for (std::uint32_t bits = 0; bits < (1u << n); ++bits) {
    for (int v = 1; v <= n; ++v) m[static_cast<std::size_t>(v)] = (bits >> (v - 1)) & 1u;
    if (satisfies(clauses, m)) return true;
  }
  return false;
}

// Minimal DIMACS reader for the test (the project's reader lives in reductions/).
Clauses read_dimacs(const std::filesystem::path& p, int& vars) {
  std::ifstream in(p);
  Clauses out;
  std::vector<int> cur;
  std::string line;
  vars = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == 'c') continue;
    if (line[0] == '%') break;
    std::istringstream ls(line);
    if (line[0] == 'p') {
      std::string p_, cnf;
      int m = 0;
      ls >> p_ >> cnf >> vars >> m;
      continue;
    }
    int lit;
    while (ls >> lit) {
      if (lit == 0) {
        out.push_back(cur);
        cur.clear();
      } else {
        cur.push_back(lit);
      }
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

TEST(CnfSolver, AgreesWithBruteForceOnRandomFormulas) {
  int sat = 0, unsat = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    int n = 1 + static_cast<int>(rng() % 8);
    int m = static_cast<int>(rng() % (5 * n + 2));
    Clauses clauses;
    for (int c = 0; c < m; ++c) {
      int len = 1 + static_cast<int>(rng() % 3);
      std::vector<int> cl;
      for (int k = 0; k < len; ++k) {
        int v = 1 + static_cast<int>(rng() % static_cast<std::uint64_t>(n));
        cl.push_back(rng() % 2 ? v : -v);
      }
      clauses.push_back(cl);
    }
    bool expected = brute_force_sat(n, clauses);
    CnfAnswer a = solve_cnf(n, clauses);
    ASSERT_NE(a.result, CnfAnswer::Result::Unknown) << "seed " << seed;
    ASSERT_EQ(a.result == CnfAnswer::Result::Sat, expected) << "seed " << seed;
    if (expected) {
      ASSERT_EQ(a.model.size(), static_cast<std::size_t>(n) + 1) << "seed " << seed;
      ASSERT_TRUE(satisfies(clauses, a.model)) << "seed " << seed;
      ++sat;
    } else {
      ++unsat;
    }
  }
  EXPECT_GT(sat, 20);
  EXPECT_GT(unsat, 20);
}

TEST(CnfSolver, EdgeCases) {
  EXPECT_EQ(solve_cnf(0, {}).result, CnfAnswer::Result::Sat);
  EXPECT_EQ(solve_cnf(2, {{}}).result, CnfAnswer::Result::Unsat);
  EXPECT_EQ(solve_cnf(1, {{1}, {-1}}).result, CnfAnswer::Result::Unsat);
  auto a = solve_cnf(3, {{1}, {-2}, {2, 3}});
  ASSERT_EQ(a.result, CnfAnswer::Result::Sat);
  EXPECT_TRUE(a.model[1]);
  EXPECT_FALSE(a.model[2]);
  EXPECT_TRUE(a.model[3]);
  EXPECT_THROW(solve_cnf(2, {{3}}), std::invalid_argument);
  EXPECT_THROW(solve_cnf(2, {{0}}), std::invalid_argument);
}

TEST(CnfSolver, SharedDimacsFiles) {
  auto dir = tilt::test::shared_path("cnf");
  if (!dir) GTEST_SKIP() << "shared cnf/ folder absent";
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(*dir)) {
    if (e.path().extension() != ".cnf") continue;
    std::string name = e.path().filename().string();
    int vars = 0;
    Clauses clauses = read_dimacs(e.path(), vars);
    CnfAnswer a = solve_cnf(vars, clauses, 60);
    ASSERT_NE(a.result, CnfAnswer::Result::Unknown) << name;
    if (name.rfind("uuf", 0) == 0 || name.rfind("hole", 0) == 0) {
      EXPECT_EQ(a.result, CnfAnswer::Result::Unsat) << name;
    } else {
      ASSERT_EQ(a.result, CnfAnswer::Result::Sat) << name;
      EXPECT_TRUE(satisfies(clauses, a.model)) << name;
    }
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
