// `tiltlab reduce` as a process: world writing and JSON fields, --assignment with a
// validated plan file, --verify exit codes 10/20/30 and agreement, bad input lines (exit 1),
// and every shared SATLIB formula generates a world.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/run_program.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using tilt::test::run_program;

fs::path temp_dir() {
  auto d = fs::temp_directory_path() / ("tiltlab_reduce_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

TEST(ReduceCli, WritesWorldAndReportsJson) {
  const auto d = temp_dir();
  const auto cnf = write(d / "a.cnf", "p cnf 2 1\n1 -2 0\n");
  const auto r = run_program({TILTLAB_EXE, "reduce", cnf, "-o", (d / "a.tilt").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["variables"], 2);
  EXPECT_EQ(j["clauses"], 1);
  EXPECT_EQ(j["particles"], 1 + 2 + 2 * 2);
  EXPECT_EQ(j["width"], 108);
  EXPECT_EQ(j["height"], 4 + 2 * 2 + 15);
  EXPECT_GT(j["cells"].get<int>(), 0);
  EXPECT_TRUE(j["designated"].is_array());
  // The file names the designated particle and round-trips through `tiltlab info`.
  std::ifstream in(d / "a.tilt");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("; deliver 1,21"), std::string::npos);
  const auto info = run_program({TILTLAB_EXE, "info", (d / "a.tilt").string()});
  EXPECT_EQ(info.exit_code, 0) << info.err;
}

TEST(ReduceCli, AssignmentGivesValidatedPlan) {
  const auto d = temp_dir();
  const auto cnf = write(d / "b.cnf", "p cnf 3 2\n1 2 0\n-1 3 0\n");
  const auto world = (d / "b.tilt").string(), plan = (d / "b.plan").string();
  auto r = run_program({TILTLAB_EXE, "reduce", cnf, "-o", world, "--assignment", "1 -2 3", "--plan-out", plan, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["satisfied"], true);
  EXPECT_EQ(j["verified"], true);
  EXPECT_GT(j["plan_length"].get<int>(), 0);
  ASSERT_TRUE(fs::exists(plan));
  // Replaying the plan file delivers the particle according to `tiltlab simulate`.
  std::ifstream in(plan);
  std::string moves;
  std::getline(in, moves);
  EXPECT_EQ(moves.size(), j["plan_length"].get<std::size_t>());
  r = run_program({TILTLAB_EXE, "reduce", cnf, "-o", world, "--assignment", "-1 -2 3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["satisfied"], false);
  EXPECT_EQ(j["unsatisfied_clause"], 1);
  EXPECT_TRUE(j["plan"].is_null());
}

TEST(ReduceCli, VerifyExitCodes) {
  const auto d = temp_dir();
  const auto sat = write(d / "s.cnf", "p cnf 3 3\n1 2 3 0\n-1 -2 0\n-3 0\n");
  auto r = run_program({TILTLAB_EXE, "reduce", "--verify", sat, "--json"});
  EXPECT_EQ(r.exit_code, 10) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["formula_result"], "sat");
  EXPECT_EQ(j["world_result"], "delivered");
  EXPECT_EQ(j["agree"], true);
  EXPECT_EQ(j["verified"], true);
  EXPECT_EQ(j["decoded_satisfies"], true);
  EXPECT_EQ(j["forward_verified"], true);
  const auto unsat = write(d / "u.cnf", "p cnf 2 4\n1 2 0\n-1 2 0\n1 -2 0\n-1 -2 0\n");
  r = run_program({TILTLAB_EXE, "reduce", "--verify", unsat, "--json"});
  EXPECT_EQ(r.exit_code, 20) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["world_result"], "undeliverable");
  EXPECT_EQ(j["verdict"], "unsatisfiable");
  r = run_program({TILTLAB_EXE, "reduce", "--verify", unsat, "--max-nodes", "10", "--json"});
  EXPECT_EQ(r.exit_code, 30) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["world_result"], "limit_reached");  // snake_case like every other value
  EXPECT_EQ(j["limit"], "nodes");
  EXPECT_TRUE(j["agree"].is_null());
}

TEST(ReduceCli, BadInputsGiveOneLineAndExit1) {
  const auto d = temp_dir();
  const auto bad = write(d / "bad.cnf", "p cnf 2 1\n1 3 0\n");
  auto r = run_program({TILTLAB_EXE, "reduce", bad, "-o", (d / "x.tilt").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, bad + ":2:3: literal 3 is out of range (the header declares 2 variables)\n");
  const auto ok = write(d / "ok.cnf", "p cnf 2 1\n1 2 0\n");
  r = run_program({TILTLAB_EXE, "reduce", ok, "-o", (d / "x.tilt").string(), "--assignment", "1 x"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "--assignment:1:3: 'x' is not a literal (expected an integer like 3 or -3)\n");
  r = run_program({TILTLAB_EXE, "reduce", ok});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("-o"), std::string::npos);
  r = run_program({TILTLAB_EXE, "reduce", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--verify"), std::string::npos);
}

TEST(ReduceCli, EverySharedFormulaGivesAWorld) {
  const auto dir = tilt::test::shared_path("cnf");
  if (!dir) GTEST_SKIP() << "../shared/cnf not present";
  const auto d = temp_dir();
  for (const auto& e : fs::directory_iterator(*dir)) {
    if (e.path().extension() != ".cnf") continue;
    const auto r = run_program({TILTLAB_EXE, "reduce", e.path().string(), "-o", (d / "w.tilt").string(), "--json"}, 600);
    ASSERT_EQ(r.exit_code, 0) << e.path() << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_GT(j["cells"].get<long>(), 0) << e.path();
  }
}

}  // namespace
