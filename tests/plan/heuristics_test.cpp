// Heuristic planners (CollectAB, greedy pair merging, backward beam, post-optimisation,
// Theorem 4 sticky delivery) on seeded random worlds. The backbone is: every plan a
// heuristic returns is replayed by the independent validator (checkers::validate) and must
// collect; a heuristic plan is never shorter than the optimum of paper_bfs; claims of
// infeasibility agree with the exact BFS; and the paper's bounds hold on every run
// (CollectAB <= n^3 commands per pair, Theorem 3 <= m n^3, Theorem 4 <= m D).
#include <gtest/gtest.h>

#include <atomic>

#include <random>
#include <string>

#include "checkers/plan_validator.hpp"
#include "checkers/reference_simulator.hpp"
#include "support/test_support.hpp"
#include "tilt/analysis/pair_graph.hpp"
#include "tilt/core/components.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/generate/families.hpp"
#include "tilt/plan/anytime.hpp"
#include "tilt/plan/beam.hpp"
#include "tilt/plan/bfs.hpp"
#include "tilt/plan/collect_ab.hpp"
#include "tilt/plan/free_space.hpp"
#include "tilt/plan/greedy.hpp"
#include "tilt/plan/plan_shortening.hpp"
#include "tilt/plan/sticky_target.hpp"

namespace tilt {
namespace {

constexpr Model small_discrete{MoveKind::Discrete, ParticleSize::Small, false};
constexpr Model small_maximal{MoveKind::Maximal, ParticleSize::Small, false};

void expect_collects(const World& w, const Model& m, const Plan& plan, const std::string& what) {
  const auto v = checkers::validate(w, m, plan, Goal{});
  EXPECT_TRUE(v.ok) << what << ": plan " << to_string(plan) << " does not collect: " << v.reason;
}

// The optimum by the paper's BFS (tiny worlds only), or nothing when not collectable.
std::optional<std::size_t> optimum(const Engine& e) {
  const auto r = plan::paper_bfs(e, e.start(), Limits{});
  if (r.status == plan::Status::Infeasible) return std::nullopt;
  EXPECT_EQ(r.status, plan::Status::Found);
  return r.plan.size();
}

TEST(CollectAb, AllStrategiesCollectAndKeepTheoremBounds) {
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.max_width = 7;
    o.max_height = 7;
    o.particle_density = seed % 3 == 0 ? 0.4 : 1.0;
    o.connected = seed % 4 != 0;  // some worlds have several components
    const World w = test::random_world(rng, o);
    const Engine e(w, small_discrete);
    const auto n = static_cast<std::uint64_t>(w.width()) * static_cast<std::uint64_t>(w.height());
    const bool one = in_one_component(w, free_components(w), e.start());
    for (auto s : plan::all_pair_strategies) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " strategy " + std::string(plan::to_string(s)));
      const auto r = plan::collect_ab(e, e.start(), s, seed, Limits{});
      if (!one) {
        EXPECT_EQ(r.status, plan::Status::Infeasible);
        continue;
      }
      // Discrete moves in one component: CollectAB always succeeds (Theorem 1).
      ASSERT_EQ(r.status, plan::Status::Found) << r.note;
      expect_collects(w, small_discrete, r.plan, "collect_ab");
      std::uint64_t total = 0;
      for (const auto& p : r.pairs) {
        EXPECT_LE(p.commands, n * n * n) << "Theorem 1 bound";
        EXPECT_LT(p.occupied_after, p.occupied_before);
        total += p.commands;
      }
      EXPECT_EQ(total, r.plan.size());
      EXPECT_LE(total, static_cast<std::uint64_t>(e.start().count()) * n * n * n) << "Theorem 3 bound";
      EXPECT_LE(r.pairs.size() + 1, e.start().count()) << "each CollectAB call removes a cell";
    }
  }
}

