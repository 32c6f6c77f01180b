// The anytime thorough planner (plan::thorough_collect). Every plan it returns is replayed
// by the independent validator; it is never longer than the fast heuristic's plan (the
// same call as `collect --algorithm greedy`) and never shorter than the optimum of the
// paper's BFS; a claim of optimality agrees with the BFS; the stop flag ends a long run
// with the best plan so far. The shared worlds (../shared/worlds) are checked against
// the fast heuristic: the small ones here, all of them in test_plan_anytime_long.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include "checkers/plan_validator.hpp"
#include "support/test_support.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/generate/polyomino.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/anytime.hpp"
#include "tilt/plan/beam.hpp"
#include "tilt/plan/bfs.hpp"
#include "tilt/plan/plan_shortening.hpp"

namespace tilt {
namespace {

constexpr Model small_discrete{MoveKind::Discrete, ParticleSize::Small, false};
constexpr Model small_maximal{MoveKind::Maximal, ParticleSize::Small, false};

// The fast heuristic exactly as thorough_collect (and `collect --algorithm greedy`) runs it.
plan::PlanResult greedy(const Engine& e, const Limits& limits, std::optional<std::int32_t> cell = std::nullopt) {
  plan::BeamOptions o;
  o.width = plan::greedy_width(e.world());
  o.fast = true;
  o.cell = cell;
  return plan::beam_collect_shortened(e, e.start(), limits, o);
}

void expect_valid(const World& w, const Model& m, const plan::PlanResult& r, const std::string& what,
                  std::optional<std::int32_t> cell = std::nullopt) {
  ASSERT_TRUE(r.has_plan) << what << ": " << r.note;
  Goal goal;
  goal.cell = cell;
  const auto v = checkers::validate(w, m, r.plan, goal);
  EXPECT_TRUE(v.ok) << what << ": plan " << to_string(r.plan) << " fails: " << v.reason;
}

// A connected random world of at most `width` x `height` cells for `seed`, every cell full
// or (every third seed when `half_full`) half full.
World seeded_world(int seed, int width, int height, bool half_full) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  test::RandomWorldOptions o;
  o.max_width = width;
  o.max_height = height;
  o.connected = true;
  if (half_full) o.particle_density = seed % 3 == 0 ? 0.5 : 1.0;
  return test::random_world(rng, o);
}

void check_against_bfs(const Model& m, int worlds) {
  for (int seed = 1; seed <= worlds; ++seed) {
    const World w = seeded_world(seed, 6, 6, true);
    const Engine e(w, m);
    const std::string what = "seed " + std::to_string(seed);
    const auto best = plan::paper_bfs(e, e.start(), Limits{});
    plan::ThoroughOptions to;
    to.budget_seconds = 0.2;
    // Alternate the exact solver off, so that the beams and suffix re-plans are checked too.
    to.exact = seed % 2 == 0;
    const auto r = plan::thorough_collect(e, e.start(), Limits{}, to);
    if (best.status == plan::Status::Infeasible) {
      EXPECT_FALSE(r.status == plan::Status::Found && r.has_plan) << what;
      continue;
    }
    ASSERT_EQ(best.status, plan::Status::Found) << what;
    expect_valid(w, m, r, what);
    const auto g = greedy(e, Limits{});
    if (g.has_plan) {
      EXPECT_LE(r.plan.size(), g.plan.size()) << what;
    }
    EXPECT_GE(r.plan.size(), best.plan.size()) << what;
    EXPECT_LE(r.lower_bound, best.plan.size()) << what;
    if (r.optimal) {
      EXPECT_EQ(r.plan.size(), best.plan.size()) << what;
    }
  }
}

TEST(Thorough, DiscreteAgreesWithBfsAndBeatsGreedy) { check_against_bfs(small_discrete, 40); }
TEST(Thorough, MaximalAgreesWithBfsAndBeatsGreedy) { check_against_bfs(small_maximal, 40); }

TEST(Thorough, EveryMoveAloneKeepsPlansValid) {
  // A world too big for the exact solver and the BFS: beam restarts and the splices with
  // post-optimisation each on their own, then together.
  const World w = generate::random_polyomino(1500, 3);
  const Engine e(w, small_discrete);
  const auto g = greedy(e, Limits{});
  ASSERT_TRUE(g.has_plan);
  for (int variant = 0; variant < 4; ++variant) {
    plan::ThoroughOptions to;
    to.budget_seconds = 0.5;
    to.restarts = variant != 1;
    to.shorten = variant != 0;
    to.meet = variant != 3;  // the restarts without meeting the best plan
    std::size_t last = 0, calls = 0;
    to.on_improve = [&](double, std::size_t len) {
      if (calls++ > 0) {
        EXPECT_LT(len, last) << "variant " << variant;  // every report improves
      }
      last = len;
    };
    const auto r = plan::thorough_collect(e, e.start(), Limits{}, to);
    expect_valid(w, small_discrete, r, "variant " + std::to_string(variant));
    EXPECT_LE(r.plan.size(), g.plan.size());
    EXPECT_EQ(r.plan.size(), last) << "the last report is the plan returned";
  }
}

TEST(Thorough, RequestedCell) {
  const World w = generate::random_polyomino(60, 5);
  const Engine e(w, small_discrete);
  const auto cell = w.free_cells()[w.free_cells().size() / 2];
  plan::ThoroughOptions to;
  to.cell = cell;
  to.budget_seconds = 0.3;
  const auto r = plan::thorough_collect(e, e.start(), Limits{}, to);
  expect_valid(w, small_discrete, r, "cell", cell);
  const auto g = greedy(e, Limits{}, cell);
  if (g.has_plan) {
    EXPECT_LE(r.plan.size(), g.plan.size());
  }
}

TEST(Thorough, StopFlagReturnsTheBestPlanSoFar) {
  // The budget is far longer than the test: only the flag can end the run early.
  const World w = generate::random_polyomino(3000, 7);
  const Engine e(w, small_discrete);
  std::atomic<bool> stop{false};
  plan::ThoroughOptions to;
  to.stop = &stop;
  Limits l;
  l.max_seconds = 3600;
  std::size_t reports = 0;
  to.on_improve = [&](double, std::size_t) { ++reports; };
  std::thread raiser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    stop = true;
  });
  const auto r = plan::thorough_collect(e, e.start(), l, to);
  raiser.join();
  expect_valid(w, small_discrete, r, "stopped");
  EXPECT_NE(r.note.find("stopped on request"), std::string::npos) << r.note;
  EXPECT_GE(reports, 1u);
}

