// The units of check bounds, check worst and experiment paper (unit_sweep.hpp) with a
// stand-in unit: three shards merged give what the units give in one process; a rerun skips
// what its file holds; a line cut off by a kill is run again, and so is a unit that crashed;
// a merge refuses missing units and the units of another sweep; bad combinations of options
// are one InputError each.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli/run_program.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/experiments/unit_sweep.hpp"
#include "support/test_support.hpp"

using nlohmann::json;
using namespace tilt;
using namespace tilt::experiments;

namespace {

using tilt::test::input_error_file;

constexpr std::size_t units = 10;
const json settings = {{"command", "test"}, {"seed", 7}};

// A unit's result: JSON that depends on the unit, with a double that must survive its text.
std::string unit_result(std::size_t i) {
  return json{{"unit", i}, {"square", i * i}, {"third", static_cast<double>(i) / 3}, {"name", "u" + std::to_string(i)}}.dump();
}

class UnitSweep : public tilt::test::ScratchDirTest {
 protected:
  UnitSweep() : ScratchDirTest("unit_sweep_") {}
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // Runs shard k/n into its file with `jobs`; returns what ShardWritten said, counting the units run here.
  ShardWritten shard(unsigned k, unsigned n, const std::string& file, unsigned jobs = 1, const json& s = settings) {
    UnitOptions o;
    o.jobs = jobs;
    o.shard = k;
    o.shards = n;
    o.units_out = file;
    const auto map = unit_map(o, "test", s);
    EXPECT_TRUE(map);
    try {
      (void)map(units, [this](std::size_t i) {
        ++ran_;
        return unit_result(i);
      });
    } catch (const ShardWritten& w) {
      return w;
    }
    ADD_FAILURE() << "the shard did not end with ShardWritten";
    return {};
  }
  std::vector<std::string> merge(const std::vector<std::string>& files, const json& s = settings, std::size_t n = units) {
    UnitOptions o;
    o.merge = files;
    return unit_map(o, "test", s)(n, [](std::size_t) -> std::string { throw std::logic_error("a merge runs nothing"); });
  }
  std::size_t ran_ = 0;
};

TEST_F(UnitSweep, ThreeShardsMergedAreTheUnitsOfOneRun) {
  std::vector<std::string> files;
  std::size_t total = 0;
  for (unsigned k = 1; k <= 3; ++k) {
    files.push_back(path("shard" + std::to_string(k) + ".jsonl"));
    const auto w = shard(k, 3, files.back(), k == 2 ? 2 : 1);  // shard 2 in two children
    EXPECT_EQ(w.skipped, 0u);
    EXPECT_EQ(w.done, w.units);
    total += w.units;
  }
  EXPECT_EQ(total, units);
  EXPECT_EQ(ran_, 4u + 3u);  // shards 1 and 3 ran here (4 and 3 units); shard 2's children did not count here
  const auto joined = merge(files);
  ASSERT_EQ(joined.size(), units);
  for (std::size_t i = 0; i < units; ++i) EXPECT_EQ(joined[i], unit_result(i)) << i;
  // Shard 1 holds units 1, 4, 7, 10 (every third from the first), one line each, keyed.
  std::ifstream in(files[0]);
  std::vector<json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(json::parse(line));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1]["unit"], 3);
  EXPECT_EQ(lines[1]["units"], units);
  EXPECT_EQ(lines[1]["sweep"], settings);
  EXPECT_EQ(lines[1]["result"].dump(), unit_result(3));
}

TEST_F(UnitSweep, ARerunSkipsWhatItsFileHoldsAndRunsACutOffLineAgain) {
  const auto file = path("s.jsonl");
  EXPECT_EQ(shard(1, 1, file).done, units);
  ran_ = 0;
  auto again = shard(1, 1, file);
  EXPECT_EQ(again.skipped, units);
  EXPECT_EQ(again.done, 0u);
  EXPECT_EQ(ran_, 0u);
  EXPECT_NE(again.message.find("test: shard 1/1: 10 units, 10 already in " + file + ", 0 run now"), std::string::npos)
      << again.message;
  // Kill in mid-write: the last line loses its end. The rerun runs that unit only, on a line of its own.
  const auto size = std::filesystem::file_size(file);
  std::filesystem::resize_file(file, size - 7);
  again = shard(1, 1, file);
  EXPECT_EQ(again.skipped, units - 1);
  EXPECT_EQ(again.done, 1u);
  EXPECT_EQ(ran_, 1u);
  const auto joined = merge({file});
  for (std::size_t i = 0; i < units; ++i) EXPECT_EQ(joined[i], unit_result(i)) << i;
}

