// `tiltlab collect` as a process: exit codes (0 plan, 20 proven not collectable, 30 limit
// without a plan, 1 bad arguments), the JSON fields, --plan-out, and that every printed plan
// is marked verified. Worlds are tiny hand-made ones whose answers are worked out below.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using tilt::test::run_tiltlab;

class CliCollect : public tilt::test::ScratchDirTest {
 protected:
  CliCollect() : ScratchDirTest("tiltlab_cli_collect_") {}
};

nlohmann::json json_of(const tilt::test::ProgramResult& r, int code) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one JSON object on one line: " << r.out;
  return nlohmann::json::parse(r.out);
}

// A 3 x 2 room, every cell full: "ul" collects (top-left corner); no single command does.
const char* room = "#####\n#...#\n#...#\n#####\n";
// Two cells in different components: never collectable.
const char* split = "#####\n#.#.#\n#####\n";
// A corridor with two large particles and a sticky target at the right end.
const char* corridor = "######\n#oo.T#\n######\n";

TEST_F(CliCollect, AutoSolvesSmallWorldsExactly) {
  const auto j = json_of(run_tiltlab({"collect", write("room.tilt", room), "--json"}), 0);
  EXPECT_EQ(j["requested"], "auto");
  EXPECT_EQ(j["algorithm"], "exact");
  EXPECT_EQ(j["length"], 3);  // "ull"-type plans: two columns apart and one row
  EXPECT_EQ(j["plan"].get<std::string>().size(), 3u);
  EXPECT_EQ(j["optimal"], true);
  EXPECT_EQ(j["lower_bound"], 3);
  EXPECT_EQ(j["verified"], true);
  EXPECT_NE(j["note"].get<std::string>().find("exact"), std::string::npos) << j["note"];
  for (const char* f : {"strategy", "nodes_expanded", "seconds", "status"}) EXPECT_TRUE(j.contains(f)) << f;
}