TEST(Thorough, ProgressShowsBestLengthAndLowerBound) {
  const World w = generate::random_polyomino(400, 11);
  const Engine e(w, small_discrete);
  std::FILE* sink = std::tmpfile();
  Progress progress("thorough", Progress::Mode::Always, sink, 0.0);
  plan::ThoroughOptions to;
  to.progress = &progress;
  to.budget_seconds = 0.3;
  const auto r = plan::thorough_collect(e, e.start(), Limits{}, to);
  expect_valid(w, small_discrete, r, "progress");
  const auto& st = progress.state();
  ASSERT_TRUE(st.upper.has_value());
  EXPECT_EQ(*st.upper, r.plan.size());
  ASSERT_TRUE(st.lower.has_value());
  EXPECT_EQ(*st.lower, r.lower_bound);
  EXPECT_GT(r.lower_bound, 1u);  // the pair bound on a world of 400 cells
  std::fclose(sink);
}

TEST(Thorough, LargeParticlesAreRefused) {
  const World w = generate::random_polyomino(30, 1);
  const Engine e(w, Model{MoveKind::Discrete, ParticleSize::Large, false});
  const auto r = plan::thorough_collect(e, e.start(), Limits{});
  EXPECT_EQ(r.status, plan::Status::LimitReached);
  EXPECT_FALSE(r.has_plan);
}

