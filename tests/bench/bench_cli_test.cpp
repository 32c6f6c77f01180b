// `tiltlab bench` as a process: one small sweep run serially, with --jobs 2, under
// `mpirun -np 3`, and as three shards (from the `bench sbatch` script) then `bench merge`
// gives the same rows (seconds aside); a sweep killed mid-way and rerun completes only the
// missing runs; the rows agree with an oracle (exact is shortest, every plan verified);
// bad arguments give one line and exit 1; `bench report` prints the table and draws.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "cli/run_program.hpp"
#include "tilt/experiments/bench_rows.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using tilt::test::run_program;
using tilt::test::run_tiltlab;

class CliBench : public tilt::test::ScratchDirTest {
 protected:
  CliBench() : ScratchDirTest("tiltlab_cli_bench_") {}
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // The sweep of the agreement test: 4 worlds x 3 algorithms x 2 seeds = 24 runs (discrete
  // moves: CollectAB under maximal moves may give up, which the row oracle below does not allow).
  std::vector<std::string> sweep() {
    return {"bench", write("room.tilt", "#####\n#...#\n#...#\n#####\n"), "maze:2..3", "polyomino:12",
            "--algorithms", "exact,greedy,collect_ab:random", "--models", "discrete", "--seeds", "1..2",
            "--max-seconds", "20", "--quiet"};
  }
  static std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }
};

// Rows without the columns that may differ between two runs of the same sweep.
std::vector<json> comparable(std::vector<json> rows) {
  for (auto& r : rows) r.erase("seconds");
  return rows;
}

void expect_same_rows(const std::vector<json>& a, const std::vector<json>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  const auto ca = comparable(a), cb = comparable(b);
  for (std::size_t k = 0; k < ca.size(); ++k) EXPECT_EQ(ca[k], cb[k]) << what << ", row " << k;
}

TEST_F(CliBench, SerialJobsMpiAndShardsAgreeRowForRow) {
  const auto serial = run_tiltlab(plus(sweep(), {"--out", path("serial.csv")}), 300);
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  const auto rows = tilt::experiments::read_rows(path("serial.csv"));
  ASSERT_EQ(rows.size(), 24u);

  // The oracle: every row found a verified plan of its length, the exact one is the shortest
  // of its problem and proven optimal, and no plan is shorter than a proven lower bound.
  std::map<std::string, std::uint64_t> exact;
  for (const auto& r : rows) {
    ASSERT_EQ(r["status"], "found") << r.dump();
    EXPECT_EQ(r["verified"], true) << r.dump();
    EXPECT_EQ(r["length"].get<std::size_t>(), r["plan"].get<std::string>().size()) << r.dump();
    const std::string problem = r["world"].get<std::string>() + r["model"].get<std::string>() + r["seed"].dump();
    if (r["algorithm"] == "exact") {
      EXPECT_EQ(r["optimal"], true) << r.dump();
      exact[problem] = r["length"];
    }
  }
  for (const auto& r : rows) {
    const std::string problem = r["world"].get<std::string>() + r["model"].get<std::string>() + r["seed"].dump();
    EXPECT_LE(exact.at(problem), r["length"].get<std::uint64_t>()) << r.dump();
    EXPECT_LE(r["lower_bound"].get<std::uint64_t>(), exact.at(problem)) << r.dump();
    EXPECT_EQ(r["run"].get<std::size_t>(), static_cast<std::size_t>(&r - &rows[0]));
  }

  const auto jobs = run_tiltlab(plus(sweep(), {"--jobs", "2", "--out", path("jobs.jsonl")}), 300);
  ASSERT_EQ(jobs.exit_code, 0) << jobs.err;
  expect_same_rows(rows, tilt::experiments::read_rows(path("jobs.jsonl")), "--jobs 2");

  // Three shards, each run by the Slurm script's own command line, then merged.
  std::vector<std::string> sbatch_args = {"bench", "sbatch"};
  for (const auto& a : sweep())
    if (a != "bench" && a != "--quiet") sbatch_args.push_back(a);
  const auto sb = run_tiltlab(plus(sbatch_args, {"--shards", "3", "--out", path("merged.csv"), "--program", TILTLAB_EXE}));
  ASSERT_EQ(sb.exit_code, 0) << sb.err;
  EXPECT_NE(sb.out.find("#SBATCH --array=1-3"), std::string::npos) << sb.out;
  std::ofstream(path("sweep.sbatch")) << sb.out;
  for (int k = 1; k <= 3; ++k) {
    const auto task = run_program({"/usr/bin/env", "SLURM_ARRAY_TASK_ID=" + std::to_string(k), "bash", path("sweep.sbatch")}, 300);
    ASSERT_EQ(task.exit_code, 0) << task.err;
    EXPECT_TRUE(fs::exists(path("merged.shard" + std::to_string(k) + ".csv")));
  }
  const auto merge = run_tiltlab({"bench", "merge", path("merged.shard1.csv"), path("merged.shard2.csv"),
                                  path("merged.shard3.csv"), "--out", path("merged.csv")});
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  expect_same_rows(rows, tilt::experiments::read_rows(path("merged.csv")), "three shards merged");

#ifdef TILT_MPIEXEC
  if (std::string(TILT_MPIEXEC).empty()) GTEST_SKIP() << "tiltlab was built without MPI";
  const auto mpi = run_program(tilt::test::mpirun(TILT_MPIEXEC, 3, plus({TILTLAB_EXE}, plus(sweep(), {"--out", path("mpi.csv")}))),
                               300);
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  expect_same_rows(rows, tilt::experiments::read_rows(path("mpi.csv")), "mpirun -np 3");
#endif
}

