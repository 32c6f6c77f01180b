// The budget covers the whole command, loading and tables included (issue 24 item 3): each
// case is a world far too big for the limits given, and the command must end by itself
// with its best answer or "limit reached". The process timeout given to run_program is the
// bound under test (a generous multiple of the limit, for loaded machines); it is a limit,
// not a speed target. The big open squares are written by the test, not committed.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "limits/limits_support.hpp"
#include "support/test_support.hpp"

namespace tilt::test::limits {
namespace {

// An open w x h rectangle (every cell free and holding a particle) in the scratch folder.
std::string open_rectangle(int w, int h) {
  const auto p = (scratch() / ("open" + std::to_string(w) + "x" + std::to_string(h) + ".tilt")).string();
  if (!std::filesystem::exists(p)) {
    std::ofstream out(p);
    const std::string row = std::string(static_cast<std::size_t>(w), '.') + "\n";
    for (int y = 0; y < h; ++y) out << row;
  }
  return p;
}

std::string open_square(int n) { return open_rectangle(n, n); }

// A collection that ends within its time limit: with a verified plan (found in time, or
// the best one when the limit came), or without one and "limit reached".
void expect_collect_ends(const ProgramResult& r) {
  expect_stopped_by_itself(r);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 30) << r.out << r.err;
  const auto j = json_of(r);
  if (r.exit_code == 0) {
    EXPECT_EQ(j["verified"], true);
  } else {
    EXPECT_EQ(j["status"], "limit_reached");
  }
}

// A limit reached while the world was being read: no answer to print, one line, exit 30.
void expect_limit_reached_while_reading(const ProgramResult& r, const std::string& reason) {
  expect_stopped_by_itself(r);
  EXPECT_EQ(r.exit_code, 30) << r.out << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("tiltlab: limit reached (" + reason + "): ", 0), 0u) << r.err;
}

// The 203,603-cell leaf with 15 s: returned after 38.9 s before (issue 24).
TEST(CommandBudget, CollectOnTheBigLeafEndsWithinItsTime) {
  const auto leaf = shared_path("worlds/leaf/leafBWbig.png");
  if (!leaf) GTEST_SKIP() << "../shared/worlds/leaf/leafBWbig.png absent";
  expect_collect_ends(tiltlab({"collect", leaf->string(), "--max-seconds", "15", "--json"}, 15 + 15));
}

// Boston_0_256 (47,768 cells in 28 components), by the default policy and by the pair-graph
// greedy: the pair graph build sat past 35 s with --max-seconds 5, and without a limit the
// answer came after 169 s and 2.2 GB. The components decide it before any search
// (issue 22): infeasible, exit 20, with and without a time limit.
TEST(CommandBudget, CollectOnBostonAnswersFromTheComponents) {
  const auto boston = shared_path("worlds/movingai/Boston_0_256.map");
  if (!boston) GTEST_SKIP() << "../shared/worlds/movingai/Boston_0_256.map absent";
  for (const std::vector<std::string>& how : {std::vector<std::string>{"--max-seconds", "5"},
                                              {"--algorithm", "greedy", "--strategy", "eppstein"}}) {
    std::vector<std::string> args{"collect", boston->string(), "--json"};
    args.insert(args.end(), how.begin(), how.end());
    SCOPED_TRACE(how.front());
    const auto r = tiltlab(args, 30);
    expect_stopped_by_itself(r);
    ASSERT_EQ(r.exit_code, 20) << r.out << r.err;
    const auto j = json_of(r);
    EXPECT_EQ(j["status"], "infeasible");
    EXPECT_EQ(j["algorithm"], "components");
    EXPECT_EQ(j["nodes_expanded"], 0);
  }
}

// analyze on a 4000 x 4000 open square with 2 s and 64 MiB: the world alone would take
// about 340 MiB, so the reader refuses it before building it — one line, exit 30 (before:
// 6.5 GB at 30 s; then unknown only after the 607 MB world had been read).
TEST(CommandBudget, AnalyzeRefusesAWorldLargerThanItsMemoryLimit) {
  const auto square = open_square(4000);
  const auto r = tiltlab({"analyze", square, "--max-seconds", "2", "--max-memory-mb", "64", "--json"}, 2 + 30);
  std::filesystem::remove(square);
  expect_limit_reached_while_reading(r, "memory");
}

// collect with 2 s and 64 MiB on an 8000 x 8000 open square (issue 24: 6.4 GB at 30 s): the
// reader weighs the world against the memory limit before building it.
TEST(CommandBudget, CollectRefusesAWorldLargerThanItsMemoryLimitBeforeBuildingIt) {
  const auto square = open_square(8000);
  const auto r = tiltlab({"collect", square, "--algorithm", "greedy", "--max-seconds", "2", "--max-memory-mb", "64", "--json"}, 2 + 30);
  expect_limit_reached_while_reading(r, "memory");
  // smt's memory limit covers the world too (it counted only the encoding and Z3 before).
  const auto big = tiltlab({"smt", square, "--max-seconds", "2", "--max-memory-mb", "100", "--json"}, 2 + 30);
  std::filesystem::remove(square);
  expect_limit_reached_while_reading(big, "memory");
}

