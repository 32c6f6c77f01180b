// The sweep runner with a stand-in run (no planner): the cross product's order, the same
// rows serially, with --jobs 3 and as three shards merged; resuming after a cut-off file;
// crashed runs as rows and --retry-failed; two outputs at once.
#include <gtest/gtest.h>

#include "cli/run_program.hpp"
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tilt/core/input_error.hpp"
#include "tilt/experiments/bench.hpp"
#include "tilt/experiments/bench_rows.hpp"
#include "bench/fake_runs.hpp"

using nlohmann::json;
using namespace tilt;
using namespace tilt::experiments;

namespace {

using tilt::test::fake_runs;
using tilt::test::fake_settings;

BenchSettings settings(std::vector<std::string> algorithms) { return fake_settings(std::move(algorithms)); }

class BenchRunner : public tilt::test::ScratchDirTest {
 protected:
  BenchRunner() : ScratchDirTest("bench_runner_") {}
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  BenchSummary run(const Sweep& sweep, std::vector<std::string> outputs, unsigned jobs = 1, unsigned shard = 1,
                   unsigned shards = 1, bool retry = false) {
    ExecOptions o;
    o.outputs = std::move(outputs);
    o.jobs = jobs;
    o.shard = shard;
    o.shards = shards;
    o.progress = false;
    o.retry_failed = retry;
    return run_bench(sweep, o);
  }
};

}  // namespace

TEST_F(BenchRunner, CrossProductOrderAndRows) {
  const Sweep sweep(settings({"one", "two"}), fake_runs());
  ASSERT_EQ(sweep.worlds().size(), 4u);
  ASSERT_EQ(sweep.runs().size(), 4u * 2 * 2 * 2);
  EXPECT_EQ(sweep.runs()[1].seed, 2u);  // seeds innermost, worlds outermost
  EXPECT_EQ(sweep.runs()[2].model, "maximal");
  EXPECT_EQ(sweep.runs()[4].algorithm, "two");
  EXPECT_EQ(sweep.runs()[8].world, 1u);
  const json row = sweep.run(5);
  EXPECT_EQ(row["algorithm"], "two");
  EXPECT_EQ(row["run"], 5);
  EXPECT_EQ(row["world"], "maze:2:seed=1");
  EXPECT_EQ(row["seed"], 2);
  EXPECT_EQ(row["status"], "found");
  EXPECT_EQ(row["world_hash"].get<std::string>().size(), 16u);
  EXPECT_THROW(Sweep(settings({"one", "three"}), fake_runs()), InputError);
  BenchSettings bad = settings({"one"});
  bad.models = {"diagonal"};
  EXPECT_THROW(Sweep(bad, fake_runs()), InputError);
}

TEST_F(BenchRunner, SerialJobsAndShardsGiveTheSameFile) {
  const Sweep sweep(settings({"one", "two"}), fake_runs());
  const auto s = run(sweep, {path("serial.csv")});
  EXPECT_EQ(s.done, 32u);
  EXPECT_EQ(s.failed, 0u);
  const auto rows = read_rows(path("serial.csv"));
  ASSERT_EQ(rows.size(), 32u);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i], sweep.run(i)) << i;
  run(sweep, {path("jobs.csv")}, 3);
  EXPECT_EQ(read_rows(path("jobs.csv")), rows);
  std::vector<std::string> shards;
  std::size_t total = 0;
  for (unsigned k = 1; k <= 3; ++k) {
    shards.push_back(path("shard" + std::to_string(k) + ".jsonl"));
    total += run(sweep, {shards.back()}, 2, k, 3).done;
  }
  EXPECT_EQ(total, 32u);
  EXPECT_EQ(read_rows(shards[1]).size(), 11u);  // runs 1, 4, ..., 31
  EXPECT_EQ(merge_rows(shards, path("merged.csv")), 32u);
  EXPECT_EQ(read_rows(path("merged.csv")), rows);
  EXPECT_EQ(shard_runs(7, 2, 3), (std::vector<std::size_t>{1, 4}));
}