// The meeting beam (BeamOptions::incumbent) against the plain beam of the same width and
// the BFS optimum: it returns only plans shorter than the incumbent, valid and no shorter
// than the optimum; whenever the plain beam's plan is shorter than the incumbent, the
// meeting finds one at least as short (the same beam, stopped no later); with the optimum
// as incumbent it finds none. Incumbents: the width-1 beam's plan with junk appended (a
// collected swarm stays collected), so that there is room to meet it.
TEST(BeamMeeting, ShorterThanTheIncumbentNeverWorseThanThePlainBeamNeverBelowTheOptimum) {
  int met = 0, compared = 0, met_more = 0;
  for (int seed = 1; seed <= 120; ++seed) {
    const World w = seeded_world(seed, 7, 6, true);
    const Model m = seed % 4 == 0 ? small_maximal : small_discrete;
    const Engine e(w, m);
    const std::string what = "seed " + std::to_string(seed);
    const auto best = plan::paper_bfs(e, e.start(), Limits{});
    if (best.status != plan::Status::Found || best.plan.empty()) continue;
    plan::BeamOptions narrow;
    narrow.width = 1;
    auto inc = plan::beam_collect(e, e.start(), Limits{}, narrow);
    if (!inc.has_plan) continue;
    for (int k = 0; k < 6; ++k) inc.plan.push_back(w.directions()[static_cast<std::size_t>(k) % w.directions().size()]);
    for (std::size_t width : {1, 3, 20}) {
      plan::BeamOptions bo;
      bo.width = width;
      const auto plain = plan::beam_collect(e, e.start(), Limits{}, bo);
      bo.incumbent = &inc.plan;
      const auto r = plan::beam_collect(e, e.start(), Limits{}, bo);
      const std::string at = what + " width " + std::to_string(width);
      if (r.has_plan) {
        expect_valid(w, m, r, at);
        EXPECT_LT(r.plan.size(), inc.plan.size()) << at;
        EXPECT_GE(r.plan.size(), best.plan.size()) << at;
        EXPECT_EQ(r.status, plan::Status::Found) << at;
      }
      if (plain.has_plan && plain.plan.size() < inc.plan.size()) {
        ++compared;
        ASSERT_TRUE(r.has_plan) << at << ": " << r.note;
        EXPECT_LE(r.plan.size(), plain.plan.size()) << at;
      }
      if (r.has_plan && (!plain.has_plan || r.plan.size() < plain.plan.size())) ++met;
      // Asked for its own plan, the meeting beam runs on to it: the plain beam's plan exactly.
      Plan own;
      bo.own_plan = &own;
      const auto both = plan::beam_collect(e, e.start(), Limits{}, bo);
      EXPECT_EQ(own, plain.has_plan ? plain.plan : Plan{}) << at;
      if (plain.has_plan) {
        ASSERT_TRUE(both.has_plan) << at;
        EXPECT_LE(both.plan.size(), plain.plan.size()) << at;
        EXPECT_LE(both.plan.size(), r.has_plan ? r.plan.size() : plain.plan.size()) << at;
        expect_valid(w, m, both, at + " own");
      }
      bo.own_plan = nullptr;
      // Meeting more plans (the plain beam's, the width-1 beam's): never longer than
      // meeting the incumbent alone (the same kept sets, more configurations to hold).
      const std::vector<Plan> more{plain.has_plan ? plain.plan : inc.plan, inc.plan, Plan{}};
      bo.more_incumbents = &more;
      const auto multi = plan::beam_collect(e, e.start(), Limits{}, bo);
      if (r.has_plan) {
        ASSERT_TRUE(multi.has_plan) << at;
        EXPECT_LE(multi.plan.size(), r.plan.size()) << at;
      }
      if (multi.has_plan) {
        expect_valid(w, m, multi, at + " more");
        EXPECT_LT(multi.plan.size(), inc.plan.size()) << at;
        EXPECT_GE(multi.plan.size(), best.plan.size()) << at;
      }
      if (multi.has_plan && (!r.has_plan || multi.plan.size() < r.plan.size())) ++met_more;
      bo.more_incumbents = nullptr;
      bo.incumbent = &best.plan;
      const auto none = plan::beam_collect(e, e.start(), Limits{}, bo);
      EXPECT_FALSE(none.has_plan) << at << ": shorter than the optimum " << to_string(none.plan);
    }
  }
  EXPECT_GT(compared, 50);
  EXPECT_GT(met, 10) << "plans found only by meeting the incumbent";
  EXPECT_GT(met_more, 0) << "plans found only by meeting the other plans";
}

