// The program as a process: info, simulate and convert on small hand-made worlds whose
// answers are worked out by hand in the comments; --help; usage errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using tilt::test::run_tiltlab;

class CliIo : public tilt::test::ScratchDirTest {
 protected:
  CliIo() : ScratchDirTest("tiltlab_cli_io_") {}
};

nlohmann::json parse_json(const tilt::test::ProgramResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one JSON object on one line: " << r.out;
  return nlohmann::json::parse(r.out);
}

// 5 x 4 grid; free cells (1,1) (2,1) (3,1) (1,2) (2,2) (3,2): a 3 x 2 room, diameter 3.
const char* room = "#####\n#.o.#\n#T*.#\n#####\n";

TEST_F(CliIo, InfoReportsSizesCountsAndDiameter) {
  const auto j = parse_json(run_tiltlab({"info", write("room.tilt", room), "--json"}));
  EXPECT_EQ(j["width"], 5);
  EXPECT_EQ(j["height"], 4);
  EXPECT_EQ(j["layers"], 1);
  EXPECT_EQ(j["dimensions"], 2);
  EXPECT_EQ(j["free_cells"], 6);
  EXPECT_EQ(j["obstacle_cells"], 14);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["particles"], 2);
  EXPECT_EQ(j["targets"], 2);
  EXPECT_EQ(j["diameter"], 3);
  EXPECT_EQ(j["diameter_exact"], true);
  EXPECT_TRUE(j["designated"].is_null());
}

TEST_F(CliIo, InfoCountsComponentsAndLayersIn3D) {
  // Two layers of 3 x 1; layer 0: ". # ."  layer 1: ". . ." -> one component via layer 1.
  // Plus an isolated cell? No: every free cell of layer 0 touches layer 1, so 1 component;
  // longest shortest path: (0,0,0) -> (0,0,1) -> (1,0,1) -> (2,0,1) -> (2,0,0) = 4.
  const auto j = parse_json(run_tiltlab({"info", write("w.tilt", ".#.\n---\n...\n"), "--json"}));
  EXPECT_EQ(j["layers"], 2);
  EXPECT_EQ(j["dimensions"], 3);
  EXPECT_EQ(j["free_cells"], 5);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["diameter"], 4);
  // Two separate rooms: components 2, diameter = the larger room's.
  const auto k = parse_json(run_tiltlab({"info", write("two.tilt", "..#.\n..#.\n"), "--json"}));
  EXPECT_EQ(k["components"], 2);
  EXPECT_EQ(k["diameter"], 2);
}

TEST_F(CliIo, SimulateSmallDiscrete) {
  // Particles at (2,1) and (2,2) (o and *). "l": both move left to x=1. "u": (1,2) -> (1,1)
  // merges with (1,1). One cell left: collected.
  const auto j = parse_json(run_tiltlab({"simulate", write("room.tilt", room), "--moves", "lu", "--json"}));
  EXPECT_EQ(j["final"], nlohmann::json::parse("[[1,1]]"));
  EXPECT_EQ(j["unique"], 1);
  EXPECT_EQ(j["delivered"], 0);
  EXPECT_EQ(j["collected"], true);
  EXPECT_EQ(j["cross_checked"], true);
}

TEST_F(CliIo, SimulateLargeStickyDelivers) {
  // Large + sticky: (2,2) starts on a target -> delivered at once. (2,1): "l" -> (1,1),
  // "d" -> (1,2) which is a target: absorbed. Both delivered, nothing left: collected.
  const auto j = parse_json(
      run_tiltlab({"simulate", write("room.tilt", room), "--moves", "ld", "--particles", "large", "--json"}));
  EXPECT_EQ(j["final"], nlohmann::json::array());
  EXPECT_EQ(j["delivered"], 2);
  EXPECT_EQ(j["collected"], true);
  EXPECT_EQ(j["sticky"], true);
  // Without sticky targets the two stay separate particles: (2,1) -l-> (1,1) -d-> (1,2)?
  // (2,2) -l-> (1,2) first, so after "l": (1,1),(1,2); "d": (1,2) blocked by the wall,
  // (1,1) blocked by it -> final (1,1),(1,2), connected.
  const auto k = parse_json(run_tiltlab(
      {"simulate", write("room2.tilt", room), "--moves", "ld", "--particles", "large", "--no-sticky", "--json"}));
  EXPECT_EQ(k["final"], nlohmann::json::parse("[[1,1],[1,2]]"));
  EXPECT_EQ(k["delivered"], 0);
  EXPECT_EQ(k["collected"], true);
}

TEST_F(CliIo, SimulateMaximalSlides) {
  // A 6 x 1 corridor, every cell full; "r" with maximal moves piles everything on x=5.
  const auto j = parse_json(
      run_tiltlab({"simulate", write("c.tilt", "......\n"), "--moves", "r", "--model", "maximal", "--json"}));
  EXPECT_EQ(j["final"], nlohmann::json::parse("[[5,0]]"));
  // Large particles pack at the far end instead: x = 0..5 stay (already packed), so
  // start from three particles with gaps.
  const auto k = parse_json(run_tiltlab({"simulate", write("d.tilt", "o.o..o\n"), "--moves", "r", "--model",
                                         "maximal", "--particles", "large", "--json"}));
  EXPECT_EQ(k["final"], nlohmann::json::parse("[[3,0],[4,0],[5,0]]"));
  EXPECT_EQ(k["unique"], 3);
}