TEST_F(CliCollect, EveryAlgorithmAndStrategyPrintsAVerifiedPlan) {
  const auto w = write("room.tilt", room);
  std::vector<std::vector<std::string>> runs = {
      {"--algorithm", "bfs"},          {"--algorithm", "exact"},
      {"--algorithm", "greedy"},       {"--algorithm", "greedy", "--strategy", "eppstein"},
      {"--algorithm", "greedy", "--strategy", "rate"}, {"--algorithm", "beam"},
      {"--algorithm", "beam", "--width", "3"}};
  for (const char* s : {"closest", "furthest", "connect_to_first", "random", "first_to_last"})
    runs.push_back({"--algorithm", "collect_ab", "--strategy", s, "--seed", "7"});
  for (const auto& extra : runs) {
    std::vector<std::string> args{"collect", w, "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    SCOPED_TRACE(extra[1] + (extra.size() > 3 ? " " + extra[3] : ""));
    const auto j = json_of(run_tiltlab(args), 0);
    EXPECT_EQ(j["verified"], true);
    EXPECT_EQ(j["status"], "found");
    EXPECT_GE(j["length"].get<int>(), 3);  // never shorter than the optimum
    EXPECT_EQ(j["plan"].get<std::string>().size(), j["length"].get<std::size_t>());
    if (extra[1] == "bfs" || extra[1] == "exact") EXPECT_EQ(j["optimal"], true);
    if (extra[1] == "collect_ab") {
      EXPECT_EQ(j["algorithm"], "collect_ab");
      EXPECT_EQ(j["strategy"], extra[3]);
      EXPECT_GE(j["pairs"].get<int>(), 1);
    }
  }
}

TEST_F(CliCollect, TextOutputSaysVerified) {
  const auto r = run_tiltlab({"collect", write("room.tilt", room), "--algorithm", "greedy"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("verified: true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plan: "), std::string::npos);
}

// --evaluate-slip: the verified plan's slip estimate, the same numbers (and the same JSON
// object) as simulate --slip with the plan, the trials and the seed; in the text too.
TEST_F(CliCollect, EvaluateSlipEqualsSimulateSlip) {
  const auto w = write("slip.tilt", "#######\n#o...E#\n#.#.#.#\n#o..o.#\n#######\n");
  for (const char* algorithm : {"exact", "greedy", "beam", "collect_ab"}) {
    SCOPED_TRACE(algorithm);
    const auto c = json_of(run_tiltlab({"collect", w, "--algorithm", algorithm, "--evaluate-slip", "0.1", "--trials", "300",
                                        "--seed", "7", "--json"}),
                           0);
    ASSERT_TRUE(c.contains("slip")) << c.dump();
    const auto s = json_of(run_tiltlab({"simulate", w, "--moves", c["plan"].get<std::string>(), "--slip", "0.1", "--trials",
                                        "300", "--seed", "7", "--json"}),
                           0);
    EXPECT_EQ(c["slip"], s["slip"]);
    EXPECT_EQ(c["slip"]["trials"], 300);
    EXPECT_EQ(c["slip"]["seed"], 7);
    EXPECT_LE(c["slip"]["probability"].get<double>(), 1.0);
  }
  const auto text = run_tiltlab({"collect", w, "--evaluate-slip", "0", "--trials", "10"});
  EXPECT_EQ(text.exit_code, 0) << text.err;
  // No slip: the verified plan collects in every trial.
  EXPECT_NE(text.out.find("slip: p 0, 10 trials (seed 1): collected 10 (probability 1"), std::string::npos) << text.out;
  EXPECT_EQ(run_tiltlab({"collect", w, "--evaluate-slip", "1.5"}).exit_code, 1);
}

TEST_F(CliCollect, ProvenNotCollectableExits20) {
  const auto w = write("split.tilt", split);
  for (const char* algo : {"auto", "exact", "bfs", "collect_ab", "greedy"}) {
    SCOPED_TRACE(algo);
    const auto j = json_of(run_tiltlab({"collect", w, "--algorithm", algo, "--json"}), 20);
    EXPECT_EQ(j["status"], "infeasible");
    EXPECT_TRUE(j["plan"].is_null());
    EXPECT_TRUE(j["verified"].is_null());  // no plan, nothing to verify (docs/json.md)
    EXPECT_EQ(j["stop_reason"], "none");
  }
}

TEST_F(CliCollect, LimitWithoutPlanExits30) {
  // CollectAB needs more than one command here; a horizon of 1 stops it without a plan.
  const auto j = json_of(run_tiltlab({"collect", write("room.tilt", room), "--algorithm", "collect_ab",
                                      "--strategy", "first_to_last", "--max-horizon", "1", "--json"}),
                         30);
  EXPECT_EQ(j["status"], "limit_reached");
  EXPECT_TRUE(j["plan"].is_null());
}

TEST_F(CliCollect, StickyTargetUsesTheoremFourWithItsBound) {
  // Particles at x=1, 2; target at x=4: "rr" delivers x=2 and pushes x=1 along to x=3, "r".
  const auto j = json_of(run_tiltlab({"collect", write("c.tilt", corridor), "--particles", "large", "--json"}), 0);
  EXPECT_EQ(j["algorithm"], "sticky");
  EXPECT_EQ(j["plan"], "rrr");
  EXPECT_EQ(j["verified"], true);
  EXPECT_EQ(j["bound"]["particles"], 2);
  EXPECT_EQ(j["bound"]["distance"], 3);
  EXPECT_LE(j["bound"]["commands"].get<int>(), j["bound"]["m_times_d"].get<int>());
}

TEST_F(CliCollect, PlanOutWritesTheVerifiedPlan) {
  const auto out = (dir_ / "plan.txt").string();
  const auto j = json_of(run_tiltlab({"collect", write("room.tilt", room), "--algorithm", "beam", "--plan-out", out, "--json"}), 0);
  std::ifstream in(out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, j["plan"].get<std::string>());
}

TEST_F(CliCollect, MaximalMovesAndRequestedCell) {
  const auto w = write("room.tilt", room);
  auto j = json_of(run_tiltlab({"collect", w, "--model", "maximal", "--algorithm", "greedy", "--json"}), 0);
  EXPECT_EQ(j["length"], 2);  // "ul" slides everything into the top-left corner
  EXPECT_EQ(j["verified"], true);
  j = json_of(run_tiltlab({"collect", w, "--algorithm", "beam", "--cell", "3,2", "--json"}), 0);
  EXPECT_EQ(j["verified"], true);
  EXPECT_EQ(j["cell"], nlohmann::json::array({3, 2}));
}

TEST_F(CliCollect, BadArgumentsExit1WithOneLine) {
  const auto w = write("room.tilt", room);
  const std::vector<std::vector<std::string>> bad = {
      {"collect", w, "--strategy", "nearest", "--algorithm", "collect_ab"},
      {"collect", w, "--strategy", "closest", "--algorithm", "beam"},
      {"collect", w, "--algorithm", "collect_ab", "--particles", "large"},
      {"collect", w, "--algorithm", "sticky"},
      {"collect", w, "--algorithm", "quantum"},
      {"collect", (dir_ / "missing.tilt").string()}};
  for (const auto& args : bad) {
    const auto r = run_tiltlab(args);
    EXPECT_EQ(r.exit_code, 1) << args[2] << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST_F(CliCollect, ThreadCountChangesNothing) {
  // An 80-cell polyomino: about 17,000 nodes, so batches and helper threads are in use.
  const auto w = (dir_ / "p80.tilt").string();
  ASSERT_EQ(run_tiltlab({"generate", "polyomino", "--size", "80", "--seed", "1", "-o", w}).exit_code, 0);
  const auto one = json_of(run_tiltlab({"collect", w, "--algorithm", "exact", "--threads", "1", "--json"}), 0);
  const auto two = json_of(run_tiltlab({"collect", w, "--algorithm", "exact", "--threads", "2", "--json"}), 0);
  EXPECT_EQ(one["optimal"], true);
  EXPECT_GT(one["nodes_expanded"].get<std::uint64_t>(), 4096u);
  for (const char* f : {"plan", "length", "lower_bound", "nodes_expanded", "optimal", "verified"})
    EXPECT_EQ(one[f], two[f]) << f;
  const auto bad = run_tiltlab({"collect", w, "--threads", "-1"});
  EXPECT_EQ(bad.exit_code, 1) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
}

TEST_F(CliCollect, HelpListsTheAlgorithms) {
  const auto r = run_tiltlab({"collect", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"--algorithm", "--strategy", "--plan-out", "--max-seconds", "collect_ab"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

}  // namespace
