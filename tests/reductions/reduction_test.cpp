// The reduction's verification suite: the generated world's verdict by exhaustive search
// equals the formula's satisfiability (brute force over assignments, an independent
// oracle) on seeded random 3-CNFs; delivering plans found by search decode to satisfying
// assignments; forward certificates from models are replayed by the independent validator;
// the SATLIB formulas' forward certificates (models from a small DPLL of the test's own)
// deliver; the world's size matches the documented formulas.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <random>

#include "checkers/plan_validator.hpp"
#include "reductions/certificates.hpp"
#include "reductions/dimacs.hpp"
#include "reductions/sat_to_tilt.hpp"
#include "reductions/world_search.hpp"
#include "support/test_support.hpp"

namespace tilt::reductions {
namespace {

const Model kModel{MoveKind::Maximal, ParticleSize::Large, false};
const Goal kDeliver{GoalKind::Deliver, {}, {}};

std::optional<Assignment> brute_force(const Cnf& f) {
  for (std::uint64_t m = 0; m < (std::uint64_t{1} << f.variables); ++m) {
    Assignment a(static_cast<std::size_t>(f.variables) + 1, false);
    for (int v = 1; v <= f.variables; ++v) a[static_cast<std::size_t>(v)] = (m >> (v - 1)) & 1;
    if (satisfies(f, a)) return a;
  }
  return std::nullopt;
}

// A small DPLL (unit propagation + branching), enough for the 20..50-variable SATLIB files.
bool dpll(const Cnf& f, std::vector<int>& val) {  // val[v]: 0 unset, 1 true, -1 false
  while (true) {
    bool changed = false;
    for (const auto& c : f.clauses) {
      int unset = 0, last = 0;
      bool sat = false;
      for (int l : c) {
        const int x = val[static_cast<std::size_t>(std::abs(l))];
        if (x == 0) {
          ++unset;
          last = l;
        } else if ((x > 0) == (l > 0)) {
          sat = true;
          break;
        }
      }
      if (sat) continue;
      if (unset == 0) return false;
      if (unset == 1) {
        val[static_cast<std::size_t>(std::abs(last))] = last > 0 ? 1 : -1;
        changed = true;
      }
    }
    if (!changed) break;
  }
  for (int v = 1; v <= f.variables; ++v) {
    if (val[static_cast<std::size_t>(v)] != 0) continue;
    for (int s : {1, -1}) {
      auto copy = val;
      copy[static_cast<std::size_t>(v)] = s;
      if (dpll(f, copy)) {
        val = copy;
        return true;
      }
    }
    return false;
  }
  return true;
}

Cnf random_3cnf(std::mt19937_64& rng, int n, int m) {
  Cnf f;
  f.variables = n;
  std::uniform_int_distribution<int> var(1, n), sign(0, 1);
  for (int j = 0; j < m; ++j) {
    std::vector<int> c;
    for (int k = 0; k < 3; ++k) c.push_back(sign(rng) ? var(rng) : -var(rng));
    f.clauses.push_back(c);
  }
  return f;
}

std::string dimacs_of(const Cnf& f) {
  std::string s = "p cnf " + std::to_string(f.variables) + " " + std::to_string(f.clauses.size()) + "\n";
  for (const auto& c : f.clauses) {
    for (int l : c) s += std::to_string(l) + " ";
    s += "0\n";
  }
  return s;
}

// Checks one formula end to end; returns whether it was satisfiable.
bool check_formula(const Cnf& f, const std::string& label, const Limits& limits = {}) {
  SCOPED_TRACE(label + "\n" + dimacs_of(f));
  const auto model = brute_force(f);
  const auto r = reduce(f);
  const auto search = search_delivery(r.world, limits);
  EXPECT_NE(search.status, DeliverySearch::Status::LimitReached);
  EXPECT_EQ(search.status == DeliverySearch::Status::Delivered, model.has_value());
  if (search.status == DeliverySearch::Status::Delivered) {
    // The search's plan delivers (independent validator) and decodes to a model.
    EXPECT_TRUE(checkers::validate(r.world, kModel, search.plan, kDeliver).ok);
    EXPECT_TRUE(satisfies(f, decode_plan(r, search.plan))) << to_string(search.plan);
  }
  if (model) {
    const auto fp = forward_plan(r, *model);
    EXPECT_TRUE(fp.ok) << fp.reason;
    if (fp.ok) {
      const auto v = checkers::validate(r.world, kModel, fp.plan, kDeliver);
      EXPECT_TRUE(v.ok) << v.reason;
      const auto back = decode_plan(r, fp.plan);
      for (int v2 = 1; v2 <= f.variables; ++v2)
        if (r.rank_of[static_cast<std::size_t>(v2)] > 0) EXPECT_EQ(back[static_cast<std::size_t>(v2)], (*model)[static_cast<std::size_t>(v2)]);
    }
  } else {
    const auto fp = forward_plan(r, Assignment(static_cast<std::size_t>(f.variables) + 1, true));
    EXPECT_FALSE(fp.ok);
  }
  return model.has_value();
}

TEST(Reduction, HandMadeFormulas) {
  EXPECT_TRUE(check_formula(parse_dimacs("p cnf 1 1\n1 0\n", "a"), "x1"));
  EXPECT_FALSE(check_formula(parse_dimacs("p cnf 1 2\n1 0\n-1 0\n", "b"), "x1 & -x1"));
  EXPECT_FALSE(check_formula(parse_dimacs("p cnf 2 4\n1 2 0\n-1 2 0\n1 -2 0\n-1 -2 0\n", "c"), "all four 2-clauses"));
  EXPECT_TRUE(check_formula(parse_dimacs("p cnf 3 3\n1 2 3 0\n-1 -2 0\n-3 0\n", "d"), "mixed widths"));
  EXPECT_TRUE(check_formula(parse_dimacs("p cnf 4 1\n1 -2 3 -4 0\n", "e"), "one 4-clause"));
  EXPECT_TRUE(check_formula(parse_dimacs("p cnf 2 0\n", "f"), "no clauses"));
  EXPECT_TRUE(check_formula(parse_dimacs("p cnf 3 2\n2 -2 0\n3 3 3 0\n", "g"), "tautology and repeats"));
}

void random_sweep(int count, std::uint64_t seed0) {
  int sat = 0, unsat = 0;
  for (int t = 0; t < count; ++t) {
    const std::uint64_t seed = seed0 + static_cast<std::uint64_t>(t);
    std::mt19937_64 rng(seed);
    const int n = 3 + t % 6;                                   // 3..8 variables
    const int m = 2 * n + static_cast<int>(rng() % static_cast<std::uint64_t>(3 * n + 1));  // ratio 2..5
    const Cnf f = random_3cnf(rng, n, m);
    (check_formula(f, "seed " + std::to_string(seed)) ? sat : unsat)++;
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(sat, count / 5);
  EXPECT_GT(unsat, count / 10);
}

TEST(Reduction, RandomFormulasAgreeWithBruteForce) { random_sweep(204, 1000); }

#ifdef TILT_REDUCTIONS_LONG
TEST(ReductionLong, ThousandRandomFormulas) { random_sweep(1002, 50000); }
#endif

TEST(Reduction, CopiesStaySynchronisedUnderRandomPlans) {
  // The synchronisation invariant: all copies of one variable take the same side.
  for (int seed = 0; seed < 40; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const auto f = random_3cnf(rng, 4, 10);
    const auto r = reduce(f);
    const auto plan = test::random_plan(rng, r.world, 300);
    EXPECT_TRUE(copies_synchronised(r, plan)) << "seed " << seed;
  }
}

TEST(Reduction, SizeMatchesTheDocumentedFormulas) {
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const auto f = random_3cnf(rng, 3 + seed % 5, 5 + seed);
    const auto r = reduce(f);
    const auto s = size_of(r);
    // width = 3 + Σ over gates and clauses of (2 + Σ over literals (4·rank + 10 + [negative]))
    std::int64_t width = 3;
    for (int q = 1; q <= r.ranks; ++q) width += 2 + (4 * q + 10) + (4 * q + 11);
    for (const auto& c : f.clauses) {
      width += 2;
      for (int l : c) width += 4 * r.rank_of[static_cast<std::size_t>(std::abs(l))] + 10 + (l < 0 ? 1 : 0);
    }
    const std::int64_t rows = std::max<std::int64_t>(1, static_cast<std::int64_t>(max_width(f)) - 1);
    EXPECT_EQ(s.width, width) << "seed " << seed;
    EXPECT_EQ(s.height, 4 * rows + 2 * r.ranks + 15) << "seed " << seed;
    EXPECT_EQ(s.particles, 1 + s.occurrences + 2 * r.ranks) << "seed " << seed;
    EXPECT_EQ(r.world.targets().size(), 1u);
    ASSERT_TRUE(r.world.designated().has_value());
  }
}

// The forward certificate of a model (from the test's own DPLL) delivers, by the validator.
void check_satlib_forward(const char* name) {
  const auto dir = test::shared_path("cnf");
  if (!dir) GTEST_SKIP() << "../shared/cnf not present";
  SCOPED_TRACE(name);
  const auto f = read_dimacs((*dir / name).string());
  std::vector<int> val(static_cast<std::size_t>(f.variables) + 1, 0);
  ASSERT_TRUE(dpll(f, val));
  Assignment a(val.size(), false);
  for (std::size_t v = 1; v < val.size(); ++v) a[v] = val[v] > 0;
  ASSERT_TRUE(satisfies(f, a));
  const auto r = reduce(f);
  const auto fp = forward_plan(r, a);
  ASSERT_TRUE(fp.ok) << fp.reason;
  const auto v = checkers::validate(r.world, kModel, fp.plan, kDeliver);
  EXPECT_TRUE(v.ok) << v.reason;
  EXPECT_TRUE(satisfies(f, decode_plan(r, fp.plan)));
}

TEST(Reduction, SatlibForwardCertificateUf20_01) { check_satlib_forward("uf20-01.cnf"); }
TEST(Reduction, SatlibForwardCertificateUf20_02) { check_satlib_forward("uf20-02.cnf"); }
#ifdef TILT_REDUCTIONS_LONG
// anomaly (48 variables, 261 clauses) is the slow one for the validator: label `long`.
TEST(ReductionLong, SatlibForwardCertificateAnomaly) { check_satlib_forward("anomaly.cnf"); }
#endif

TEST(WorldSearch, LimitsAreReported) {
  std::mt19937_64 rng(7);
  const auto f = random_3cnf(rng, 5, 20);
  const auto r = reduce(f);
  const auto s = search_delivery(r.world, Limits{50, 0, 0, 0});
  EXPECT_EQ(s.status, DeliverySearch::Status::LimitReached);
  EXPECT_EQ(s.limit, "nodes");
}

}  // namespace
}  // namespace tilt::reductions