TEST_F(BenchRunner, ResumeRunsOnlyWhatIsMissing) {
  const Sweep sweep(settings({"one"}), fake_runs());
  run(sweep, {path("r.csv"), path("r.jsonl")});
  const auto full = read_rows(path("r.csv"));
  ASSERT_EQ(full.size(), 16u);
  // Keep the first 5 rows and half of the sixth, as a killed sweep leaves them.
  std::ifstream in(path("r.csv"));
  std::string text, line;
  for (int k = 0; k < 7 && std::getline(in, line); ++k) text += line + "\n";
  text.resize(text.size() - 10);
  in.close();
  std::ofstream(path("r.csv"), std::ios::trunc) << text;
  const auto s = run(sweep, {path("r.csv")}, 2);
  EXPECT_EQ(s.skipped, 5u);
  EXPECT_EQ(s.done, 11u);
  EXPECT_EQ(read_rows(path("r.csv")), full);
  // Two outputs: a run counts as done only when both hold it; each gets what it lacks.
  std::filesystem::remove(path("r.jsonl"));
  const auto both = run(sweep, {path("r.csv"), path("r.jsonl")});
  EXPECT_EQ(both.done, 16u);
  EXPECT_EQ(read_rows(path("r.jsonl")), full);
  EXPECT_EQ(read_rows(path("r.csv")), full);
  EXPECT_EQ(run(sweep, {path("r.csv"), path("r.jsonl")}).skipped, 16u);
}

TEST_F(BenchRunner, CrashesAreRowsAndRetryRunsThemAgain) {
  if (tilt::test::address_sanitizer) GTEST_SKIP() << "under AddressSanitizer the deliberate SIGSEGV becomes its report and an abort (signal 6), not the 'signal 11' row this test checks";
  const std::string marker = path("fixed");
  const Sweep sweep(settings({"one", "flaky", "crash"}), fake_runs(marker));
  const auto s = run(sweep, {path("r.csv")}, 2);
  EXPECT_EQ(s.done, 48u);
  EXPECT_EQ(s.failed, 32u);
  auto rows = read_rows(path("r.csv"));
  ASSERT_EQ(rows.size(), 48u);
  EXPECT_EQ(rows[4]["algorithm"], "flaky");
  EXPECT_EQ(rows[4]["status"], "crashed");
  EXPECT_NE(rows[4]["note"].get<std::string>().find("signal 11"), std::string::npos);
  EXPECT_EQ(rows[0]["status"], "found");
  EXPECT_EQ(run(sweep, {path("r.csv")}).done, 0u);  // a plain rerun keeps the crashed rows
  std::ofstream(marker) << "\n";
  const auto retry = run(sweep, {path("r.csv")}, 2, 1, 1, true);
  EXPECT_EQ(retry.done, 32u);
  EXPECT_EQ(retry.failed, 16u);  // "crash" still crashes
  rows = read_rows(path("r.csv"));
  ASSERT_EQ(rows.size(), 48u);  // one row per run: the retried rows replaced the old ones
  EXPECT_EQ(rows[4]["status"], "found");
  EXPECT_EQ(rows[8]["status"], "crashed");
}

TEST_F(BenchRunner, BadOptionsFailBeforeAnyRun) {
  const Sweep sweep(settings({"one"}), fake_runs());
  EXPECT_THROW(run(sweep, {path("r.txt")}), InputError);
  EXPECT_THROW(run(sweep, {path("r.csv")}, 1, 4, 3), InputError);
  EXPECT_FALSE(std::filesystem::exists(path("r.csv")));
  EXPECT_THROW(merge_rows({path("missing.csv")}, path("m.csv")), InputError);
}

TEST_F(BenchRunner, MpiRanksGiveTheSameFileAsOneProcess) {
  if (std::string(TILT_MPIEXEC).empty()) GTEST_SKIP() << "built without MPI";
  const auto serial = tilt::test::run_program({BENCH_FAKE_SWEEP, path("serial.csv")});
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  const auto mpi = tilt::test::run_program(tilt::test::mpirun(TILT_MPIEXEC, 3, {BENCH_FAKE_SWEEP, path("mpi.csv")}), 120);
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  const auto rows = read_rows(path("serial.csv"));
  ASSERT_EQ(rows.size(), 48u);
  EXPECT_EQ(rows[8]["status"], "crashed");  // a crash in a rank's run is its row, not the rank's end
  const auto mpi_rows = read_rows(path("mpi.csv"));
  ASSERT_EQ(mpi_rows.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {  // a crashed run's seconds are measured: the rest is equal
    json a = rows[k], b = mpi_rows[k];
    a.erase("seconds");
    b.erase("seconds");
    EXPECT_EQ(a, b) << "row " << k;
  }
  // Rank 0 resumes as a single process does: nothing is left to run.
  const auto again = tilt::test::run_program(tilt::test::mpirun(TILT_MPIEXEC, 3, {BENCH_FAKE_SWEEP, path("serial.csv")}), 120);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_rows(path("serial.csv")), rows);
}
