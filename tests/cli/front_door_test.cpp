// Issue 17 part 5: what a new user tripped on, each through the program (collect, analyze,
// the `; model` line). Each case failed before the front door (tilt/plan/collect.hpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/run_program.hpp"
#include "support/test_support.hpp"

namespace {

using tilt::test::run_tiltlab;

class CliFrontDoor : public tilt::test::ScratchDirTest {
 protected:
  CliFrontDoor() : ScratchDirTest("tiltlab_cli_front_door_") {}
};

nlohmann::json json_of(const tilt::test::ProgramResult& r, int code) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_FALSE(r.timed_out);
  return nlohmann::json::parse(r.out.empty() ? "{}" : r.out);
}

// A 3 x 2 room, every cell full: the optimum is 3 moves.
const char* room = "#####\n#...#\n#...#\n#####\n";

// --max-horizon bounds every algorithm: no 3-move plan is an answer to "within 1 move".
TEST_F(CliFrontDoor, MaxHorizonHoldsForEveryAlgorithm) {
  const auto w = write("room.tilt", room);
  for (const char* a : {"auto", "exact", "bfs", "greedy", "beam", "collect_ab"}) {
    const auto j = json_of(run_tiltlab({"collect", w, "--algorithm", a, "--max-horizon", "1", "--json"}), 30);
    EXPECT_EQ(j["status"], "limit_reached") << a;
    EXPECT_EQ(j["stop_reason"], "horizon") << a;
    EXPECT_TRUE(j["plan"].is_null()) << a;
    EXPECT_TRUE(j["verified"].is_null()) << a;
    EXPECT_EQ(j["max_horizon"], 1) << a;
  }
  // A horizon the optimum meets changes nothing.
  const auto j = json_of(run_tiltlab({"collect", w, "--max-horizon", "3", "--json"}), 0);
  EXPECT_EQ(j["length"], 3);
  EXPECT_EQ(j["optimal"], true);
}

// Every collect result carries the best bound at hand; a plan meeting it is optimal.
TEST_F(CliFrontDoor, HeuristicsCarryAProvenLowerBound) {
  const auto w = write("room.tilt", room);
  for (const char* a : {"greedy", "beam", "collect_ab"}) {
    const auto j = json_of(run_tiltlab({"collect", w, "--algorithm", a, "--json"}), 0);
    EXPECT_GE(j["lower_bound"].get<int>(), 3) << a;  // the corners' axis spread and merge distance
    EXPECT_FALSE(j["lower_bound_method"].is_null()) << a;
    EXPECT_EQ(j["optimal"], j["length"] == j["lower_bound"]) << a;
  }
  const auto map01 = tilt::test::shared_path("worlds/becker/becker_map01.map");
  if (!map01) GTEST_SKIP() << "../shared/worlds/becker not present";
  const auto e = json_of(run_tiltlab({"collect", map01->string(), "--algorithm", "greedy", "--strategy", "eppstein", "--json"}), 0);
  EXPECT_LE(e["lower_bound"].get<int>(), e["length"].get<int>());
  if (e["lower_bound"] == e["length"]) EXPECT_EQ(e["optimal"], true);
}

TEST_F(CliFrontDoor, AxisSpreadBoundsAGreedyPlanOnAMovingAiMap) {
  const auto map = tilt::test::shared_path("worlds/movingai/random-32-32-10.map");
  if (!map) GTEST_SKIP() << "../shared/worlds/movingai not present";
  const auto j = json_of(run_tiltlab({"collect", map->string(), "--algorithm", "greedy", "--json"}), 0);
  EXPECT_GE(j["lower_bound"].get<int>(), 62);  // was 1
  EXPECT_LE(j["lower_bound"].get<int>(), j["length"].get<int>());
}

// Each upper bound is named by the algorithm that found it.
TEST_F(CliFrontDoor, AutoNamesItsUpperBounds) {
  const auto j = json_of(run_tiltlab({"collect", write("room.tilt", room), "--json"}), 0);
  ASSERT_TRUE(j["upper_bounds"].is_array());
  bool greedy = false, exact = false;
  for (const auto& u : j["upper_bounds"]) {
    greedy = greedy || u["algorithm"] == "greedy";
    exact = exact || u["algorithm"] == "exact";
    EXPECT_GE(u["length"].get<int>(), 3);
  }
  EXPECT_TRUE(greedy) << j.dump();
  EXPECT_TRUE(exact) << j.dump();
  EXPECT_EQ(j["upper_bounds"][0]["length"], j["length"]);
}

