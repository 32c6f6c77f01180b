// Virtual walls against brute force over wall sets: on 200 tiny random worlds that are not
// collectable as they are (and 30 that are; all four models, sticky too, 2D and 3D, random
// partial particle sets) the oracle tries every set of 0..3
// candidate cells (free, no target, no particle at the start) with the brute-force
// collectability search on the reference simulator; repair() must find a set of the same
// (minimum) size, say it is minimal, and return a plan the reference simulator confirms on
// the repaired world — or, where no set of at most 3 walls works, answer not collectable.
#include <gtest/gtest.h>

#include <atomic>
#include <iostream>
#include <map>
#include <random>

#include "checkers/reference_simulator.hpp"
#include "support/brute_force.hpp"
#include "support/test_support.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/repair.hpp"

namespace tilt::plan {
namespace {

using analysis::Verdict;

// The walls written into the grid by hand (not with_walls, which is under test).
World walled(const World& w, const std::vector<std::int32_t>& walls) {
  std::vector<CellKind> kinds;
  for (std::int32_t i = 0; i < w.grid_size(); ++i) kinds.push_back(w.kind(i));
  for (auto c : walls) kinds[static_cast<std::size_t>(c)] = CellKind::Obstacle;
  World out(w.width(), w.height(), w.layers(), kinds, w.particles());
  out.set_dimensions(w.dimensions());
  return out;
}

// The fewest walls (at most `k_max`) that make the world collectable, by trying every set.
std::optional<std::size_t> brute_min_walls(const World& w, const Model& m, std::size_t k_max) {
  std::vector<std::int32_t> cand;
  for (auto c : w.free_cells())
    if (!w.is_target(c) && !w.initial().test(static_cast<std::size_t>(c))) cand.push_back(c);
  const std::size_t n = cand.size();
  for (std::size_t k = 0; k <= k_max && k <= n; ++k)
    for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
      if (static_cast<std::size_t>(__builtin_popcount(mask)) != k) continue;
      std::vector<std::int32_t> walls;
      for (std::size_t i = 0; i < n; ++i)
        if (mask >> i & 1u) walls.push_back(cand[i]);
      if (test::brute_collectable(walled(w, walls), m)) return k;
    }
  return std::nullopt;
}

World tiny_world(std::mt19937_64& rng, int k) {
  test::RandomWorldOptions opt;
  const bool three_d = k % 7 == 6;
  opt.max_width = three_d ? 3 : 6;
  opt.max_height = three_d ? 3 : 5;
  opt.max_layers = three_d ? 2 : 1;
  opt.connected = k % 7 != 3;
  opt.target_density = k % 4 == 0 ? 0.15 : 0.0;
  while (true) {
    opt.obstacle_density = std::uniform_real_distribution<double>(0.1, 0.5)(rng);
    World w = test::random_world(rng, opt);
    if (w.free_count() > 14 || w.free_count() < 4) continue;
    std::vector<std::int32_t> cells = w.free_cells();
    std::shuffle(cells.begin(), cells.end(), rng);
    cells.resize(std::uniform_int_distribution<std::size_t>(2, std::min<std::size_t>(4, cells.size()))(rng));
    w.set_particles(cells);
    return w;
  }
}

TEST(Repair, FindsTheMinimumNumberOfWallsOnTinyWorlds) {
  std::mt19937_64 rng(2026);
  const Model models[] = {{MoveKind::Discrete, ParticleSize::Small, false},
                          {MoveKind::Maximal, ParticleSize::Small, false},
                          {MoveKind::Discrete, ParticleSize::Large, false},
                          {MoveKind::Maximal, ParticleSize::Large, false},
                          {MoveKind::Maximal, ParticleSize::Large, true}};
  std::map<std::string, int> seen;  // what the worlds exercised
  // Random worlds until 200 of them are not collectable as they are (most tiny worlds are):
  // those are the cases where walls are searched for.
  for (int k = 0; (seen["walls"] < 120 || seen["walls"] + seen["impossible"] < 200) && k < 50000; ++k) {
    const World w = tiny_world(rng, k);
    const Model& m = models[k % 5];
    const std::string where = "world " + std::to_string(k) + " model " + std::to_string(k % 5);
    const auto expect = brute_min_walls(w, m, 3);
    if (expect == 0u && seen["none needed"] >= 30) continue;
    RepairRequest req;
    req.max_walls = 3;
    const auto r = repair(w, m, req, Budget{});
    if (!expect) {
      ++seen["impossible"];
      ASSERT_EQ(r.answer, Verdict::NotCollectable) << where << " " << r.method;
      EXPECT_GT(r.none_below, 3u) << where;
      continue;
    }
    ++seen[*expect == 0 ? "none needed" : "walls"];
    ASSERT_EQ(r.answer, Verdict::Collectable) << where << " " << r.method;
    EXPECT_EQ(r.walls.size(), *expect) << where;
    EXPECT_TRUE(r.minimal) << where;
    EXPECT_EQ(r.none_below, *expect) << where;
    ASSERT_TRUE(r.repaired && r.plan && r.plan->has_plan) << where;
    EXPECT_EQ(r.plan->verified, true) << where;
    // The walls are candidates, and the plan collects the repaired world (reference simulator).
    for (auto c : r.walls) {
      EXPECT_TRUE(w.is_free(c) && !w.is_target(c) && !w.initial().test(static_cast<std::size_t>(c))) << where;
      EXPECT_FALSE(r.repaired->is_free(c)) << where;
    }
    const World repaired = walled(w, r.walls);
    checkers::ReferenceSimulator sim(repaired, m);
    sim.apply(r.plan->plan);
    EXPECT_TRUE(sim.collected()) << where;
  }
  // The sweep must exercise every kind of answer (sets of two or more walls are rare in
  // worlds this small: the bottles below need them).
  EXPECT_GE(seen["walls"] + seen["impossible"], 200);
  EXPECT_GE(seen["walls"], 120);
  EXPECT_GE(seen["impossible"], 20);
  EXPECT_EQ(seen["none needed"], 30);
  for (const auto& [what, n] : seen) std::cout << what << ": " << n << "\n";
}

TEST(Repair, DisconnectedWorldsNeedNoSearch) {
  // Walls never join components: answered from the first analysis, for any wall count.
  const World w = [] {
    std::vector<CellKind> k(5 * 3, CellKind::Obstacle);
    for (int x : {0, 1, 3, 4})
      for (int y = 0; y < 3; ++y) k[static_cast<std::size_t>(x + 5 * y)] = CellKind::Free;
    return World(5, 3, 1, k, {0, 4});
  }();
  RepairRequest req;
  req.max_walls = 64;
  const auto r = repair(w, Model{}, req, Budget{});
  EXPECT_EQ(r.answer, Verdict::NotCollectable);
  EXPECT_EQ(r.sets_decided, 1u);
  EXPECT_NE(r.method.find("theory"), std::string::npos);
  req.max_walls = 65;
  EXPECT_THROW(repair(w, Model{}, req, Budget{}), InputError);
}

TEST(Repair, StopsWhenTheBudgetEnds) {
  // The paper's bottles (Fig. 3b) under maximal moves are not collectable; with a raised
  // stop flag the search ends after the first analysis, answer unknown, reason stopped.
  const World w = io::parse_tilt(
      "#############\n#...........#\n###.#####.###\n##...###...##\n##...###...##\n##o..###..o##\n#############\n",
      "bottles.tilt");
  const Model m{MoveKind::Maximal, ParticleSize::Small, false};
  std::atomic<bool> stop{true};
  RepairRequest req;
  req.max_walls = 6;
  const auto r = repair(w, m, req, Budget{Limits{}, &stop});
  EXPECT_EQ(r.answer, Verdict::Unknown);
  EXPECT_EQ(r.stop_reason, StopReason::Stopped);
  EXPECT_LE(r.sets_decided, 2u);
  // With time, walls get the particles out of the bottles.
  const auto found = repair(w, m, RepairRequest{}, Budget{});
  ASSERT_EQ(found.answer, Verdict::Collectable) << found.method;
  EXPECT_TRUE(found.minimal);
  EXPECT_EQ(found.plan->verified, true);
  // One wall per bottle at least; brute force over every set of at most 2 agrees.
  EXPECT_EQ(brute_min_walls(w, m, 2), found.walls.size());
  EXPECT_GE(found.walls.size(), 2u);
}

TEST(Repair, PaperFigureThreeWorlds) {
  // instances/impossible/README.md's table.
  const auto load = [](const std::string& name) {
    return io::read_world(std::string(TILT_SOURCE_DIR) + "/instances/impossible/" + name);
  };
  const Model small_max{MoveKind::Maximal, ParticleSize::Small, false};
  const Model large_max{MoveKind::Maximal, ParticleSize::Large, false};
  struct Row {
    const char* file;
    Model model;
    Verdict answer;
    std::vector<Cell> walls;
  };
  const Row rows[] = {
      {"fig3a_disconnected.tilt", small_max, Verdict::NotCollectable, {}},
      {"fig3a_disconnected.tilt", large_max, Verdict::NotCollectable, {}},
      {"fig3b_bottles.tilt", small_max, Verdict::Collectable, {{2, 3}, {8, 3}}},
      {"fig3b_bottles.tilt", large_max, Verdict::Collectable, {{2, 3}, {10, 3}}},
      {"fig3b_bottles_full.tilt", small_max, Verdict::NotCollectable, {}},
      {"fig3d_large.tilt", large_max, Verdict::Collectable, {{4, 1}}},
  };
  for (const auto& row : rows) {
    const World w = load(row.file);
    const auto r = repair(w, row.model, RepairRequest{}, Budget{});
    ASSERT_EQ(r.answer, row.answer) << row.file;
    std::vector<Cell> walls;
    for (auto c : r.walls) walls.push_back(w.cell(c));
    EXPECT_EQ(walls, row.walls) << row.file;
    if (r.answer == Verdict::Collectable) {
      EXPECT_TRUE(r.minimal) << row.file;
      EXPECT_EQ(r.plan->verified, true) << row.file;
    }
  }
}

}  // namespace
}  // namespace tilt::plan