// The look-ahead's estimate against brute force: a breadth-first search of one particle
// from every start cell, its distance into the set the nearest set cell.
TEST(BeamLookahead, EstimateIsTheLoneParticleDistances) {
  int unreachable = 0, capped = 0;
  for (int seed = 1; seed <= 80; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 7919);
    test::RandomWorldOptions o;
    o.max_width = 8;
    o.max_height = 7;
    o.connected = seed % 5 != 0;  // some worlds in pieces: start cells that never reach the set
    o.particle_density = seed % 3 == 0 ? 0.5 : 1.0;
    const World w = test::random_world(rng, o);
    const Model m = seed % 2 ? small_discrete : small_maximal;
    const Engine e(w, m);
    const Bitset start = e.start();
    Bitset set(static_cast<std::size_t>(w.grid_size()));
    for (auto c : w.free_cells())
      if (rng() % 4 == 0) set.set(static_cast<std::size_t>(c));
    if (!set.any()) set.set(static_cast<std::size_t>(w.free_cells().front()));
    std::size_t h = 0, sum = 0;
    for (auto s : w.free_cells()) {
      if (!start.test(static_cast<std::size_t>(s))) continue;
      std::vector<int> dist(static_cast<std::size_t>(w.grid_size()), -1);
      std::vector<std::int32_t> queue{s};
      dist[static_cast<std::size_t>(s)] = 0;
      int into = -1;
      for (std::size_t i = 0; i < queue.size() && into < 0; ++i) {
        const auto q = queue[i];
        if (set.test(static_cast<std::size_t>(q))) into = dist[static_cast<std::size_t>(q)];
        for (auto d : w.directions()) {
          const auto r = e.lone_move(q, d);
          if (dist[static_cast<std::size_t>(r)] < 0) {
            dist[static_cast<std::size_t>(r)] = dist[static_cast<std::size_t>(q)] + 1;
            queue.push_back(r);
          }
        }
      }
      h = into < 0 ? plan::lookahead_never : std::max(h, static_cast<std::size_t>(into));
      if (into >= 0) sum += static_cast<std::size_t>(into);
    }
    const std::string what = "seed " + std::to_string(seed);
    const auto est = plan::lookahead_estimate(e, start, set);
    EXPECT_EQ(est.h, h) << what;
    if (h == plan::lookahead_never) {
      ++unreachable;
      continue;
    }
    EXPECT_EQ(est.sum, sum) << what;
    if (h < 2) continue;
    // Capped: h = the cap, the sum of the distances each capped at it.
    const std::size_t cap = h - 1;
    const auto part = plan::lookahead_estimate(e, start, set, cap);
    EXPECT_EQ(part.h, cap) << what;
    EXPECT_LT(part.sum, sum) << what;
    ++capped;
  }
  EXPECT_GT(unreachable, 0);
  EXPECT_GT(capped, 20);
}

// Beams ranked by the look-ahead (reach levels or samples; ranked lexicographically or by
// score - lambda x sum; at every depth or only near the end) on random worlds: every plan
// collects (the reference simulator) and is never shorter than the BFS optimum; met with
// the optimum as incumbent, none.
TEST(BeamLookahead, PlansCollectAndAreNeverBelowTheOptimum) {
  int found[4] = {}, plain_found = 0;
  for (int seed = 1; seed <= 120; ++seed) {
    const World w = seeded_world(seed, 7, 6, true);
    const Model m = seed % 4 == 0 ? small_maximal : small_discrete;
    const Engine e(w, m);
    const auto best = plan::paper_bfs(e, e.start(), Limits{});
    if (best.status != plan::Status::Found || best.plan.empty()) continue;
    for (std::size_t width : {1, 3, 20}) {
      plan::BeamOptions plain;
      plain.width = width;
      plain_found += plan::beam_collect(e, e.start(), Limits{}, plain).has_plan;
      for (int mode = 0; mode < 4; ++mode) {
        plan::BeamOptions bo;
        bo.width = width;
        bo.lookahead_pool = 2 * width + 1;
        bo.lookahead_samples = mode == 2 ? 3 : mode == 3 ? 8 : 0;
        bo.lookahead_lambda = mode == 0 || mode == 3 ? -1.0 : mode == 1 ? 1.0 : 0.1;
        bo.lookahead_levels = mode == 1 ? 2 : 0;
        bo.lookahead_missing = seed % 2 ? 0 : e.start().count() / 2;
        const std::string at = "seed " + std::to_string(seed) + " width " + std::to_string(width) + " mode " +
                               std::to_string(mode);
        const auto r = plan::beam_collect(e, e.start(), Limits{}, bo);
        if (r.has_plan) {
          ++found[mode];
          expect_valid(w, m, r, at);
          EXPECT_GE(r.plan.size(), best.plan.size()) << at;
        } else {
          EXPECT_EQ(r.status, plan::Status::LimitReached) << at;
        }
        bo.incumbent = &best.plan;
        const auto none = plan::beam_collect(e, e.start(), Limits{}, bo);
        EXPECT_FALSE(none.has_plan) << at << ": shorter than the optimum " << to_string(none.plan);
      }
    }
  }
  // A look-ahead beam can wander (its ranking does not make its sets grow; the depth limit
  // stops it), ranked by (h, sum, score) more often: found 290, 297, 298, 289 of the plain
  // beam's 298 when this test was written.
  std::printf("plans found: plain %d, look-ahead modes %d %d %d %d\n", plain_found, found[0], found[1], found[2], found[3]);
  EXPECT_GT(plain_found, 250);
  for (int mode = 0; mode < 4; ++mode) EXPECT_GE(found[mode] * 100, plain_found * 95) << "mode " << mode;
}

