// DIMACS reader: real-file features, every shared SATLIB file, and the exact error line of
// each malformed input.
#include <gtest/gtest.h>

#include <filesystem>

#include "reductions/dimacs.hpp"
#include "support/test_support.hpp"
#include "tilt/core/input_error.hpp"

namespace tilt::reductions {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_dimacs(text, "f.cnf");
  } catch (const InputError& e) {
    return e.located();
  }
  return "(no error)";
}

TEST(Dimacs, CommentsSpacingSpanningLinesTrailerAndMissingFinalZero) {
  const auto f = parse_dimacs(
      "c first\n"
      "p   cnf\t3   3  \n"
      "c between clauses\n"
      "1 -2\n"
      "  3 0 -1\n"
      "c inside a clause\n"
      "2 0\n"
      "-3",
      "f.cnf");
  EXPECT_EQ(f.variables, 3);
  ASSERT_EQ(f.clauses.size(), 3u);
  EXPECT_EQ(f.clauses[0], (std::vector<int>{1, -2, 3}));
  EXPECT_EQ(f.clauses[1], (std::vector<int>{-1, 2}));
  EXPECT_EQ(f.clauses[2], (std::vector<int>{-3}));
  const auto g = parse_dimacs("p cnf 2 1\r\n1 2 0\r\n%\r\n0\r\n", "g.cnf");
  ASSERT_EQ(g.clauses.size(), 1u);
  EXPECT_EQ(g.clauses[0], (std::vector<int>{1, 2}));
  const auto empty = parse_dimacs("p cnf 0 0\n", "e.cnf");
  EXPECT_TRUE(empty.clauses.empty());
}

TEST(Dimacs, BadInputsGiveExactLines) {
  EXPECT_EQ(error_of("c nothing\n1 2 0\n"), "f.cnf:2:1: clause before the 'p cnf VARIABLES CLAUSES' header");
  EXPECT_EQ(error_of("c only comments\n"), "f.cnf:1:1: no 'p cnf VARIABLES CLAUSES' header");
  EXPECT_EQ(error_of("p cnf 3 1\n1 4 0\n"),
            "f.cnf:2:3: literal 4 is out of range (the header declares 3 variables)");
  EXPECT_EQ(error_of("p cnf 3 1\n1 -5 0\n"),
            "f.cnf:2:3: literal -5 is out of range (the header declares 3 variables)");
  EXPECT_EQ(error_of("p cnf 3 1\n1 x 0\n"), "f.cnf:2:3: 'x' is not a literal (expected an integer)");
  EXPECT_EQ(error_of("p cnf 3 1\n1 2.5 0\n"), "f.cnf:2:3: '2.5' is not a literal (expected an integer)");
  EXPECT_EQ(error_of("p cnf 3 3\n1 0\n2 0\n"), "f.cnf:1:9: the header declares 3 clauses but the file has 2");
  EXPECT_EQ(error_of("p cnf 3 1\n1 0\n2 0\n"), "f.cnf:1:9: the header declares 1 clause but the file has 2");
  EXPECT_EQ(error_of("p cnf 3 2\n1 0\n 0\n"), "f.cnf:3:2: empty clause (a 0 that closes no literal)");
  EXPECT_EQ(error_of("p cnf 3\n"), "f.cnf:1:8: expected 'p cnf VARIABLES CLAUSES'");
  EXPECT_EQ(error_of("p dnf 3 1\n"), "f.cnf:1:3: expected 'p cnf VARIABLES CLAUSES'");
  EXPECT_EQ(error_of("p cnf -3 1\n"), "f.cnf:1:7: bad variable count '-3' in the header");
  EXPECT_EQ(error_of("p cnf 3 1\np cnf 3 1\n"), "f.cnf:2:1: second 'p cnf' header");
}

TEST(Dimacs, MissingFileIsAnInputError) {
  EXPECT_THROW(read_dimacs("/nonexistent/formula.cnf"), InputError);
}

TEST(Dimacs, EverySharedSatlibFileParses) {
  const auto dir = test::shared_path("cnf");
  if (!dir) GTEST_SKIP() << "../shared/cnf not present";
  struct Expect {
    const char* file;
    int variables;
    std::size_t clauses;
  };
  const Expect expected[] = {{"uf20-01.cnf", 20, 91}, {"uf20-02.cnf", 20, 91}, {"uuf50-01.cnf", 50, 218},
                             {"hole6.cnf", 42, 133},  {"anomaly.cnf", 48, 261}};
  for (const auto& e : expected) {
    const auto path = *dir / e.file;
    if (!std::filesystem::exists(path)) continue;
    const auto f = read_dimacs(path.string());
    EXPECT_EQ(f.variables, e.variables) << e.file;
    EXPECT_EQ(f.clauses.size(), e.clauses) << e.file;
    for (const auto& c : f.clauses) EXPECT_FALSE(c.empty()) << e.file;
  }
}

TEST(Assignment, ParsesLiteralsAndRejectsBadOnes) {
  const auto a = parse_assignment("1 -2, 3 0", 4);
  EXPECT_TRUE(a[1]);
  EXPECT_FALSE(a[2]);
  EXPECT_TRUE(a[3]);
  EXPECT_FALSE(a[4]);
  auto err = [](const std::string& s) {
    try {
      parse_assignment(s, 3);
    } catch (const InputError& e) {
      return e.located();
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(err("1 q"), "--assignment:1:3: 'q' is not a literal (expected an integer like 3 or -3)");
  EXPECT_EQ(err("1 7"), "--assignment:1:3: literal 7 is out of range (the formula has 3 variables)");
  EXPECT_EQ(err("2 -2"), "--assignment:1:3: variable 2 is given both signs");
}

}  // namespace
}  // namespace tilt::reductions