TEST(CollectAb, TwoParticlesNeverExceedNCubed) {
  // Theorem 1 directly: two particles anywhere in a connected world.
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.max_width = 9;
    o.max_height = 9;
    o.connected = true;
    World w = test::random_world(rng, o);
    if (w.free_count() < 2) continue;
    const auto& f = w.free_cells();
    const auto a = f[rng() % f.size()];
    auto b = f[rng() % f.size()];
    if (a == b) b = f[(std::find(f.begin(), f.end(), a) - f.begin() + 1) % static_cast<std::ptrdiff_t>(f.size())];
    w.set_particles({std::min(a, b), std::max(a, b)});
    const Engine e(w, small_discrete);
    const auto n = static_cast<std::uint64_t>(w.width()) * static_cast<std::uint64_t>(w.height());
    for (auto s : {plan::PairStrategy::ConnectToFirst, plan::PairStrategy::Random}) {
      const auto r = plan::collect_ab(e, e.start(), s, seed, Limits{});
      ASSERT_EQ(r.status, plan::Status::Found);
      ASSERT_EQ(r.pairs.size(), 1u);
      EXPECT_LE(r.pairs[0].commands, n * n * n);
      EXPECT_GE(r.pairs[0].commands, r.pairs[0].distance) << "a must at least walk to b";
      expect_collects(w, small_discrete, r.plan, "collect_ab pair");
    }
  }
}

TEST(CollectAb, MaximalMovesNeverReturnABadPlan) {
  for (std::uint64_t seed = 1; seed <= 80; ++seed) {
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.max_width = 6;
    o.max_height = 6;
    o.connected = true;
    const World w = test::random_world(rng, o);
    const Engine e(w, small_maximal);
    for (auto s : plan::all_pair_strategies) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " strategy " + std::string(plan::to_string(s)));
      const auto r = plan::collect_ab(e, e.start(), s, seed, Limits{});
      EXPECT_NE(r.status, plan::Status::Infeasible) << "one component: CollectAB proves nothing under maximal moves";
      if (r.has_plan) expect_collects(w, small_maximal, r.plan, "collect_ab maximal");
    }
  }
}

TEST(CollectAb, StrategyNamesRoundTrip) {
  for (auto s : plan::all_pair_strategies) EXPECT_EQ(plan::parse_pair_strategy(plan::to_string(s)), s);
  EXPECT_EQ(plan::parse_pair_strategy("connect-to-first"), plan::PairStrategy::ConnectToFirst);
  EXPECT_FALSE(plan::parse_pair_strategy("nearest"));
}

TEST(CollectAb, ConnectToFirstPicksTheFirstTwoRowMajorCells) {
  // Three particles in a corridor; the first two in row-major order are merged first.
  std::vector<CellKind> k(7, CellKind::Free);
  World w(7, 1, 1, k, {0, 3, 6});
  const Engine e(w, small_discrete);
  const auto r = plan::collect_ab(e, e.start(), plan::PairStrategy::ConnectToFirst, 1, Limits{});
  ASSERT_EQ(r.status, plan::Status::Found);
  ASSERT_FALSE(r.pairs.empty());
  EXPECT_EQ(r.pairs[0].a, 0);
  EXPECT_EQ(r.pairs[0].b, 3);
  const auto f = plan::collect_ab(e, e.start(), plan::PairStrategy::FirstToLast, 1, Limits{});
  ASSERT_FALSE(f.pairs.empty());
  EXPECT_EQ(f.pairs[0].a, 0);
  EXPECT_EQ(f.pairs[0].b, 6);
  const auto c = plan::collect_ab(e, e.start(), plan::PairStrategy::Closest, 1, Limits{});
  ASSERT_FALSE(c.pairs.empty());
  EXPECT_EQ(c.pairs[0].distance, 3u);
  const auto far = plan::collect_ab(e, e.start(), plan::PairStrategy::Furthest, 1, Limits{});
  ASSERT_FALSE(far.pairs.empty());
  EXPECT_EQ(far.pairs[0].distance, 6u);
}