// Pruning by the look-ahead bound (depth + h >= the best length) is admissible: a beam wide
// enough to keep every set finds the BFS optimum with and without it; narrow pruned beams
// give valid plans shorter than the incumbent, never below the optimum, none when met with
// the optimum.
TEST(BeamLookahead, PruningKeepsTheOptimum) {
  int exhaustive = 0, pruned_found = 0;
  for (int seed = 1; seed <= 80; ++seed) {
    const World w = seeded_world(seed, 5, 5, true);
    const Model m = seed % 4 == 0 ? small_maximal : small_discrete;
    const Engine e(w, m);
    const auto best = plan::paper_bfs(e, e.start(), Limits{});
    if (best.status != plan::Status::Found || best.plan.size() < 2) continue;
    Plan longer = best.plan;
    for (int k = 0; k < 4; ++k) longer.push_back(w.directions()[static_cast<std::size_t>(k) % w.directions().size()]);
    const std::string what = "seed " + std::to_string(seed);
    for (std::size_t width : {2, 5, 100000}) {
      for (std::size_t samples : {0, 2}) {
        plan::BeamOptions bo;
        bo.width = width;
        bo.incumbent = &longer;
        bo.lookahead_pool = 2 * width;
        bo.lookahead_samples = samples;
        bo.lookahead_lambda = 0;
        bo.lookahead_prune = true;
        const std::string at = what + " width " + std::to_string(width) + " samples " + std::to_string(samples);
        const auto r = plan::beam_collect(e, e.start(), Limits{}, bo);
        if (r.has_plan) {
          ++pruned_found;
          expect_valid(w, m, r, at);
          EXPECT_LT(r.plan.size(), longer.size()) << at;
          EXPECT_GE(r.plan.size(), best.plan.size()) << at;
        }
        if (width == 100000) {
          plan::BeamOptions plain = bo;
          plain.lookahead_pool = 0;
          plain.lookahead_prune = false;
          const auto p = plan::beam_collect(e, e.start(), Limits{}, plain);
          if (p.has_plan && p.plan.size() == best.plan.size()) {  // the wide beam kept every set
            ++exhaustive;
            ASSERT_TRUE(r.has_plan) << at << ": " << r.note;
            EXPECT_EQ(r.plan.size(), best.plan.size()) << at;
          }
        }
        bo.incumbent = &best.plan;
        const auto none = plan::beam_collect(e, e.start(), Limits{}, bo);
        EXPECT_FALSE(none.has_plan) << at << ": shorter than the optimum " << to_string(none.plan);
      }
    }
  }
  EXPECT_GT(exhaustive, 40);
  EXPECT_GT(pruned_found, 100);
}