TEST_F(CliBench, KilledSweepResumesWithOnlyTheMissingRuns) {
  // Ten runs that each use their whole 0.3 s: the sweep is killed after about 1.2 s.
  const std::vector<std::string> args = {"bench", "polyomino:150:seeds=1..10", "--algorithms", "exact", "--max-seconds",
                                         "0.3", "--quiet", "--out", path("r.csv")};
  const auto killed = run_tiltlab(args, 1.2);
  ASSERT_TRUE(killed.timed_out) << "the sweep ended before it was killed: " << killed.err;
  const auto before = tilt::experiments::read_rows(path("r.csv"));
  ASSERT_GT(before.size(), 0u);
  ASSERT_LT(before.size(), 10u);
  const auto resumed = run_tiltlab(args, 120);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(std::to_string(before.size()) + " already in " + path("r.csv") + ", " +
                             std::to_string(10 - before.size()) + " run now"),
            std::string::npos)
      << resumed.err;
  const auto after = tilt::experiments::read_rows(path("r.csv"));
  ASSERT_EQ(after.size(), 10u);
  std::set<std::string> worlds;
  for (const auto& r : after) worlds.insert(r["world"].get<std::string>());
  EXPECT_EQ(worlds.size(), 10u);  // every run once
  for (const auto& old : before) {  // the rows of the killed sweep are kept as they were
    const auto same = std::find_if(after.begin(), after.end(), [&](const json& r) { return r["world"] == old["world"]; });
    ASSERT_NE(same, after.end());
    EXPECT_EQ(*same, old);
  }
  // A third run has nothing left to do.
  const auto again = run_tiltlab(args, 120);
  EXPECT_NE(again.err.find("10 already in"), std::string::npos) << again.err;
}

TEST_F(CliBench, RequestsAModelDoesNotAllowAreErrorRows) {
  const auto r = run_tiltlab({"bench", "maze:2", "--algorithms", "collect_ab,greedy", "--particles", "small,large", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = path("stdout.csv");
  std::ofstream(csv) << r.out;
  const auto rows = tilt::experiments::read_rows(csv);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1]["particles"], "large");
  EXPECT_EQ(rows[1]["status"], "error");
  EXPECT_NE(rows[1]["note"].get<std::string>().find("small particles"), std::string::npos) << rows[1].dump();
  EXPECT_EQ(rows[0]["status"], "found");
  EXPECT_NE(r.err.find("1 failed"), std::string::npos) << r.err;
}

TEST_F(CliBench, BadArgumentsGiveOneLineAndExitOne) {
  const auto world = write("room.tilt", "#####\n#...#\n#####\n");
  const std::vector<std::vector<std::string>> cases = {
      {"bench", world, "--algorithms", "fastest"},
      {"bench", world},
      {"bench", "--algorithms", "greedy"},
      {"bench", world, "--algorithms", "greedy", "--shard", "4/3"},
      {"bench", world, "--algorithms", "greedy", "--out", path("r.txt")},
      {"bench", world, "--algorithms", "greedy", "--seeds", "3..1"},
      {"bench", path("missing.tilt"), "--algorithms", "greedy"},
      {"bench", "polyomino:0", "--algorithms", "greedy"},
      {"bench", "merge", path("missing.csv"), "--out", path("m.csv")},
      {"bench", "report", path("missing.csv")},
  };
  for (const auto& args : cases) {
    const auto r = run_tiltlab(args);
    std::string all;
    for (const auto& a : args) all += a + " ";
    EXPECT_EQ(r.exit_code, 1) << all << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << all << "\n" << r.err;
  }
}

TEST_F(CliBench, ReportPrintsTheTableAndDrawsThreePlots) {
  const auto r = run_tiltlab({"bench", "maze:2..4", "polyomino:10..30/10", "--algorithms", "exact,greedy,beam", "--quiet",
                              "--out", path("r.csv")}, 300);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rep = run_tiltlab({"bench", "report", path("r.csv")});
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  // exact is the best on every problem: 6 runs, 6 solved, 6 optimal, ratio 1.
  EXPECT_NE(rep.out.find("exact          6       6        6       0       1.000"), std::string::npos) << rep.out;
  EXPECT_NE(rep.out.find("greedy"), std::string::npos) << rep.out;
  for (const std::string suffix : {".profile.png", ".ratio.png", ".time.png"}) {
    const auto png = path("r" + suffix);
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_GT(fs::file_size(png), 2000u) << png;
  }
}

}  // namespace
