// `tiltlab smt` as a process: exit codes 10/20/30/1, one JSON object with the documented
// fields, every goal, the SMT-LIB dump, and one-line errors for bad option combinations.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/run_program.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using tilt::test::run_program;

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("tilt_smt_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p.string();
}

const char* world_text =
    "; deliver 1,1\n"
    "#######\n"
    "#o.o..#\n"
    "#.#.#.#\n"
    "#o..oT#\n"
    "#######\n";

tilt::test::ProgramResult smt(std::vector<std::string> args) {
  args.insert(args.begin(), {TILTLAB_EXE, "smt"});
  return run_program(args, 120);
}

TEST(SmtCli, AllGoalsFoundWithVerifiedPlans) {
  const auto w = write("w.tilt", world_text);
  const auto goal = write("goal.tilt", "#######\n#.....#\n#.#.#.#\n#.oooo#\n#######\n");
  const std::vector<std::vector<std::string>> cases = {
      {"--goal", "collect"},
      {"--goal", "collect", "--particles", "large", "--model", "maximal"},
      {"--goal", "collect", "--particles", "large", "--no-sticky"},
      {"--goal", "deliver"},
      {"--goal", "deliver", "--particles", "large", "--particle", "4,3"},
      {"--goal", "occupy", "--cell", "5,1", "--particles", "large", "--no-sticky"},
      {"--goal", "reach", "--target-config", goal, "--particles", "large", "--no-sticky"},
  };
  for (auto args : cases) {
    args.insert(args.begin(), w);
    args.push_back("--json");
    const auto r = smt(args);
    std::string what;
    for (const auto& a : args) what += a + " ";
    ASSERT_EQ(r.exit_code, 10) << what << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["result"], "found") << what;
    EXPECT_EQ(j["verified"], true) << what;
    EXPECT_EQ(j["horizon"].get<std::size_t>(), j["plan"].get<std::string>().size()) << what;
    EXPECT_EQ(j["proven_none_up_to"].get<long>(), j["horizon"].get<long>() - 1) << what;
    EXPECT_TRUE(j["solver_stats"].contains("conflicts")) << what;
    EXPECT_TRUE(j["solver_stats"].contains("decisions")) << what;
    EXPECT_TRUE(j.contains("seconds")) << what;
  }
}

TEST(SmtCli, NoneWithinHorizonAndUnknown) {
  const auto w = write("w.tilt", world_text);
  const auto goal = write("goal3.tilt", "#######\n#.....#\n#.#.#.#\n#..ooo#\n#######\n");  // 3 of 4 particles
  auto r = smt({w, "--goal", "reach", "--target-config", goal, "--particles", "large", "--no-sticky", "--json"});
  ASSERT_EQ(r.exit_code, 20) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["result"], "none_within_horizon");
  EXPECT_EQ(j["proven_none_up_to"], 30);
  EXPECT_TRUE(j["plan"].is_null());
  EXPECT_EQ(j["horizons"].size(), 31u);

  r = smt({w, "--goal", "collect", "--max-horizon", "3"});  // small collect needs more
  EXPECT_EQ(r.exit_code, 20) << r.out << r.err;

  if (auto m4 = tilt::test::shared_path("worlds/becker/becker_map04.map")) {
    r = smt({m4->string(), "--max-horizon", "60", "--max-seconds", "1", "--json"});
    ASSERT_EQ(r.exit_code, 30) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["result"], "unknown");
    EXPECT_EQ(j["reason"], "time limit");
  }
}

TEST(SmtCli, Smt2Dump) {
  const auto w = write("w.tilt", world_text);
  const auto out = (scratch() / "q.smt2").string();
  const auto r = smt({w, "--smt2-out", out});
  ASSERT_EQ(r.exit_code, 10) << r.err;
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("(set-logic QF_UF)"), std::string::npos);
  EXPECT_NE(text.find("(check-sat)"), std::string::npos);
}

TEST(SmtCli, BadInputIsOneLineAndExitOne) {
  const auto w = write("w.tilt", world_text);
  const auto nodeliver = write("nd.tilt", "####\n#oT#\n####\n");
  const auto notargets = write("nt.tilt", "; deliver 1,1\n####\n#o.#\n####\n");
  const auto wrong_size = write("ws.tilt", "###\n#o#\n###\n");
  const std::vector<std::vector<std::string>> cases = {
      {w, "--goal", "occupy"},
      {w, "--goal", "occupy", "--cell", "0,0"},
      {w, "--goal", "occupy", "--cell", "99,1"},
      {w, "--goal", "deliver", "--particle", "2,1"},
      {nodeliver, "--goal", "deliver"},
      {notargets, "--goal", "deliver"},
      {w, "--goal", "reach"},
      {w, "--goal", "reach", "--target-config", wrong_size},
      {w, "--goal", "collect", "--target-config", wrong_size},
      {w, "--goal", "teleport"},
      {w, "--max-horizon", "-3"},
      {(scratch() / "missing.tilt").string()},
  };
  for (const auto& args : cases) {
    const auto r = smt(args);
    std::string what;
    for (const auto& a : args) what += a + " ";
    EXPECT_EQ(r.exit_code, 1) << what << r.out << r.err;
    EXPECT_TRUE(r.out.empty()) << what;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << r.err;
  }
}

// A bottle with an exit: "ll" collects without a loss (exit 10); one command is too few
// (exit 20); with --allow-loss 1, "r" loses one and leaves the other (length 1). A
// sensitive cell between two particles: every useful command rests one on it, so no plan
// unless it is ignored ("ll").
TEST(SmtCli, ExitsLossesAndSensitiveCells) {
  const auto w = write("exit.tilt", "#####\n#ooE#\n#####\n");
  auto r = smt({w, "--json"});
  ASSERT_EQ(r.exit_code, 10) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["plan"], "l");
  EXPECT_EQ(j["verified"], true);
  r = smt({w, "--json", "--allow-loss", "1"});
  ASSERT_EQ(r.exit_code, 10) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["length"], 1);
  r = smt({w, "--max-horizon", "0"});
  EXPECT_EQ(r.exit_code, 20) << r.out << r.err;
  const auto x = write("sensitive.tilt", "#####\n#Xoo#\n#####\n");
  r = smt({x, "--max-horizon", "3"});
  EXPECT_EQ(r.exit_code, 10) << r.out << r.err;  // "r" collects on the right end
  r = smt({x, "--model", "maximal", "--json", "--max-horizon", "3"});
  ASSERT_EQ(r.exit_code, 10) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["plan"], "r");
  const auto trap = write("trap.tilt", "#####\n#oXo#\n#####\n");
  r = smt({trap, "--max-horizon", "4"});
  EXPECT_EQ(r.exit_code, 20) << r.out << r.err;  // "l" and "r" each rest one particle on X
  r = smt({trap, "--max-horizon", "4", "--ignore-sensitive", "--json"});
  ASSERT_EQ(r.exit_code, 10) << r.err;
  // --allow-loss needs exits.
  r = smt({x, "--allow-loss", "1"});
  EXPECT_EQ(r.exit_code, 1) << r.out;
}

TEST(SmtCli, Help) {
  const auto r = smt({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--max-horizon"), std::string::npos);
  EXPECT_NE(r.out.find("--smt2-out"), std::string::npos);
}

}  // namespace