// splice_plans against brute force: every jump a[0, i) + b[j, end) simulated to the end.
TEST(SplicePlans, NeverLongerThanTheBestJumpAndAlwaysCollects) {
  for (int seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    test::RandomWorldOptions o;
    o.max_width = 7;
    o.max_height = 7;
    o.connected = true;
    const World w = test::random_world(rng, o);
    const Model m = seed % 2 ? small_discrete : small_maximal;
    const Engine e(w, m);
    const std::string what = "seed " + std::to_string(seed);
    // Two collecting plans: a random prefix followed by the greedy plan from there.
    std::vector<Plan> plans;
    for (int k = 0; k < 2; ++k) {
      const Plan prefix = test::random_plan(rng, w, 3 + static_cast<std::size_t>(rng() % 8));
      Bitset c = e.start();
      e.apply(c, prefix);
      plan::BeamOptions bo;
      bo.width = 4;
      const auto r = plan::beam_collect(e, c, Limits{}, bo);
      if (!r.has_plan) break;
      Plan p = prefix;
      p.insert(p.end(), r.plan.begin(), r.plan.end());
      plans.push_back(p);
    }
    if (plans.size() < 2) continue;
    const auto collects = [&](const Plan& p) {
      Bitset c = e.start();
      e.apply(c, p);
      return c.count() == 1;
    };
    for (int pair = 0; pair < 3; ++pair) {
      const Plan& a = plans[pair == 1 ? 1 : 0];
      const Plan& b = plans[pair == 0 ? 1 : pair == 1 ? 0 : 0];  // pair 2: a plan with itself
      std::size_t brute = std::min(a.size(), b.size());
      for (std::size_t i = 0; i <= a.size(); ++i)
        for (std::size_t j = 0; j <= b.size(); ++j) {
          Plan p(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(i));
          p.insert(p.end(), b.begin() + static_cast<std::ptrdiff_t>(j), b.end());
          // Only the jumps the splice can prove: the configuration inside b's preimage.
          Bitset c = e.start();
          e.apply(c, Plan(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(i)));
          Bitset end_b = e.start();
          e.apply(end_b, b);
          bool inside = true;
          c.for_each([&](std::size_t q) {
            Bitset one(c.size());
            one.set(q);
            e.apply(one, Plan(b.begin() + static_cast<std::ptrdiff_t>(j), b.end()));
            inside = inside && one == end_b;
          });
          // With itself the greedy walk's deletions need not include the best single one.
          if (inside && pair != 2) brute = std::min(brute, p.size());
        }
      const auto s = plan::splice_plans(e, e.start(), a, b, Limits{});
      EXPECT_TRUE(collects(s)) << what << " pair " << pair;
      EXPECT_LE(s.size(), brute) << what << " pair " << pair;
      Goal goal;
      EXPECT_TRUE(checkers::validate(w, m, s, goal).ok) << what;
    }
  }
}

// Every world of ../shared/worlds with at most `max_cells` free cells (largest component):
// the thorough plan is valid and never longer than the fast heuristic's.
void check_shared_worlds(std::int32_t max_cells, double budget) {
  const auto root = test::shared_path("worlds");
  if (!root) GTEST_SKIP() << "../shared/worlds not found";
  int checked = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(*root)) {
    if (entry.path().extension() != ".map") continue;
    io::ReadOptions ro;
    ro.largest_component = true;
    const World w = io::read_world(entry.path().string(), ro);
    if (w.free_count() > max_cells) continue;
    const Engine e(w, small_discrete);
    const std::string what = entry.path().filename().string();
    const auto g = greedy(e, Limits{});
    plan::ThoroughOptions to;
    to.budget_seconds = budget;
    const auto r = plan::thorough_collect(e, e.start(), Limits{}, to);
    expect_valid(w, small_discrete, r, what);
    if (g.has_plan) {
      EXPECT_LE(r.plan.size(), g.plan.size()) << what;
    }
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

#ifdef TILT_ANYTIME_LONG
TEST(ThoroughSharedWorlds, NeverLongerThanGreedyOnEveryWorld) { check_shared_worlds(1 << 30, 5.0); }
#else
TEST(ThoroughSharedWorlds, NeverLongerThanGreedyOnSmallWorlds) { check_shared_worlds(1000, 0.3); }
#endif

}  // namespace
}  // namespace tilt