// Greedy pair merging and the backward beam against the exact BFS on tiny worlds.
void check_heuristics_against_bfs(const Model& model, std::uint64_t seeds) {
  std::size_t nontrivial = 0, beam_plans = 0;  // the test must not be vacuous
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed) + " model " + std::string(to_string(model.move)));
    std::mt19937_64 rng(seed * 7919);
    test::RandomWorldOptions o;
    o.max_width = 5;
    o.max_height = 5;
    o.particle_density = seed % 2 ? 1.0 : 0.5;
    o.connected = seed % 5 != 0;
    const World w = test::random_world(rng, o);
    const Engine e(w, model);
    const auto best = optimum(e);
    if (best && *best >= 2) ++nontrivial;
    const auto pg = analysis::build_pair_graph(w, model.move, Limits{});
    ASSERT_TRUE(pg);
    for (auto rule : {plan::GreedyRule::Eppstein, plan::GreedyRule::Rate}) {
      const auto r = plan::greedy_collect(e, e.start(), *pg, Limits{}, plan::GreedyOptions{rule, 8, true});
      if (r.status == plan::Status::Infeasible) {
        EXPECT_FALSE(best) << "greedy claimed infeasible but BFS collects in " << *best;
      }
      if (r.has_plan) {
        expect_collects(w, model, r.plan, "greedy");
        ASSERT_TRUE(best);
        EXPECT_GE(r.plan.size(), *best);
        EXPECT_LE(r.lower_bound, *best) << "lower bound above the optimum";
      } else if (model.move == MoveKind::Discrete && best) {
        ADD_FAILURE() << "greedy found nothing for a collectable discrete world: " << r.note;
      }
    }
    for (std::size_t width : {1u, 4u, 64u}) {
      plan::BeamOptions bo;
      bo.width = width;
      const auto r = plan::beam_collect(e, e.start(), Limits{}, bo);
      EXPECT_NE(r.status, plan::Status::Infeasible);
      if (r.has_plan) {
        ++beam_plans;
        expect_collects(w, model, r.plan, "beam");
        ASSERT_TRUE(best) << "beam collected a world BFS calls not collectable";
        EXPECT_GE(r.plan.size(), *best);
        const auto s = plan::shorten_plan(e, e.start(), r.plan, Limits{});
        expect_collects(w, model, s, "shortened beam");
        EXPECT_LE(s.size(), r.plan.size());
        EXPECT_GE(s.size(), *best);
      }
    }
  }
  EXPECT_GT(nontrivial, seeds / 4);
  EXPECT_GT(beam_plans, seeds);
}

TEST(Heuristics, DiscreteAgreeWithBfs) { check_heuristics_against_bfs(small_discrete, 150); }
TEST(Heuristics, MaximalAgreeWithBfs) { check_heuristics_against_bfs(small_maximal, 150); }

TEST(Heuristics, BeamCollectsOnARequestedCell) {
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.connected = true;
    const World w = test::random_world(rng, o);
    const Engine e(w, small_discrete);
    const auto cell = w.free_cells()[rng() % w.free_cells().size()];
    plan::BeamOptions bo;
    bo.width = 64;
    bo.cell = cell;
    const auto r = plan::beam_collect(e, e.start(), Limits{}, bo);
    if (!r.has_plan) continue;  // a heuristic may miss; it must never lie
    ++found;
    Goal g;
    g.cell = cell;
    EXPECT_TRUE(checkers::validate(w, small_discrete, r.plan, g).ok) << to_string(r.plan);
  }
  EXPECT_GT(found, 30);
}

TEST(Heuristics, LimitsStopWithoutAPlan) {
  std::mt19937_64 rng(3);
  test::RandomWorldOptions o;
  o.max_width = 12;
  o.max_height = 12;
  o.obstacle_density = 0.2;
  o.connected = true;
  const World w = test::random_world(rng, o);
  const Engine e(w, small_discrete);
  Limits l;
  l.max_horizon = 1;
  const auto r = plan::collect_ab(e, e.start(), plan::PairStrategy::FirstToLast, 1, l);
  if (e.start().count() > 2) {
    EXPECT_EQ(r.status, plan::Status::LimitReached);
    EXPECT_FALSE(r.has_plan);
  }
  plan::BeamOptions bo;
  bo.width = 4;
  const auto b = plan::beam_collect(e, e.start(), l, bo);
  if (!b.has_plan) {
    EXPECT_EQ(b.status, plan::Status::LimitReached);
  }
  Limits nodes;
  nodes.max_nodes = 1;
  const auto c = plan::beam_collect(e, e.start(), nodes, bo);
  if (!c.has_plan) {
    EXPECT_EQ(c.status, plan::Status::LimitReached);
  }
}

