// Limits under load: each search is run as a process on an input far too big for the
// limit it is given, and must stop by itself (never killed by the test's timeout or a
// signal) with "limit reached" and its best bounds: with a plan -> exit 0 and optimal
// false; without one -> exit 30. Peak memory is measured separately by
// scripts/limits_rss.sh (docs/reliability.md); these tests do not time themselves.
#include <fstream>
#include <unistd.h>

#include "limits/limits_support.hpp"
#include "support/test_support.hpp"

namespace tilt::test::limits {
namespace {

// Exact search (small particles) on 400 particles with 2 s: the greedy seed is the best plan.
TEST(Limits, ExactSearchTimeLimitKeepsBestPlan) {
  const auto r = tiltlab({"collect", poly400(), "--algorithm", "exact", "--max-seconds", "2", "--json"});
  expect_stopped_by_itself(r);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["status"], "limit_reached");
  EXPECT_EQ(j["optimal"], false);
  EXPECT_EQ(j["verified"], true);
  ASSERT_TRUE(j["length"].is_number());
  EXPECT_LE(j["lower_bound"].get<int>(), j["length"].get<int>());
  EXPECT_GE(j["lower_bound"].get<int>(), 1);
}

// Exact search (large particles, configuration BFS) with a node limit and no plan yet.
TEST(Limits, ExactLargeNodeLimitWithoutPlanExits30) {
  const auto r = tiltlab({"collect", large_room(), "--particles", "large", "--algorithm", "exact", "--max-nodes",
                          "20000", "--json"});
  expect_stopped_by_itself(r);
  ASSERT_EQ(r.exit_code, 30) << r.out << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["status"], "limit_reached");
  EXPECT_TRUE(j["plan"].is_null());
  EXPECT_EQ(j["optimal"], false);
  EXPECT_GE(j["lower_bound"].get<int>(), 1);
  EXPECT_LE(j["nodes_expanded"].get<long>(), 20000 + 1000);  // checked per expansion batch
}

// Exact search (large particles) under a time limit.
TEST(Limits, ExactLargeTimeLimitExits30) {
  const auto r = tiltlab({"collect", large_room(), "--particles", "large", "--algorithm", "exact", "--max-seconds",
                          "2", "--max-memory-mb", "256", "--json"});
  expect_stopped_by_itself(r);
  ASSERT_EQ(r.exit_code, 30) << r.out << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["status"], "limit_reached");
  EXPECT_LE(j["peak_memory_mb"].get<double>(), 256);
}

// Configuration search of analyze (large particles) with a node limit and a time limit.
TEST(Limits, AnalyzeLargeConfigurationSearchStops) {
  for (std::vector<std::string> lim : {std::vector<std::string>{"--max-nodes", "30000"},
                                       std::vector<std::string>{"--max-seconds", "2", "--max-memory-mb", "256"}}) {
    std::vector<std::string> args{"analyze", large_room(), "--particles", "large", "--json"};
    args.insert(args.end(), lim.begin(), lim.end());
    const auto r = tiltlab(args);
    expect_stopped_by_itself(r);
    ASSERT_EQ(r.exit_code, 30) << lim[0] << ": " << r.out << r.err;
    const auto j = json_of(r);
    EXPECT_EQ(j["verdict"], "unknown");
    EXPECT_EQ(j["reason"], "limit_reached");
    EXPECT_GT(j["facts"]["configurations"].get<long>(), 0);
  }
}

// Pair analysis on an open 200 x 200 square under maximal moves (no theorem or cheap
// criterion decides it: one closed class, one component; the pair graph needs 1.6 GB) with
// 16 MiB. (maze512-1-0 and the leaf are now decided before any table: Theorem 1 under
// discrete moves, trapped classes under maximal moves.)
TEST(Limits, PairAnalysisMemoryLimit) {
  const auto p = (scratch() / "square.tilt").string();
  ASSERT_EQ(tiltlab({"generate", "square", "--size", "200", "--seed", "1", "--density", "0", "-o", p}).exit_code, 0);
  std::vector<std::string> args{"analyze", p};
  const std::string mb = "16";
  // Maximal moves: Theorem 1 (discrete moves) does not decide, so the pair graph is needed.
  args.insert(args.end(), {"--model", "maximal", "--max-memory-mb", mb, "--json"});
  const auto r = tiltlab(args);
  expect_stopped_by_itself(r);
  ASSERT_EQ(r.exit_code, 30) << r.out << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["reason"], "limit_reached");
  EXPECT_EQ(j["facts"]["pair_graph_built"], false);
  EXPECT_GT(j["facts"]["pair_graph_bytes_needed"].get<double>(), std::stod(mb) * 1024 * 1024);
}

// Z3 with a horizon of 5000 on 400 particles and 2 s: answers unknown with the horizons it
// proved empty.
TEST(Limits, SmtTimeLimitLargeHorizon) {
  const auto r = tiltlab({"smt", poly400(), "--max-horizon", "5000", "--max-seconds", "2", "--json"});
  expect_stopped_by_itself(r);
  ASSERT_EQ(r.exit_code, 30) << r.out << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["result"], "unknown");
  EXPECT_TRUE(j["plan"].is_null());
  EXPECT_GE(j["proven_none_up_to"].get<int>(), 0);
  EXPECT_LT(j["horizon"].get<int>(), 5000);
}

// Z3 under a memory limit: maze512-1-0 (131,071 cells; without a limit the encoding and Z3
// pass 4 GiB within 40 s) with 256 MiB, or without the shared data the 400-cell polyomino
// with 24 MiB. Must stop by itself with unknown / "memory limit" and exit 30; when
// /usr/bin/time exists, its peak RSS must stay within the documented margin
// (docs/reliability.md: limit + 10 % + the loaded world and program, 64 MiB here).
TEST(Limits, SmtMemoryLimit) {
  std::vector<std::string> args{"smt"};
  std::string mb = "256";
  if (const auto maze = shared_path("worlds/movingai/maze512-1-0.map")) {
    args.push_back(maze->string());
  } else {
    args.push_back(poly400());
    mb = "24";
  }
  args.insert(args.end(), {"--max-horizon", "5000", "--max-memory-mb", mb, "--json"});
  // Under AddressSanitizer the RSS holds shadow memory and the quarantine: no RSS check.
#if defined(__SANITIZE_ADDRESS__)
  const bool have_time = false;
#else
  const bool have_time = access("/usr/bin/time", X_OK) == 0;
#endif
  const auto rss_file = (scratch() / "smt_rss.txt").string();
  if (have_time) args.insert(args.begin(), {"/usr/bin/time", "-f", "%M", "-o", rss_file, TILTLAB_EXE});
  const auto r = have_time ? run_program(args, 300) : tiltlab(args);
  expect_stopped_by_itself(r);
  ASSERT_EQ(r.exit_code, 30) << r.out << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["result"], "unknown");
  EXPECT_EQ(j["reason"], "memory limit");
  EXPECT_TRUE(j["plan"].is_null());
  EXPECT_LT(j["horizon"].get<int>(), 5000);
  EXPECT_GT(j["peak_memory_mb"].get<double>(), 0);
  if (have_time) {
    // The last line is %M ("Command exited with non-zero status 30" comes before it).
    std::ifstream in(rss_file);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    ASSERT_FALSE(last.empty()) << "no RSS from /usr/bin/time in " << rss_file;
    const double kb = std::stod(last);
    EXPECT_LE(kb / 1024, std::stod(mb) * 1.1 + 64) << "peak RSS " << kb / 1024 << " MiB for a " << mb << " MiB limit";
  }
}

}  // namespace
}  // namespace tilt::test::limits
