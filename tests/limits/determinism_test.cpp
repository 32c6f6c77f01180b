// Determinism: the same world, options and seed give byte-identical JSON apart from timing
// and memory fields (strip_timing), for collect (every algorithm, collect_ab's random
// strategy with --seed), analyze, smt, generate and reduce. Each command runs twice.
#include "limits/limits_support.hpp"

namespace tilt::test::limits {
namespace {

void expect_same_twice(const std::vector<std::string>& args) {
  std::string text[2];
  int code[2];
  for (int k = 0; k < 2; ++k) {
    const auto r = tiltlab(args);
    code[k] = r.exit_code;
    ASSERT_FALSE(r.timed_out);
    auto j = json_of(r);
    strip_timing(j);
    text[k] = j.dump();
  }
  std::string cmd;
  for (const auto& a : args) cmd += a + " ";
  EXPECT_EQ(code[0], code[1]) << cmd;
  EXPECT_EQ(text[0], text[1]) << cmd;
  EXPECT_GT(text[0].size(), 2u) << cmd;
}

TEST(Determinism, CollectEveryAlgorithm) {
  for (const char* a : {"auto", "bfs", "exact", "greedy", "beam"})
    expect_same_twice({"collect", small_room(), "--algorithm", a, "--json"});
  for (const char* s : {"closest", "furthest", "connect_to_first", "first_to_last"})
    expect_same_twice({"collect", small_room(), "--algorithm", "collect_ab", "--strategy", s, "--json"});
  for (const char* seed : {"1", "7", "12345"})
    expect_same_twice({"collect", poly400(), "--algorithm", "collect_ab", "--strategy", "random", "--seed", seed,
                       "--json"});
  expect_same_twice({"collect", small_room(), "--algorithm", "greedy", "--strategy", "eppstein", "--json"});
  expect_same_twice({"collect", small_room(), "--particles", "large", "--algorithm", "exact", "--json"});
}

TEST(Determinism, CollectRandomStrategyDependsOnSeedOnly) {
  // Different seeds are allowed to differ; the same seed must not.
  expect_same_twice({"collect", poly400(), "--algorithm", "collect_ab", "--strategy", "random", "--seed", "99",
                     "--model", "maximal", "--json"});
}

TEST(Determinism, AnalyzeSmtGenerateReduce) {
  expect_same_twice({"analyze", small_room(), "--json"});
  expect_same_twice({"analyze", small_room(), "--particles", "large", "--json"});
  expect_same_twice({"analyze", poly400(), "--model", "maximal", "--json"});
  expect_same_twice({"smt", small_room(), "--max-horizon", "8", "--json"});
  expect_same_twice({"smt", small_room(), "--particles", "large", "--max-horizon", "6", "--json"});
  for (const char* fam : {"polyomino", "maze", "rooms", "vascular", "square"})
    expect_same_twice({"generate", fam, "--size", "9", "--seed", "4", "--json"});
  const auto cnf = write_file("det.cnf", "p cnf 3 3\n1 -2 0\n2 3 0\n-1 -3 0\n");
  const auto out = (scratch() / "det_reduce.tilt").string();
  expect_same_twice({"reduce", cnf, "-o", out, "--assignment", "1 2 -3", "--json"});
  expect_same_twice({"reduce", "--verify", cnf, "--json"});
}

}  // namespace
}  // namespace tilt::test::limits