TEST(Heuristics, ThreeDimensionalWorlds) {
  // 3D: six commands; CollectAB, the backward beam and shortening must all stay valid.
  std::size_t plans = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.max_width = 4;
    o.max_height = 4;
    o.max_layers = 3;
    o.connected = true;
    const World w = test::random_world(rng, o);
    const Engine e(w, small_discrete);
    const auto best = optimum(e);
    const auto ab = plan::collect_ab(e, e.start(), plan::PairStrategy::Closest, seed, Limits{});
    ASSERT_EQ(ab.status, plan::Status::Found) << ab.note;
    expect_collects(w, small_discrete, ab.plan, "collect_ab 3D");
    plan::BeamOptions bo;
    bo.width = 16;
    const auto r = plan::beam_collect_shortened(e, e.start(), Limits{}, bo);
    if (r.has_plan) {
      ++plans;
      expect_collects(w, small_discrete, r.plan, "beam 3D");
      ASSERT_TRUE(best);
      EXPECT_GE(r.plan.size(), *best);
    }
  }
  EXPECT_GT(plans, 25u);
}

// Grids several words wide: the beam computes each preimage only on the words its set
// spans (plus the shift; AVX-512 kernels where the CPU has them), the post-optimisation
// steps sparse configurations as sorted lists (rows in place, columns by a merge). A wrong
// span, shift edge or list step shows as a backward plan that does not collect forwards
// (beam_collect throws) or a shortened plan the independent validator rejects.
TEST(BeamSpans, WideGridsCollectUnderBothMoveKinds) {
  std::size_t plans = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const int size = 66 + static_cast<int>(seed % 4) * 22;  // 66 .. 132 cells a side: 2 to 3 words a row
    const World w = seed % 3 == 0 ? generate::vascular(size, seed)
                    : seed % 3 == 1 ? generate::square(size, seed, 0.25)
                                    : generate::maze(size / 4, seed, 0.3);
    for (const Model& model : {small_discrete, small_maximal}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " " + std::string(to_string(model.move)) + " " +
                   std::to_string(w.width()) + "x" + std::to_string(w.height()));
      const Engine e(w, model);
      // Every cell full, and a sparse start (every 7th free cell) on a given cell's side of the grid.
      Bitset sparse(static_cast<std::size_t>(w.grid_size()));
      for (std::size_t i = 0; i < w.free_cells().size(); i += 7) sparse.set(static_cast<std::size_t>(w.free_cells()[i]));
      for (const Bitset& start : {e.start(), sparse}) {
        for (std::size_t width : {1u, 12u, 200u}) {
          if (model.maximal() && width > 12) continue;  // a maximal preimage costs its cells, not words
          plan::BeamOptions bo;
          bo.width = width;
          bo.max_depth = 3000;  // a beam that wanders (maximal moves, width 1) gives up in time
          const auto r = plan::beam_collect(e, start, Limits{}, bo);
          if (!r.has_plan) continue;  // maximal moves may die out; never a wrong plan
          ++plans;
          World shown = w;
          std::vector<std::int32_t> cells;
          start.for_each([&](std::size_t i) { cells.push_back(static_cast<std::int32_t>(i)); });
          shown.set_particles(cells);
          expect_collects(shown, model, r.plan, "beam width " + std::to_string(width));
          plan::ShortenOptions so;
          so.max_trial_work = std::size_t{1} << 12;
          const auto s = plan::shorten_plan(e, start, r.plan, Limits{}, so);
          EXPECT_LE(s.size(), r.plan.size());
          expect_collects(shown, model, s, "shortened beam width " + std::to_string(width));
        }
      }
    }
  }
  EXPECT_GT(plans, 25u);
}