// A world's `; model` line is every command's default; flags override it, and say so.
TEST_F(CliFrontDoor, TheModelLineIsTheDefault) {
  // Two large particles in a corridor: under the world's model (maximal large) one `r`
  // packs them at the right end; discrete small would merge nothing with one `r`.
  const auto w = write("corridor.tilt", "; model maximal large non-sticky\n#######\n#o.o..#\n#######\n");
  const auto s = json_of(run_tiltlab({"simulate", w, "--moves", "r", "--json"}), 0);
  EXPECT_EQ(s["model"], "maximal");
  EXPECT_EQ(s["particles"], "large");
  const auto c = json_of(run_tiltlab({"collect", w, "--algorithm", "exact", "--json"}), 0);
  EXPECT_EQ(c["model"], "maximal");
  EXPECT_EQ(c["particles"], "large");
  EXPECT_EQ(c["length"], 1);
  const auto o = json_of(run_tiltlab({"collect", w, "--algorithm", "exact", "--model", "discrete", "--json"}), 0);
  EXPECT_EQ(o["model"], "discrete");
  EXPECT_NE(o["note"].get<std::string>().find("overrides the world's '; model maximal large non-sticky'"), std::string::npos)
      << o["note"];
  const auto bad = run_tiltlab({"info", write("bad.tilt", "; model sideways small\n###\n#.#\n###\n")});
  EXPECT_EQ(bad.exit_code, 0) << "info does not need the model";
  const auto badc = run_tiltlab({"collect", write("bad2.tilt", "; model sideways small\n###\n#.#\n###\n")});
  EXPECT_EQ(badc.exit_code, 1);
  EXPECT_NE(badc.err.find("unknown move kind 'sideways'"), std::string::npos) << badc.err;
}

// analyze's help states the memory limit it applies.
TEST_F(CliFrontDoor, AnalyzeHelpStatesItsMemoryDefault) {
  const auto h = run_tiltlab({"analyze", "--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("not given = 2048"), std::string::npos) << h.out;
  const auto j = json_of(run_tiltlab({"analyze", write("room.tilt", room), "--json"}), 10);
  EXPECT_EQ(j["limits"]["max_memory_mb"], 2048);
  EXPECT_EQ(j["answer"], "yes");
}

// Text output: seconds with six decimals, booleans spelled true/false.
TEST_F(CliFrontDoor, TextOutputHasFixedPrecision) {
  const auto r = run_tiltlab({"collect", write("room.tilt", room)});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto at = r.out.find("seconds: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string v = r.out.substr(at + 9, r.out.find('\n', at) - at - 9);
  ASSERT_NE(v.find('.'), std::string::npos) << v;
  EXPECT_EQ(v.size() - v.find('.') - 1, 6u) << v;
  EXPECT_EQ(v.find('e'), std::string::npos) << v;
  EXPECT_NE(r.out.find("optimal: true"), std::string::npos) << r.out;
}

// A validated forward certificate decides the satisfiable side even when the world's
// exhaustive search runs out of time.
TEST_F(CliFrontDoor, ReduceVerifyTrustsAValidatedCertificate) {
  const auto cnf = tilt::test::shared_path("cnf/uf20-01.cnf");
  if (!cnf) GTEST_SKIP() << "../shared/cnf not present";
  const auto r = run_tiltlab({"reduce", "--verify", cnf->string(), "--max-seconds", "3", "--json"});
  const auto j = json_of(r, 10);
  EXPECT_EQ(j["verdict"], "satisfiable");
  EXPECT_EQ(j["answer"], "yes");
  EXPECT_EQ(j["verified"], true);
  EXPECT_TRUE(j["plan"].is_string());
  EXPECT_TRUE(j["assignment"].is_string());
  EXPECT_EQ(j["plan_source"], j["world_result"] == "delivered" ? "search" : "forward_certificate");
  const auto text = run_tiltlab({"reduce", "--verify", cnf->string(), "--max-seconds", "3"});
  EXPECT_EQ(text.exit_code, 10);
  EXPECT_NE(text.out.find("certificate: "), std::string::npos) << text.out;
}

}  // namespace
