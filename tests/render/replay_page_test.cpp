// The replay page: tiltlab's embedded trace agrees with the engine, the page is one
// self-contained file (no external resources), and hostile titles cannot break out.
#include <gtest/gtest.h>

#include <random>

#include "ascii_world.hpp"
#include "checkers/simulation.hpp"
#include "support/test_support.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/render/plan_file.hpp"
#include "tilt/render/replay_page.hpp"

using namespace tilt;
using namespace tilt::render;
using tilt::render::test::ascii_world;

TEST(ReplayTrace, MatchesTheEngineStepByStep) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed);
    tilt::test::RandomWorldOptions opt;
    opt.particle_density = 0.7;
    opt.target_density = 0.08;
    World w = tilt::test::random_world(rng, opt);
    Plan plan = tilt::test::random_plan(rng, w, 20);
    Model m{seed % 2 ? MoveKind::Discrete : MoveKind::Maximal, seed % 3 ? ParticleSize::Small : ParticleSize::Large, true};
    ReplayTrace t = replay_trace(w, m, plan, 1000000);
    Engine e(w, m);
    std::size_t delivered = 0;
    Bitset c = e.start(&delivered);
    ASSERT_EQ(t.unique.size(), plan.size() + 1);
    for (std::size_t k = 0; k <= plan.size(); ++k) {
      if (k) delivered += e.apply(c, plan[k - 1]);
      std::vector<std::int32_t> cells;
      c.for_each([&](std::size_t i) { cells.push_back(static_cast<std::int32_t>(i)); });
      ASSERT_EQ(t.unique[k], cells.size()) << "seed " << seed;
      ASSERT_EQ(t.hash[k], occupancy_hash(cells)) << "seed " << seed;
      ASSERT_EQ(t.delivered[k], delivered) << "seed " << seed;
    }
    ASSERT_EQ(t.checkpoint_steps.front(), 0u);
    ASSERT_EQ(t.checkpoint_steps.back(), plan.size());
    EXPECT_EQ(t.collected, e.collected(c));
  }
}

TEST(ReplayTrace, CheckpointBudgetIsRespected) {
  World w = ascii_world({"##########", "#........#", "#........#", "##########"});
  Plan plan(200, Direction::Left);
  ReplayTrace t = replay_trace(w, Model{}, plan, 50);
  std::size_t inner = 0;
  for (std::size_t k = 1; k + 1 < t.checkpoint_steps.size(); ++k) inner += t.checkpoint_cells[k].size();
  EXPECT_LE(inner, 50u);
  EXPECT_EQ(t.checkpoint_steps.back(), 200u);
}

TEST(OccupancyHash, IsFnv1a) {
  EXPECT_EQ(occupancy_hash({}), 2166136261u);
  EXPECT_EQ(occupancy_hash({0}), 2166136261u * 16777619u);
}

TEST(ReplayPage, SelfContainedAndEscaped) {
  World w = ascii_world({"#####", "#o.T#", "#.o.#", "#####"});
  ReplayOptions o;
  o.title = "</script><script>alert(1)</script> & co";
  std::string page = replay_html(w, Model{}, parse_plan("rrd", 2), o);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);  // no external scripts or images
  EXPECT_EQ(page.find("/*TILT_DATA*/"), std::string::npos);
  EXPECT_EQ(page.find("<script>alert"), std::string::npos);
  EXPECT_NE(page.find("&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(page.find("\"plan\":\"rrd\""), std::string::npos);
  // Exactly the two script elements of the template.
  std::size_t opens = 0;
  for (auto p = page.find("<script"); p != std::string::npos; p = page.find("<script", p + 1)) ++opens;
  EXPECT_EQ(opens, 2u);
}

TEST(PlanFile, LettersWhitespaceCommentsAndLocatedErrors) {
  EXPECT_EQ(to_string(parse_plan_text("; a comment\nul dr\n  # another\nrr\n", 2, "p")), "uldrrr");
  try {
    parse_plan_text("ul\nrx\n", 2, "plan.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.located(), "plan.txt:2:2: 'x' is not a move (use u d l r)");
  }
  EXPECT_THROW(parse_plan_text("uf", 2, "p"), InputError);
  EXPECT_EQ(parse_plan_text("uf", 3, "p").size(), 2u);
  EXPECT_THROW(read_plan_file("/nonexistent/plan.txt", 2), InputError);
}

// Exits and sensitive cells: the trace's lost count after every prefix and its first
// sensitive rest equal checkers::simulate's (the program's simulate), and the payload
// names exits 'E' and sensitive cells 'X'.
TEST(ReplayTrace, LostAndSensitiveRestsMatchSimulate) {
  int with_loss = 0, with_rest = 0;
  for (std::uint64_t seed = 1; seed <= 80; ++seed) {
    std::mt19937_64 rng(seed);
    tilt::test::RandomWorldOptions opt;
    opt.particle_density = 0.6;
    opt.exit_density = 0.1;
    opt.sensitive_density = 0.1;
    opt.target_density = seed % 4 == 0 ? 0.05 : 0.0;
    World w = tilt::test::random_world(rng, opt);
    Plan plan = tilt::test::random_plan(rng, w, 12);
    Model m{seed % 2 ? MoveKind::Discrete : MoveKind::Maximal, seed % 3 ? ParticleSize::Small : ParticleSize::Large, true};
    const ReplayTrace t = replay_trace(w, m, plan, 1000000);
    ASSERT_EQ(t.lost.size(), plan.size() + 1);
    for (std::size_t k = 0; k <= plan.size(); ++k) {
      const Plan prefix(plan.begin(), plan.begin() + static_cast<std::ptrdiff_t>(k));
      const auto s = checkers::simulate(w, m, prefix, checkers::CrossCheck::Always);
      ASSERT_EQ(t.lost[k], s.lost) << "seed " << seed << " step " << k;
      if (k == plan.size()) {
        if (s.sensitive_step) {
          ASSERT_FALSE(t.sensitive_steps.empty()) << "seed " << seed;
          EXPECT_EQ(t.sensitive_steps.front(), *s.sensitive_step) << "seed " << seed;
          ++with_rest;
        } else {
          EXPECT_TRUE(t.sensitive_steps.empty()) << "seed " << seed;
        }
      }
    }
    with_loss += t.lost.back() > 0;
    const std::string page = replay_html(w, m, plan, ReplayOptions{});
    if (!w.exits().empty()) {
      EXPECT_NE(page.find("\"exits\":true"), std::string::npos);
      EXPECT_NE(page.find("\"lost\":["), std::string::npos);
    }
  }
  EXPECT_GT(with_loss, 10);
  EXPECT_GT(with_rest, 5);
}
