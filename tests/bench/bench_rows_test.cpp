// Bench rows: CSV and JSON Lines round trips (nulls, empty texts, quoting), resume keys,
// cut-off last lines and files of another schema.
#include <gtest/gtest.h>

#include "cli/run_program.hpp"
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tilt/core/input_error.hpp"
#include "tilt/experiments/bench_rows.hpp"

using nlohmann::json;
using namespace tilt::experiments;

namespace {

json sample_row(int k) {
  json r;
  r["run"] = k;
  r["world"] = k == 1 ? "odd, \"quoted\" name.tilt" : "w" + std::to_string(k) + ".tilt";
  r["world_hash"] = "00ff00ff00ff00ff";
  r["cells"] = 10 + k;
  r["algorithm"] = "greedy";
  r["model"] = "discrete";
  r["particles"] = "small";
  r["seed"] = 1;
  r["max_seconds"] = 2.5;
  r["max_nodes"] = 0;
  r["max_memory_mb"] = 0;
  r["status"] = k == 2 ? "limit_reached" : "found";
  r["stop_reason"] = k == 2 ? json("time") : json(nullptr);
  r["length"] = k == 2 ? json(nullptr) : json(k);
  r["optimal"] = false;
  r["lower_bound"] = 1;
  r["nodes_expanded"] = 12345678901ll;
  r["seconds"] = 0.1 + k;
  r["peak_memory_mb"] = 3;
  r["verified"] = k != 2;
  r["plan"] = k == 0 ? json("") : k == 2 ? json(nullptr) : json("udlr");
  r["note"] = "a note, with a comma";
  r["tiltlab_version"] = "0.1.0";
  r["host"] = "h";
  return r;
}

class BenchRows : public tilt::test::ScratchDirTest {
 protected:
  BenchRows() : ScratchDirTest("bench_rows_") {}
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
};

}  // namespace

TEST_F(BenchRows, CsvAndJsonLinesRoundTrip) {
  for (const std::string name : {"r.csv", "r.jsonl"}) {
    {
      RowWriter w(path(name));
      for (int k = 0; k < 3; ++k) w.write(sample_row(k));
    }
    const auto rows = read_rows(path(name));
    ASSERT_EQ(rows.size(), 3u) << name;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(rows[static_cast<std::size_t>(k)], sample_row(k)) << name << " row " << k;
  }
  // The empty plan (already collected) and no plan stay apart in CSV.
  const auto rows = read_rows(path("r.csv"));
  EXPECT_EQ(rows[0]["plan"], "");
  EXPECT_TRUE(rows[2]["plan"].is_null());
}

TEST_F(BenchRows, KeyIgnoresResultsAndNumberSpelling) {
  json a = sample_row(0), b = sample_row(0);
  b["seconds"] = 99.0;
  b["status"] = "infeasible";
  b["run"] = 7;
  EXPECT_EQ(row_key(a), row_key(b));
  b["max_seconds"] = 2.5;
  a["max_seconds"] = 2.5;
  a["max_nodes"] = 0.0;  // read back from another writer
  EXPECT_EQ(row_key(a), row_key(b));
  b["seed"] = 2;
  EXPECT_NE(row_key(a), row_key(b));
  b = sample_row(0);
  b["world_hash"] = "1111111111111111";
  EXPECT_NE(row_key(a), row_key(b));
}

TEST_F(BenchRows, CutOffLastLineIsDroppedAndOverwritten) {
  {
    RowWriter w(path("r.csv"));
    w.write(sample_row(0));
  }
  std::ofstream(path("r.csv"), std::ios::app) << "5,w5.tilt,00ff";  // a crash in mid-line
  EXPECT_EQ(read_rows(path("r.csv")).size(), 1u);
  {
    RowWriter w(path("r.csv"));
    w.write(sample_row(1));
  }
  const auto rows = read_rows(path("r.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1], sample_row(1));
}

TEST_F(BenchRows, ForeignFilesAreRefused) {
  std::ofstream(path("other.csv")) << "a,b\n1,2\n";
  EXPECT_THROW(RowWriter w(path("other.csv")), tilt::InputError);
  EXPECT_THROW(read_rows(path("other.csv")), tilt::InputError);
  std::ofstream(path("bad.jsonl")) << "{\"run\":1}\nnot json\n";
  try {
    read_rows(path("bad.jsonl"));
    FAIL() << "no error";
  } catch (const tilt::InputError& e) {
    EXPECT_EQ(e.line(), 2);
  }
  EXPECT_THROW(row_format("r.txt"), tilt::InputError);
  EXPECT_TRUE(read_rows(path("missing.csv")).empty());
}

TEST_F(BenchRows, WriteRowsReplacesTheFile) {
  write_rows(path("r.jsonl"), {sample_row(2), sample_row(1)});
  write_rows(path("r.jsonl"), {sample_row(0)});
  const auto rows = read_rows(path("r.jsonl"));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0], sample_row(0));
}
