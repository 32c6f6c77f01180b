// `tiltlab experiment paper --quick` as a process (CTest label `long`: ~10-20 s).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/run_program.hpp"
#include "image_check.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using tilt::test::first_line;
using tilt::test::run_tiltlab;

namespace {
fs::path dir() { return tilt::render::test::scratch_dir("tilt_cli_experiment"); }
}  // namespace

// The quick experiment writes every table and figure, and its headline numbers are sane:
// the greedy rules never beat the proven optimum, and the tables carry the paper's values.
TEST(CliExperiment, QuickRunWritesTablesAndFigures) {
  auto out = dir() / "experiment";
  auto r = run_tiltlab({"experiment", "paper", "--quick", "--no-png", "--quiet", "--json", "--out", out.string()}, 600);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  for (const char* stem : {"optimal_vs_greedy", "bfs_nodes", "greedy_ratio", "leaf_strategies", "leaf_sizes"}) {
    EXPECT_TRUE(fs::exists(out / (std::string(stem) + ".csv"))) << stem;
    EXPECT_TRUE(fs::exists(out / (std::string(stem) + ".md"))) << stem;
  }
  for (const char* fig : {"optimal_vs_greedy", "nodes_vs_free_cells", "leaf_convergence", "leaf_sizes"}) {
    auto svg = out / (std::string(fig) + ".svg");
    ASSERT_TRUE(fs::exists(svg)) << fig;
    EXPECT_EQ(tilt::render::test::xml_problem(tilt::render::test::slurp(svg.string())), "") << fig;
  }
  EXPECT_TRUE(fs::exists(out / "summary.md"));
  EXPECT_EQ(j["optimal_vs_greedy"]["maps"], 21);
  EXPECT_GE(j["optimal_vs_greedy"]["mean_ratio_best_greedy"].get<double>(), 1.0);
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet and not a terminal: no progress line
  if (!j["shared"].get<std::string>().empty()) {
    // With the paper's maps: tiltlab's optimum for map 01 is the paper's 10.
    std::string csv = tilt::render::test::slurp((out / "optimal_vs_greedy.csv").string());
    EXPECT_NE(csv.find("becker_map01,14,10,10,"), std::string::npos) << csv.substr(0, 400);
  }
}

TEST(CliExperiment, UnknownNameIsBadInput) {
  auto r = run_tiltlab({"experiment", "nonsense", "--out", (dir() / "x").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(first_line(r.err), "NAME: unknown experiment 'nonsense' (known: paper)");
}