// A beam that stalls (no kept set scores higher for stall_depths depths) stops with the
// word of its best set; the fast heuristic applies that word forwards and starts a new beam
// (beam_collect_shortened, restarts; with few cells left under discrete moves the scale
// planner's steps finish instead). Width 1 on tiny worlds stalls often. Checked against
// the independent reference simulator and the BFS optimum: the word gathers the cells the
// set covers (at most start - covered + 1 cells remain), every plan of the restarted
// heuristic collects and is never shorter than the optimum, and one without a plan says it
// died out.
TEST(BeamStall, BestWordGathersItsCellsAndRestartsCollect) {
  std::size_t stalls = 0, restarted_plans = 0, scale_finished = 0, no_plan = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const Model& model = seed % 3 == 0 ? small_maximal : small_discrete;
    SCOPED_TRACE("seed " + std::to_string(seed) + " model " + std::string(to_string(model.move)));
    std::mt19937_64 rng(seed * 104729);
    test::RandomWorldOptions o;
    o.max_width = 6;
    o.max_height = 6;
    o.connected = true;
    o.particle_density = seed % 2 ? 1.0 : 0.6;
    const World w = test::random_world(rng, o);
    const Engine e(w, model);
    const auto best = optimum(e);
    plan::BeamOptions bo;
    bo.width = 1;
    bo.stall_depths = 1;
    plan::BeamPartial part;
    bo.partial = &part;
    const auto r = plan::beam_collect(e, e.start(), Limits{}, bo);
    if (!r.has_plan && r.stop_reason == StopReason::DiedOut && part.covered > 0) {
      if (r.note.find("stalled") != std::string::npos) ++stalls;
      checkers::ReferenceSimulator sim(w, model);
      sim.apply(part.word);
      EXPECT_LE(sim.occupied_cells().size() + part.covered, e.start().count() + 1)
          << "the best set's word " << to_string(part.word) << " does not gather the " << part.covered << " cells";
    }
    plan::BeamOptions fo;
    fo.width = 1;
    fo.fast = true;
    fo.stall_depths = 1;
    const auto f = plan::beam_collect_shortened(e, e.start(), Limits{}, fo);
    EXPECT_NE(f.status, plan::Status::Infeasible);
    if (f.has_plan) {
      expect_collects(w, model, f.plan, "restarted beam");
      ASSERT_TRUE(best);
      EXPECT_GE(f.plan.size(), *best);
      if (f.note.find("round 2") != std::string::npos) ++restarted_plans;
      if (f.note.find("scale planner's steps") != std::string::npos) ++scale_finished;
    } else {
      // Without a plan only when a round gathered fewer than two cells (the front door then
      // falls back to pair merging or the scale planner).
      EXPECT_EQ(f.stop_reason, StopReason::DiedOut) << f.note;
      ++no_plan;
    }
  }
  EXPECT_GT(stalls, 10u);
  EXPECT_GT(restarted_plans, 5u);
  EXPECT_GT(scale_finished, 2u);                   // few cells left (discrete moves)
  EXPECT_GT(restarted_plans, scale_finished);      // a new beam (maximal moves)
  EXPECT_LT(no_plan, 30u);
}

TEST(PlanShortening, RandomCollectingPlansStayCollecting) {
  // A collecting plan with random junk inserted: shortening never breaks it.
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.connected = true;
    const World w = test::random_world(rng, o);
    const Model model = seed % 2 ? small_discrete : Model{MoveKind::Discrete, ParticleSize::Large, false};
    const Engine e(w, model);
    Plan base;
    if (!model.large()) {
      base = plan::collect_ab(e, e.start(), plan::PairStrategy::Random, seed, Limits{}).plan;
    } else {
      base = test::random_plan(rng, w, 12);
    }
    Plan noisy;
    for (auto d : base) {
      if (rng() % 3 == 0) {
        const auto junk = test::random_plan(rng, w, 1 + rng() % 3);
        noisy.insert(noisy.end(), junk.begin(), junk.end());
      }
      noisy.push_back(d);
    }
    Bitset end = e.start();
    e.apply(end, noisy);
    const bool collects = e.collected(end);
    const auto s = plan::shorten_plan(e, e.start(), noisy, Limits{});
    EXPECT_LE(s.size(), noisy.size());
    // Freeing the configurations behind the trial position (a budget of 0 bytes: always)
    // proves the same deletions.
    plan::ShortenOptions lean;
    lean.max_prefix_bytes = 0;
    EXPECT_EQ(plan::shorten_plan(e, e.start(), noisy, Limits{}, lean), s);
    if (collects) {
      Goal g;
      EXPECT_TRUE(checkers::validate(w, model, s, g).ok) << to_string(noisy) << " -> " << to_string(s);
    } else {
      EXPECT_EQ(s, noisy) << "a non-collecting plan is returned unchanged";
    }
  }
}

// Generous bound on how far past --max-seconds a limited run may return in the default
// suite (the measured overrun is milliseconds; docs/benchmarks.md "Time limits"). This only
// catches a run that ignores its limit, not a slow machine.
constexpr double generous_overrun_seconds = 20;

