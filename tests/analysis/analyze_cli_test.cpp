// `tiltlab analyze`, `tiltlab info` (holes) and `tiltlab convert` (WKT input) as processes:
// exit codes 10/20/30/1, one JSON object on stdout, witnesses, validated plans, limits that
// stop the analysis by itself, one-line errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/run_program.hpp"
#include "support/test_support.hpp"

namespace tilt::test {
namespace {

namespace fs = std::filesystem;

std::string instance(const std::string& name) {
  return std::string(TILT_CLI_SOURCE_DIR) + "/instances/impossible/" + name;
}

class TempDir {
 public:
  TempDir() {
    dir_ = fs::temp_directory_path() / ("tiltlab_cli_analysis_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  ~TempDir() { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  fs::path dir_;
};

nlohmann::json analyze_json(const std::vector<std::string>& args, int expect_exit) {
  std::vector<std::string> a{"analyze"};
  a.insert(a.end(), args.begin(), args.end());
  a.push_back("--json");
  const auto r = run_tiltlab(a);
  EXPECT_EQ(r.exit_code, expect_exit) << r.err;
  return nlohmann::json::parse(r.out);  // throws (test fails) unless exactly one JSON value
}

TEST(AnalyzeCli, HelpExitsZero) {
  const auto r = run_tiltlab({"analyze", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--max-memory-mb"), std::string::npos);
}

TEST(AnalyzeCli, Fig3aDisconnectedWithWitness) {
  for (const char* particles : {"small", "large"}) {
    const auto j = analyze_json({instance("fig3a_disconnected.tilt"), "--particles", particles}, 20);
    EXPECT_EQ(j["verdict"], "not_collectable");
    EXPECT_EQ(j["reason"], "disconnected");
    EXPECT_EQ(j["witness"]["cells"], nlohmann::json::parse("[[1,1],[7,2]]"));
    ASSERT_EQ(j["witness"]["regions"].size(), 2u);
    EXPECT_EQ(j["witness"]["regions"][0].size(), 12u);
    EXPECT_EQ(j["witness"]["regions"][1].size(), 9u);
    EXPECT_EQ(j["facts"]["components"], 2);
  }
}

TEST(AnalyzeCli, Fig3bBottlesTrappedUnderMaximalOnly) {
  const auto no = analyze_json({instance("fig3b_bottles.tilt"), "--model", "maximal"}, 20);
  EXPECT_EQ(no["reason"], "trapped");
  EXPECT_EQ(no["witness"]["cells"], nlohmann::json::parse("[[2,5],[10,5]]"));
  EXPECT_EQ(no["witness"]["regions"][0], nlohmann::json::parse("[[2,3],[4,3],[2,5],[4,5]]"));
  EXPECT_EQ(no["facts"]["pair_graph_built"], true);
  const auto yes = analyze_json({instance("fig3b_bottles.tilt"), "--model", "discrete"}, 10);
  EXPECT_EQ(yes["reason"], "discrete_connected");
  EXPECT_EQ(yes["facts"]["every_configuration_collectable"], true);
  // Text output names the verdict, reason and witness in words.
  const auto t = run_tiltlab({"analyze", instance("fig3b_bottles.tilt"), "--model", "maximal"});
  EXPECT_EQ(t.exit_code, 20);
  EXPECT_NE(t.out.find("verdict: not_collectable"), std::string::npos);
  EXPECT_NE(t.out.find("witness_cells: 2,5 10,5"), std::string::npos) << t.out;
}

TEST(AnalyzeCli, Fig3dLargeExhaustedAndDiscretePlanVerified) {
  const auto no = analyze_json({instance("fig3d_large.tilt"), "--particles", "large", "--model", "maximal"}, 20);
  EXPECT_EQ(no["reason"], "exhausted");
  EXPECT_EQ(no["facts"]["configurations"], 7);
  const auto yes = analyze_json({instance("fig3d_large.tilt"), "--particles", "large", "--model", "discrete"}, 10);
  EXPECT_EQ(yes["reason"], "found");
  EXPECT_EQ(yes["plan"], "ur");
  EXPECT_EQ(yes["verified"], true);
}

TEST(AnalyzeCli, LimitsGiveUnknownAndExit30) {
  // 249 configurations are needed to connect the large particles of the bottles world.
  const auto j = analyze_json({instance("fig3b_bottles.tilt"), "--particles", "large", "--max-nodes", "5"}, 30);
  EXPECT_EQ(j["verdict"], "unknown");
  EXPECT_EQ(j["reason"], "limit_reached");
  // Theorem 1 decides small particles under discrete moves without any table, so a memory
  // limit far below the pair table does not make the answer unknown (the memory-limit path
  // itself: verdict_test.cpp, LimitsGiveUnknown).
  const auto leaf = shared_path("worlds/leaf/leafBW_8493.map");
  if (leaf) {
    const auto l = analyze_json({leaf->string(), "--max-memory-mb", "16"}, 10);
    EXPECT_EQ(l["reason"], "discrete_connected");
    EXPECT_EQ(l["facts"]["pair_graph_built"], false);
    EXPECT_EQ(l["limits"]["max_memory_mb"], 16);
  }
  const auto maze = shared_path("worlds/movingai/maze512-1-0.map");
  if (maze) {  // 131,071 cells: decided at once, within the default memory limit
    const auto r = run_tiltlab({"analyze", maze->string(), "--json"}, 300);
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.exit_code, 10) << r.err;
    const auto m = nlohmann::json::parse(r.out);
    EXPECT_EQ(m["reason"], "discrete_connected");
    EXPECT_EQ(m["limits"]["max_memory_mb"], 2048);
    EXPECT_EQ(m["facts"]["pair_graph_built"], false);
  }
}

TEST(AnalyzeCli, BadInputIsOneLineAndExit1) {
  const auto missing = run_tiltlab({"analyze", "/nonexistent/world.tilt"});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err.find('\n'), missing.err.size() - 1) << missing.err;
  const auto model = run_tiltlab({"analyze", instance("fig3a_disconnected.tilt"), "--model", "sideways"});
  EXPECT_EQ(model.exit_code, 1);
  TempDir tmp;
  const auto bad = run_tiltlab({"analyze", tmp.write("bad.tilt", "###\n#x#\n###\n")});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(first_line(bad.err).find(tmp.path("bad.tilt") + ":2:"), 0u) << bad.err;
}

TEST(InfoCli, ReportsHoles) {
  TempDir tmp;
  const auto ring = run_tiltlab({"info", tmp.write("ring.tilt", ".....\n.#.#.\n.....\n"), "--json"});
  ASSERT_EQ(ring.exit_code, 0) << ring.err;
  EXPECT_EQ(nlohmann::json::parse(ring.out)["holes"], 2);
  const auto a = run_tiltlab({"info", instance("fig3a_disconnected.tilt"), "--json"});
  EXPECT_EQ(nlohmann::json::parse(a.out)["holes"], 0);
}

TEST(ConvertCli, WktPolygonWithHoleToTilt) {
  TempDir tmp;
  const auto wkt = tmp.write("room.wkt", "POLYGON((0 0,8 0,8 6,0 6,0 0),\n(2 2,4 2,4 4,2 4,2 2))\n");
  const auto out = tmp.path("room.tilt");
  const auto r = run_tiltlab({"convert", wkt, out, "--cell-size", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = run_tiltlab({"info", out, "--json"});
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["width"], 8);
  EXPECT_EQ(j["height"], 6);
  EXPECT_EQ(j["free_cells"], 44);
  EXPECT_EQ(j["holes"], 1);
  // Half the cell size: four times the cells.
  ASSERT_EQ(run_tiltlab({"convert", wkt, out, "--cell-size", "0.5"}).exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(run_tiltlab({"info", out, "--json"}).out)["free_cells"], 176);
  // Without --cell-size, or with malformed WKT: one line, exit 1.
  const auto no_size = run_tiltlab({"convert", wkt, out});
  EXPECT_EQ(no_size.exit_code, 1);
  const auto bad = run_tiltlab({"convert", tmp.write("bad.wkt", "POLYGON((0 0,8 0"), out, "--cell-size", "1"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(first_line(bad.err).find(tmp.path("bad.wkt") + ":1:1: "), 0u) << bad.err;
}

}  // namespace
}  // namespace tilt::test
