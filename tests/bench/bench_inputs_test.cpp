// Bench inputs: number lists, families, folders, globs, list files, world hashes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tilt/core/input_error.hpp"
#include "tilt/experiments/bench_inputs.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/io/world_io.hpp"

using namespace tilt;
using namespace tilt::experiments;

TEST(BenchInputs, NumberLists) {
  EXPECT_EQ(parse_number_list("7", "x"), (std::vector<std::uint64_t>{7}));
  EXPECT_EQ(parse_number_list("1..3", "x"), (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(parse_number_list("100..300/100,7", "x"), (std::vector<std::uint64_t>{100, 200, 300, 7}));
  for (const std::string bad : {"", "3..1", "1..", "a", "1,,2", "1..5/0", "-1", "0..1000000"})
    EXPECT_THROW(parse_number_list(bad, "--seeds"), InputError) << bad;
}

TEST(BenchInputs, FamiliesAreSizesTimesSeeds) {
  const auto worlds = expand_input("polyomino:20..30/10:seeds=1..3");
  ASSERT_EQ(worlds.size(), 6u);
  EXPECT_EQ(worlds[0].name, "polyomino:20:seed=1");
  EXPECT_EQ(worlds[5].name, "polyomino:30:seed=3");
  EXPECT_EQ(world_hash(worlds[4].world), world_hash(generate::generate("polyomino", 30, 2)));
  EXPECT_NE(world_hash(worlds[0].world), world_hash(worlds[1].world));
  EXPECT_EQ(expand_input("maze:3").size(), 1u);
  EXPECT_EQ(expand_input("maze:3:loops=0.5")[0].name, "maze:3:seed=1:loops=0.5");
  EXPECT_THROW(expand_input("polyomino:"), InputError);
  EXPECT_THROW(expand_input("polyomino:5:colour=red"), InputError);
  EXPECT_THROW(expand_input("vascular:2"), InputError);  // below the family's minimum size
  EXPECT_THROW(expand_input("nofamily:3"), InputError);
}

TEST(BenchInputs, HashSeesContentNotMetadata) {
  World a = generate::generate("maze", 3, 1);
  World b = a;
  b.add_metadata("note", "same world");
  EXPECT_EQ(world_hash(a), world_hash(b));
  EXPECT_EQ(world_hash(a).size(), 16u);
  World c = a;
  c.set_particles({a.free_cells().front()});
  EXPECT_NE(world_hash(a), world_hash(c));
}

TEST(BenchInputs, FoldersGlobsAndLists) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("bench_inputs_" + std::to_string(getpid()));
  fs::create_directories(dir / "sub");
  io::write_world(generate::generate("maze", 2, 1), (dir / "b.tilt").string());
  io::write_world(generate::generate("maze", 3, 1), (dir / "a.tilt").string());
  io::write_world(generate::generate("comb", 3, 1), (dir / "sub" / "c.tilt").string());
  std::ofstream(dir / "readme.txt") << "not a world\n";
  const auto folder = expand_input(dir.string());
  ASSERT_EQ(folder.size(), 3u);
  EXPECT_EQ(fs::path(folder[0].name).filename(), "a.tilt");
  EXPECT_EQ(fs::path(folder[2].name).filename(), "c.tilt");
  EXPECT_EQ(expand_input((dir / "*.tilt").string()).size(), 2u);
  EXPECT_THROW(expand_input((dir / "*.none").string()), InputError);
  std::ofstream(dir / "list.txt") << "# a comment\n" << (dir / "b.tilt").string() << "\n\nmaze:2..3\n";
  const auto listed = expand_inputs({"@" + (dir / "list.txt").string(), (dir / "b.tilt").string()});
  ASSERT_EQ(listed.size(), 3u);  // b.tilt once
  EXPECT_EQ(listed[1].name, "maze:2:seed=1");
  EXPECT_THROW(expand_input((dir / "missing.tilt").string()), InputError);
  fs::create_directories(dir / "empty");
  EXPECT_THROW(expand_input((dir / "empty").string()), InputError);
  fs::remove_all(dir);
}