TEST(BeamLimits, TightTimeLimitOnABigWorldReturnsAndSaysLimit) {
  // 256 x 256 grid, ~50,000 free cells: the width-3000 beam needs minutes; 0.5 s must stop
  // it. Either the width-12 beam run first finished (plan, verified) or nothing did.
  const World w = generate::square(256, 7, 0.2);
  ASSERT_GT(w.free_count(), 40000);
  const Engine e(w, small_discrete);
  Limits l;
  l.max_seconds = 0.5;
  plan::BeamOptions bo;
  bo.width = plan::thorough_beam_width;
  const Deadline clock(0);
  const auto r = plan::beam_collect_shortened(e, e.start(), l, bo);
  const double took = clock.elapsed();
  EXPECT_EQ(r.status, plan::Status::LimitReached) << r.note;
  EXPECT_NE(r.note.find("limit reached"), std::string::npos) << r.note;
  EXPECT_FALSE(r.optimal);
  EXPECT_LT(took, l.max_seconds + generous_overrun_seconds) << r.note;
  if (r.has_plan) expect_collects(w, small_discrete, r.plan, "limited beam");

  // The beam alone, stopped mid-depth: no plan, the note names the depth.
  const auto b = plan::beam_collect(e, e.start(), l, bo);
  EXPECT_EQ(b.status, plan::Status::LimitReached);
  EXPECT_FALSE(b.has_plan);
  EXPECT_NE(b.note.find("time limit reached at depth"), std::string::npos) << b.note;
}

TEST(BeamLimits, LimitDuringPostOptimisationKeepsTheBeamPlan) {
  // A long collecting plan on a 48 x 48 world; post-optimisation stopped at several points
  // (before, inside and after the prefix rebuild, inside the passes) always returns a
  // collecting plan no longer than the input.
  const World w = generate::square(48, 3, 0.15);
  const Engine e(w, small_discrete);
  plan::BeamOptions bo;
  bo.width = 4;
  const auto base = plan::beam_collect(e, e.start(), Limits{}, bo);
  ASSERT_TRUE(base.has_plan) << base.note;
  std::mt19937_64 rng(11);
  Plan noisy = test::random_plan(rng, w, 300);
  noisy.insert(noisy.end(), base.plan.begin(), base.plan.end());  // junk, then a plan that collects anything
  bool some_stopped = false, some_finished = false;
  for (double seconds : {1e-6, 1e-4, 1e-3, 1e-2, 0.05, 0.0}) {
    SCOPED_TRACE("max_seconds " + std::to_string(seconds));
    Limits l;
    l.max_seconds = seconds;
    plan::ShortenReport report;
    const auto s = plan::shorten_plan(e, e.start(), noisy, l, {}, &report);
    EXPECT_LE(s.size(), noisy.size());
    expect_collects(w, small_discrete, s, "interrupted shortening");
    (report.stopped_by_limit ? some_stopped : some_finished) = true;
    if (seconds == 0.0) {
      EXPECT_FALSE(report.stopped_by_limit);
    }
    EXPECT_EQ(report.deleted, noisy.size() - s.size());
  }
  EXPECT_TRUE(some_stopped);
  EXPECT_TRUE(some_finished);
}

TEST(BeamLimits, ProgressReportsDepthWidthAndCover) {
  const World w = generate::square(40, 5, 0.2);
  const Engine e(w, small_discrete);
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  std::string text;
  {
    Progress progress("beam", Progress::Mode::Always, out, 0.0);
    plan::BeamOptions bo;
    bo.width = 50;
    bo.progress = &progress;
    const auto r = plan::beam_collect_shortened(e, e.start(), Limits{}, bo);
    ASSERT_TRUE(r.has_plan) << r.note;
    expect_collects(w, small_discrete, r.plan, "beam with progress");
    EXPECT_GT(progress.state().depth, 0u);
  }
  std::rewind(out);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, out)) > 0;) text.append(buf, n);
  std::fclose(out);
  EXPECT_NE(text.find("[beam] width 50, best set covers "), std::string::npos) << text.substr(0, 300);
  EXPECT_NE(text.find("post-optimising: pass 1"), std::string::npos) << text.substr(0, 300);
}