// The deadline covers reading: a world that takes longer to read than the time limit is
// not read to its end (the readers poll the question's deadline every 256 rows).
TEST(CommandBudget, ReadingAWorldStopsAtTheDeadline) {
  const auto square = open_square(8000);
  const auto r = tiltlab({"collect", square, "--algorithm", "greedy", "--max-seconds", "0.001", "--json"}, 30);
  std::filesystem::remove(square);
  expect_limit_reached_while_reading(r, "time");
}

// info's own limits: --max-bfs-visits bounds every search of the diameter (1000 did not
// before), --max-seconds counts from the start (loading included), and the defaults finish
// on an 8000 x 8000 open square (64 M cells, near the readers' cap; more than 30 s before)
// with the diameter as a proven interval, stopped by the default visit cap.
TEST(CommandBudget, InfoLimitsBoundTheDiameter) {
  {
    const auto square = open_square(4000);
    const auto r = tiltlab({"info", square, "--max-bfs-visits", "1000", "--json"}, 60);
    expect_stopped_by_itself(r);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = json_of(r);
    EXPECT_EQ(j["stop_reason"], "nodes");
    EXPECT_EQ(j["diameter_exact"], false);
    EXPECT_LE(j["diameter"].get<long>(), 2 * 3999);
    EXPECT_EQ(j["components"], 1);
    EXPECT_GE(j["diameter_upper"].get<long>(), 2 * 3999);
    std::filesystem::remove(square);
  }
  {
    // iFUB needs thousands of searches on a long open rectangle (more than two minutes
    // here), which reads and builds in a small part of a second (the time limit covers
    // building the world too, so a world that takes longer than 1 s to read stops there).
    const auto rectangle = open_rectangle(400, 2400);
    const auto t = tiltlab({"info", rectangle, "--max-bfs-visits", "0", "--max-seconds", "1", "--json"}, 60);
    std::filesystem::remove(rectangle);
    expect_stopped_by_itself(t);
    ASSERT_EQ(t.exit_code, 0) << t.err;
    EXPECT_EQ(json_of(t)["stop_reason"], "time");
  }
}

// info's memory limit (issue 24: it had none): the reader refuses a world that alone
// exceeds it; a world that fits but leaves no room for the summary's tables is refused
// before they are built; with room enough the answer comes as usual.
TEST(CommandBudget, InfoRefusesWhatDoesNotFitItsMemoryLimit) {
  const auto square = open_square(2000);  // the world ~118 MiB built, the summary ~92 MiB more
  const auto world_too_big = tiltlab({"info", square, "--max-memory-mb", "64", "--json"}, 60);
  expect_limit_reached_while_reading(world_too_big, "memory");
  const auto no_room = tiltlab({"info", square, "--max-memory-mb", "150", "--json"}, 60);
  expect_limit_reached_while_reading(no_room, "memory");
  EXPECT_NE(no_room.err.find("the summary's tables"), std::string::npos) << no_room.err;
  const auto fits = tiltlab({"info", square, "--max-memory-mb", "400", "--max-bfs-visits", "1000", "--json"}, 60);
  std::filesystem::remove(square);
  expect_stopped_by_itself(fits);
  ASSERT_EQ(fits.exit_code, 0) << fits.err;
  EXPECT_EQ(json_of(fits)["free_cells"], 4'000'000);
}

TEST(CommandBudget, InfoDefaultsFinishOnAnOpen8000Square) {
  // Minutes of wall time and 3.4 GB: run by the `long` CTest limits_info_8000 only.
  if (!std::getenv("TILT_LONG")) GTEST_SKIP() << "long (ctest -L long runs it)";
  const auto square = open_square(8000);
  // The default cap's 10^8 visits are cache misses here: about 50 s of CPU on a loaded
  // 2-core machine, minutes of wall time under a parallel suite; hence the wide bound.
  const auto r = tiltlab({"info", square, "--json"}, 540);
  std::filesystem::remove(square);
  expect_stopped_by_itself(r);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json_of(r);
  EXPECT_EQ(j["free_cells"], 64'000'000);
  EXPECT_EQ(j["components"], 1);
  EXPECT_LE(j["diameter"].get<long>(), 2 * 7999);
  EXPECT_GE(j["diameter_upper"].get<long>(), 2 * 7999);
  EXPECT_EQ(j["diameter_exact"], false);
  EXPECT_EQ(j["stop_reason"], "nodes");
}

}  // namespace
}  // namespace tilt::test::limits