TEST_F(CliIo, ConvertRoundTripsAndWritesTheDfa) {
  const auto in = write("room.tilt", room);
  const auto map = (dir_ / "room.map").string();
  // .map holds neither targets nor particle marks: refused unless --lossy (issue 17).
  const auto refused = run_tiltlab({"convert", in, map});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("map cannot hold the 2 target cells; 2 particles on 6 free cells"), std::string::npos) << refused.err;
  const auto lossy = parse_json(run_tiltlab({"convert", in, map, "--lossy", "--json"}));
  EXPECT_EQ(lossy["dropped"].size(), 2u);
  const auto j = parse_json(run_tiltlab({"info", map, "--json"}));
  EXPECT_EQ(j["free_cells"], 6);
  EXPECT_EQ(j["targets"], 0);  // .map has no targets
  EXPECT_EQ(j["particles"], 6);  // and every free cell is full
  // .tilt -> .tilt keeps targets and particles exactly.
  const auto back = (dir_ / "back.tilt").string();
  ASSERT_EQ(run_tiltlab({"convert", in, back}).exit_code, 0);
  std::ifstream f(back);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, room);
  // The DFA: 4 letters, 6 states (dense order (1,1) (2,1) (3,1) (1,2) (2,2) (3,2));
  // state 0 = (1,1): u stays 0, d -> (1,2) = 3, l stays 0, r -> (2,1) = 1.
  const auto aut = (dir_ / "room.aut").string();
  ASSERT_EQ(run_tiltlab({"convert", in, aut}).exit_code, 0);
  std::ifstream a(aut);
  std::string l1, l2;
  std::getline(a, l1);
  std::getline(a, l2);
  EXPECT_EQ(l1, "4 6");
  EXPECT_EQ(l2, "0 3 0 1");
  // Maximal moves: state 0 under r slides to (3,1) = 2.
  ASSERT_EQ(run_tiltlab({"convert", in, aut, "--model", "maximal"}).exit_code, 0);
  std::ifstream b(aut);
  std::getline(b, l1);
  std::getline(b, l2);
  EXPECT_EQ(l2, "0 3 0 2");
}

TEST_F(CliIo, ConvertImagesBothWays) {
  // A 4 x 2 world -> PBM -> world again; and PGM.
  const auto in = write("w.tilt", "#..#\n....\n");
  for (const char* ext : {"pbm", "pgm"}) {
    const auto img = (dir_ / (std::string("w.") + ext)).string();
    ASSERT_EQ(run_tiltlab({"convert", in, img}).exit_code, 0);
    const auto back = (dir_ / (std::string("w_") + ext + ".tilt")).string();
    ASSERT_EQ(run_tiltlab({"convert", img, back}).exit_code, 0);
    std::ifstream f(back);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "#..#\n....\n") << ext;
  }
}

TEST_F(CliIo, EveryCommandHasHelp) {
  for (const char* cmd : {"info", "simulate", "convert"}) {
    const auto r = run_tiltlab({cmd, "--help"});
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("--json"), std::string::npos) << cmd << ": " << r.out;
  }
  EXPECT_EQ(run_tiltlab({"--help"}).exit_code, 0);
}

TEST_F(CliIo, TextOutputNamesTheFields) {
  const auto r = run_tiltlab({"info", write("room.tilt", room)});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("free_cells: 6\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("diameter: 3\n"), std::string::npos) << r.out;
}

TEST_F(CliIo, RunProgramKeepsArgumentsIntact) {
  // Spaces, quotes and shell characters reach the program as one argument each.
  const auto r = tilt::test::run_program({"/bin/echo", "a b", "'c'", "$HOME;|"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "a b 'c' $HOME;|\n");
  const auto t = tilt::test::run_program({"/bin/sleep", "5"}, 0.2);
  EXPECT_TRUE(t.timed_out);
}

}  // namespace

namespace {

// `-` is standard input wherever a world, plan or formula file is read (issue 17).
TEST_F(CliIo, DashReadsWorldsPlansAndFormulasFromStdin) {
  const std::string file = write("room.tilt", room);
  auto from_file = parse_json(run_tiltlab({"info", file, "--json"}));
  auto from_stdin = parse_json(run_tiltlab({"info", "-", "--json"}, 30, room));
  EXPECT_EQ(from_stdin["world"], "-");
  from_file.erase("world");
  from_stdin.erase("world");
  EXPECT_EQ(from_stdin, from_file);
  // simulate: the world from stdin, and the plan from stdin.
  const auto world_in = parse_json(run_tiltlab({"simulate", "-", "--moves", "lu", "--json"}, 30, room));
  const auto plan_in = parse_json(run_tiltlab({"simulate", file, "--plan-file", "-", "--json"}, 30, "lu\n"));
  EXPECT_EQ(world_in["final"], plan_in["final"]);
  EXPECT_EQ(plan_in["moves"], "lu");
  // collect and analyze read the world from stdin as from a file.
  const auto c = parse_json(run_tiltlab({"collect", "-", "--json"}, 30, room));
  EXPECT_EQ(c["length"], parse_json(run_tiltlab({"collect", file, "--json"}))["length"]);
  // reduce: a DIMACS formula on stdin (x1 or x2; not x1).
  const auto r = run_tiltlab({"reduce", "-", "--verify", "--json"}, 60, "p cnf 2 2\n1 2 0\n-1 0\n");
  EXPECT_EQ(r.exit_code, 10) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["formula_result"], "sat");
}

}  // namespace