TEST(PlanResultConclude, KeepsOnlyPlansThatStand) {
  plan::PlanResult r;
  r.plan = {Direction::Up};
  r.has_plan = true;
  r.note = "width lowered";
  const auto a = plan::finished(r, plan::Status::LimitReached, "time limit reached", 1.5);
  EXPECT_TRUE(a.has_plan);
  EXPECT_EQ(a.plan.size(), 1u);
  EXPECT_EQ(a.note, "width lowered; time limit reached");
  EXPECT_EQ(a.seconds, 1.5);
  plan::PlanResult b;
  b.plan = {Direction::Up, Direction::Left};  // a partial plan that does not collect
  const auto c = plan::finished(b, plan::Status::LimitReached, "node limit reached", 0);
  EXPECT_FALSE(c.has_plan);
  EXPECT_TRUE(c.plan.empty());
  plan::PlanResult d;
  d.plan = {Direction::Up};
  d.has_plan = true;
  const auto f = plan::finished(d, plan::Status::Infeasible, "", 0);
  EXPECT_FALSE(f.has_plan);
  EXPECT_TRUE(f.plan.empty());
  EXPECT_TRUE(f.note.empty());
}

TEST(Sticky, TheoremFourDeliversWithinMTimesD) {
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    test::RandomWorldOptions o;
    o.max_width = 8;
    o.max_height = 8;
    o.particle_density = 0.5;
    o.target_density = 0.08;
    o.connected = seed % 3 != 0;
    const World w = test::random_world(rng, o);
    const Model model{MoveKind::Discrete, ParticleSize::Large, true};
    const Engine e(w, model);
    plan::StickyBound bound;
    const auto r = plan::collect_sticky(e, e.start(), Limits{}, bound);
    if (!e.sticky()) {  // no targets in this world
      EXPECT_EQ(r.status, plan::Status::LimitReached);
      continue;
    }
    // Oracle for infeasibility: some particle has no path to any target cell.
    const auto dist = plan::free_space_distances(w, w.targets());
    bool stranded = false;
    e.start().for_each([&](std::size_t i) { stranded |= dist[i] < 0; });
    if (stranded) {
      EXPECT_EQ(r.status, plan::Status::Infeasible);
      continue;
    }
    ASSERT_EQ(r.status, plan::Status::Found) << r.note;
    ++found;
    EXPECT_LE(r.plan.size(), bound.particles * bound.distance);
    EXPECT_EQ(bound.commands, r.plan.size());
    EXPECT_GE(r.plan.size(), r.lower_bound);
    expect_collects(w, model, r.plan, "sticky");
  }
  EXPECT_GT(found, 50);
}

TEST(Sticky, RejectsOtherModels) {
  std::mt19937_64 rng(1);
  test::RandomWorldOptions o;
  o.target_density = 0.2;
  const World w = test::random_world(rng, o);
  const Engine e(w, small_discrete);
  EXPECT_EQ(plan::collect_sticky(e, e.start(), Limits{}).status, plan::Status::LimitReached);
  const Engine m(w, Model{MoveKind::Maximal, ParticleSize::Large, true});
  EXPECT_EQ(plan::collect_sticky(m, m.start(), Limits{}).status, plan::Status::LimitReached);
}

}  // namespace

// Greedy and the thorough planner say why they stopped (plan::collect no longer infers it).
TEST(Heuristics, SearchesSayWhyTheyStopped) {
  const World w = generate::filled_square(9);
  const Engine e(w, small_discrete);
  const auto pg = analysis::build_pair_graph(w, MoveKind::Discrete, Limits{});
  ASSERT_TRUE(pg);
  Limits nodes;
  nodes.max_nodes = 1;
  const auto n = plan::greedy_collect(e, e.start(), *pg, nodes, plan::GreedyOptions{});
  EXPECT_EQ(n.status, plan::Status::LimitReached);
  EXPECT_EQ(n.stop_reason, StopReason::Nodes);
  Limits horizon;
  horizon.max_horizon = 1;
  EXPECT_EQ(plan::greedy_collect(e, e.start(), *pg, horizon, plan::GreedyOptions{}).stop_reason, StopReason::Horizon);
  const std::atomic<bool> stop{true};
  const Budget b(Limits{}, &stop);
  const Budget::Scope scope(b);
  EXPECT_EQ(plan::greedy_collect(e, e.start(), *pg, Limits{}, plan::GreedyOptions{}).stop_reason, StopReason::Stopped);
  plan::ThoroughOptions to;
  to.stop = &stop;
  const auto t = plan::thorough_collect(e, e.start(), Limits{}, to);
  if (!t.has_plan) EXPECT_EQ(t.stop_reason, StopReason::Stopped);
}

}  // namespace tilt