TEST_F(UnitSweep, AMergeRefusesMissingUnitsAndOtherSweeps) {
  const auto one = path("one.jsonl"), two = path("two.jsonl");
  shard(1, 2, one);
  EXPECT_EQ(input_error_file([&] { (void)merge({one}); }), "--merge");  // units 2, 4, ... are missing
  try {
    (void)merge({one});
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "5 of the 10 units (2, 4, 6, 8, 10) are in none of the files: run their shards first");
  }
  shard(2, 2, two);
  EXPECT_EQ(merge({one, two}).size(), units);
  // Another sweep's options, another unit count, a file that is not there.
  EXPECT_EQ(input_error_file([&] { (void)merge({one, two}, json{{"command", "test"}, {"seed", 8}}); }), "--merge");
  EXPECT_EQ(input_error_file([&] { (void)merge({one, two}, settings, units + 1); }), "--merge");
  EXPECT_EQ(input_error_file([&] { (void)merge({path("none.jsonl")}); }), path("none.jsonl"));
  // A file shared by two sweeps: each finds its own units, and a rerun of the other sweep skips nothing of its own.
  const json other = {{"command", "test"}, {"seed", 9}};
  EXPECT_EQ(shard(1, 2, one, 1, other).done, 5u);
  EXPECT_EQ(merge({one, two}).size(), units);
}

TEST_F(UnitSweep, AUnitThatCrashesIsNamedAndARerunRunsOnlyIt) {
  const auto file = path("c.jsonl");
  UnitOptions o;
  o.jobs = 2;
  o.units_out = file;
  const auto crash_at_5 = [](std::size_t i) {
    if (i == 5) std::abort();
    return unit_result(i);
  };
  try {
    (void)unit_map(o, "test", settings)(units, crash_at_5);
    ADD_FAILURE() << "a crashed unit went unnoticed";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("test: unit 6 of 10: killed by signal 6", 0), 0u) << e.what();
  }
  // The other nine are in the file; the rerun runs unit 6 only (here, in this process).
  o.jobs = 1;
  try {
    (void)unit_map(o, "test", settings)(units, [this](std::size_t i) {
      ++ran_;
      return unit_result(i);
    });
  } catch (const ShardWritten& w) {
    EXPECT_EQ(w.skipped, units - 1);
    EXPECT_EQ(w.done, 1u);
  }
  EXPECT_EQ(ran_, 1u);
  const auto joined = merge({file});
  for (std::size_t i = 0; i < units; ++i) EXPECT_EQ(joined[i], unit_result(i)) << i;
}

TEST(UnitMap, ChildrenKeepTheUnitOrderAndNameAFailedUnit) {
  UnitOptions three;
  three.jobs = 3;
  const auto map = unit_map(three, "test", settings);
  const auto work = [](std::size_t i) {
    ::usleep(static_cast<useconds_t>((5 - i) * 20000));  // later units end first
    return json(i * i).dump();
  };
  EXPECT_EQ(map(6, work), (std::vector<std::string>{"0", "1", "4", "9", "16", "25"}));
  EXPECT_EQ(map(0, work), std::vector<std::string>{});
  try {
    (void)map(4, [](std::size_t i) -> std::string {
      if (i == 2) throw std::runtime_error("no");
      return "1";
    });
    FAIL() << "a failed child must be reported";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "test: unit 3 of 4: internal error (see stderr)");
  }
}

TEST_F(UnitSweep, BadCombinationsAreOneInputErrorEach) {
  UnitOptions o;
  o.shard = 1;
  o.shards = 3;
  EXPECT_EQ(input_error_file([&] { (void)unit_map(o, "test", settings); }), "--shard");  // no --units-out
  o.units_out = path("a.csv");
  EXPECT_EQ(input_error_file([&] { (void)unit_map(o, "test", settings); }), path("a.csv"));
  o.units_out = path("a.jsonl");
  o.shard = 4;
  EXPECT_EQ(input_error_file([&] { (void)unit_map(o, "test", settings); }), "--shard");
  o.shard = 1;
  o.merge = {path("a.jsonl")};
  EXPECT_EQ(input_error_file([&] { (void)unit_map(o, "test", settings); }), "--merge");
  // Plain, one job: no map (the caller runs its units itself); two jobs: children.
  EXPECT_FALSE(unit_map({}, "test", settings));
  UnitOptions two;
  two.jobs = 2;
  const auto map = unit_map(two, "test", settings);
  ASSERT_TRUE(map);
  const auto out = map(units, unit_result);
  for (std::size_t i = 0; i < units; ++i) EXPECT_EQ(out[i], unit_result(i));
}

}  // namespace
