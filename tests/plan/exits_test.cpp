// Exits and sensitive cells (SPEC.md "Exits, sensitive cells, losses"): on tiny seeded
// random worlds, `analyze` (analysis::decide) and the exact `collect` (plan::collect) agree
// with a brute-force breadth-first search written here over the reference simulator's
// particle states (each initial particle's cell, delivered and lost flags): the verdict
// and the optimum, in all four models, with loss allowances none, one and all, and with
// sensitive cells avoided or ignored. Every plan is replayed by the validator.
#include <gtest/gtest.h>

#include <deque>
#include <random>
#include <unordered_set>

#include "checkers/plan_validator.hpp"
#include "checkers/reference_simulator.hpp"
#include "support/test_support.hpp"
#include "tilt/analysis/constrained_search.hpp"
#include "tilt/analysis/decide.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/collect.hpp"
#include "tilt/plan/repair.hpp"

namespace tilt {
namespace {

std::string key_of(const checkers::ReferenceSimulator& s) {
  std::string k;
  for (const auto& p : s.particles()) {
    k += std::to_string(p.cell.x) + "," + std::to_string(p.cell.y) + "," + std::to_string(p.cell.z);
    k += p.lost ? "L" : p.delivered ? "D" : ";";
  }
  return k;
}

// The brute force's own reading of the goal: collected, at most k lost (k_all: all but one
// of the initial particles), and no particle resting on a sensitive cell after a command.
struct Brute {
  enum { Found, None, TooBig } status = TooBig;
  std::size_t length = 0;
};

Brute brute_force(const World& w, const Model& m, std::size_t k, bool all, bool ignore, std::size_t max_states) {
  const std::size_t n = w.particles().size();
  const std::size_t allowed = all ? n - 1 : std::min(k, n - 1);
  auto ok_state = [&](const checkers::ReferenceSimulator& s, bool after_command) {
    if (s.lost() > allowed) return false;
    if (after_command && !ignore)
      for (const auto& c : s.occupied_cells())
        if (w.kind(w.index(c)) == CellKind::Sensitive) return false;
    return true;
  };
  checkers::ReferenceSimulator start(w, m);
  Brute b;
  if (!ok_state(start, false)) {
    b.status = Brute::None;
    return b;
  }
  std::unordered_set<std::string> seen{key_of(start)};
  std::deque<std::pair<checkers::ReferenceSimulator, std::size_t>> queue{{start, 0}};
  while (!queue.empty()) {
    auto [s, depth] = queue.front();
    queue.pop_front();
    if (s.collected()) {
      b.status = Brute::Found;
      b.length = depth;
      return b;
    }
    for (auto d : w.directions()) {
      auto t = s;
      t.apply(d);
      if (!ok_state(t, true)) continue;
      if (!seen.insert(key_of(t)).second) continue;
      if (seen.size() > max_states) return b;
      queue.emplace_back(std::move(t), depth + 1);
    }
  }
  b.status = Brute::None;
  return b;
}

struct Tally {
  int compared = 0, found = 0, none = 0, skipped = 0, with_sensitive = 0, with_exits = 0;
};

void compare(std::uint64_t seed, int worlds, double sensitive, Tally& t) {
  std::mt19937_64 rng(seed);
  test::RandomWorldOptions o;
  o.max_width = 5;
  o.max_height = 4;
  o.connected = true;
  o.exit_density = 0.12;
  o.sensitive_density = sensitive;
  for (int i = 0; i < worlds; ++i) {
    o.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.4)(rng);
    o.particle_density = std::uniform_real_distribution<double>(0.2, 0.6)(rng);
    o.target_density = i % 3 == 0 ? 0.15 : 0.0;
    const World w = test::random_world(rng, o);
    if (w.exits().empty() && w.sensitive_cells().empty()) continue;
    const int variant = i % 4;  // loss allowance 0, 1, all; sensitive cells ignored in the last
    const bool all = variant == 2, ignore = variant == 3;
    const std::size_t k = variant == 1 ? 1 : 0;
    if (k && w.exits().empty()) continue;  // --allow-loss needs exits
    Goal goal;
    goal.allow_loss = w.exits().empty() ? 0 : all ? any_loss : k;  // --allow-loss needs exits
    goal.ignore_sensitive = ignore;
    if (!w.sensitive_cells().empty()) ++t.with_sensitive;
    if (!w.exits().empty()) ++t.with_exits;
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal})
      for (auto size : {ParticleSize::Small, ParticleSize::Large}) {
        const Model m{move, size, true};
        const std::string where = "seed " + std::to_string(seed) + " world " + std::to_string(i) + " model " +
                                  std::string(to_string(move)) + "+" + std::string(to_string(size)) + " variant " +
                                  std::to_string(variant);
        const Brute b = brute_force(w, m, k, all, ignore, 50'000);
        if (b.status == Brute::TooBig) {
          ++t.skipped;
          continue;
        }
        Limits limits;
        limits.max_nodes = 2'000'000;
        const auto d = analysis::decide(w, m, Budget(limits), goal);
        plan::CollectRequest q;
        q.algorithm = plan::Algorithm::Exact;
        q.progress = false;
        q.allow_loss = goal.allow_loss;
        q.ignore_sensitive = ignore;
        const auto r = plan::collect(w, m, q, Budget(limits));
        ++t.compared;
        if (b.status == Brute::Found) {
          ++t.found;
          ASSERT_EQ(d.analysis.verdict, analysis::Verdict::Collectable) << where << " " << d.analysis.explanation;
          ASSERT_EQ(r.status, plan::Status::Found) << where;
          ASSERT_EQ(r.plan.size(), b.length) << where;
          ASSERT_TRUE(r.optimal) << where;
          // Under the constraints the analysis plans by the search, so its plan is shortest
          // too (without them a theorem may decide with no plan).
          if (analysis::constrained(w, goal)) {
            ASSERT_TRUE(d.analysis.plan) << where;
            EXPECT_EQ(d.analysis.plan->size(), b.length) << where;
          }
          ASSERT_TRUE(checkers::validate(w, m, r.plan, goal).ok) << where;
        } else {
          ++t.none;
          ASSERT_EQ(d.analysis.verdict, analysis::Verdict::NotCollectable) << where;
          ASSERT_EQ(r.status, plan::Status::Infeasible) << where;
        }
      }
  }
}

TEST(ExitsAgreement, AnalyzeAndExactCollectMatchBruteForce) {
  Tally t;
  compare(21, 1500, 0.0, t);
  compare(22, 800, 0.15, t);
  std::cout << "worlds with exits: " << t.with_exits << "; worlds x models compared: " << t.compared << " (collectable " << t.found << ", not " << t.none
            << "), skipped as too big for the brute force: " << t.skipped << ", worlds with sensitive cells: "
            << t.with_sensitive << "\n";
  EXPECT_GE(t.with_exits, 500);
  EXPECT_GE(t.compared, 4 * 500);
  EXPECT_GT(t.found, 100);
  EXPECT_GT(t.none, 100);
  EXPECT_GT(t.with_sensitive, 50);
  EXPECT_LT(t.skipped, t.compared / 20);
}

TEST(ExitsFrontDoor, RefusesWhatItCannotHonour) {
  // A bottle with an exit: sticky and scale do not model exits; greedy, beam and
  // collect_ab take only commands the goal allows.
  const World w = [] {
    std::vector<CellKind> k(4, CellKind::Free);
    k[3] = CellKind::Exit;
    return World(4, 1, 1, k);
  }();
  plan::CollectRequest q;
  q.progress = false;
  q.algorithm = plan::Algorithm::Scale;
  EXPECT_THROW(plan::collect(w, Model{}, q, Budget()), InputError);
  q.algorithm = plan::Algorithm::Sticky;
  EXPECT_THROW(plan::collect(w, Model{MoveKind::Discrete, ParticleSize::Large, true}, q, Budget()), InputError);
  q.algorithm = plan::Algorithm::Greedy;
  q.strategy = "backward";
  EXPECT_THROW(plan::collect(w, Model{}, q, Budget()), InputError);
  q.strategy.clear();
  for (auto a : {plan::Algorithm::Greedy, plan::Algorithm::Beam, plan::Algorithm::Auto}) {
    q.algorithm = a;
    const auto r = plan::collect(w, Model{}, q, Budget());
    ASSERT_EQ(r.status, plan::Status::Found) << to_string(a);
    EXPECT_EQ(to_string(r.plan), "ll") << to_string(a);  // r would lose the particle next to the exit
    EXPECT_EQ(r.lost, 0u) << to_string(a);
  }
  // CollectAB moves a (the first particle) onto b: its first command "r" would push the
  // third particle into the exit, so it stops without a plan (not a proof).
  q.algorithm = plan::Algorithm::CollectAb;
  const auto ab = plan::collect(w, Model{}, q, Budget());
  EXPECT_EQ(ab.status, plan::Status::LimitReached);
  EXPECT_EQ(ab.stop_reason, StopReason::DiedOut);
  EXPECT_FALSE(ab.has_plan);
  // Maximal moves: "l" collects; "r" would lose all three (not a collection).
  q.algorithm = plan::Algorithm::Auto;
  q.allow_loss = any_loss;
  const auto all = plan::collect(w, Model{MoveKind::Maximal}, q, Budget());
  ASSERT_EQ(all.status, plan::Status::Found);
  EXPECT_EQ(to_string(all.plan), "l");
  // --allow-loss in a world without exits is refused.
  const World plain(3, 1, 1, std::vector<CellKind>(3, CellKind::Free));
  EXPECT_THROW(plan::collect(plain, Model{}, q, Budget()), InputError);
}

// greedy, beam and collect_ab under the constraints, small particles: on tiny random
// worlds with exits (and some with sensitive cells) every plan they return passes the
// validator under the goal and is no shorter than the brute-force optimum; they never
// answer where brute force proves that no plan exists, and never claim infeasible where
// one does. How often each finds a plan on the collectable ones is measured and held to
// a floor (docs/algorithms.md "Heuristics under exits and sensitive cells").
TEST(ExitsHeuristics, PlansMeetTheGoalAndAreNoShorterThanTheOptimum) {
  std::mt19937_64 rng(2126);
  test::RandomWorldOptions o;
  o.max_width = 5;
  o.max_height = 4;
  o.connected = true;
  o.exit_density = 0.12;
  // The beam twice: its default width, and width 2 (which makes it a heuristic here).
  const std::vector<plan::Algorithm> algorithms = {plan::Algorithm::Greedy, plan::Algorithm::Beam,
                                                   plan::Algorithm::CollectAb, plan::Algorithm::Beam};
  const std::vector<std::size_t> widths = {0, 0, 0, 2};
  std::vector<int> found(algorithms.size(), 0), optimal(algorithms.size(), 0);
  int worlds = 0, collectable = 0, not_collectable = 0;
  int skipped = 0;
  for (int i = 0; i < 900; ++i) {
    // Widths 4..7, heights 3..5: the larger ones are where the heuristics differ.
    o.max_width = 4 + i % 4;
    o.max_height = 3 + (i / 4) % 3;
    o.sensitive_density = i % 2 ? 0.15 : 0.0;
    o.obstacle_density = std::uniform_real_distribution<double>(0.0, 0.4)(rng);
    o.particle_density = std::uniform_real_distribution<double>(0.2, 0.6)(rng);
    const World w = test::random_world(rng, o);
    if (w.exits().empty()) continue;
    const int variant = i % 4;  // loss allowance 0, 1, all; sensitive cells ignored in the last
    Goal goal;
    goal.allow_loss = variant == 1 ? 1 : variant == 2 ? any_loss : 0;
    goal.ignore_sensitive = variant == 3;
    ++worlds;
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal}) {
      const Model m{move, ParticleSize::Small, true};
      const Brute b = brute_force(w, m, goal.allow_loss == 1 ? 1 : 0, variant == 2, goal.ignore_sensitive, 50'000);
      if (b.status == Brute::TooBig) {
        ++skipped;
        continue;
      }
      (b.status == Brute::Found ? collectable : not_collectable) += 1;
      for (std::size_t a = 0; a < algorithms.size(); ++a) {
        const std::string where = "world " + std::to_string(i) + " " + std::string(to_string(move)) + " variant " +
                                  std::to_string(variant) + " " + std::string(to_string(algorithms[a]));
        plan::CollectRequest q;
        q.algorithm = algorithms[a];
        q.width = widths[a];
        q.progress = false;
        q.allow_loss = goal.allow_loss;
        q.ignore_sensitive = goal.ignore_sensitive;
        Limits limits;
        limits.max_nodes = 200'000;
        const auto r = plan::collect(w, m, q, Budget(limits));
        if (r.has_plan) {
          const auto v = checkers::validate(w, m, r.plan, goal);
          ASSERT_TRUE(v.ok) << where << ": " << v.reason;
          ASSERT_EQ(b.status, Brute::Found) << where;
          ASSERT_GE(r.plan.size(), b.length) << where;
          if (r.optimal) {
            EXPECT_EQ(r.plan.size(), b.length) << where;
          }
          ++found[a];
          if (r.plan.size() == b.length) ++optimal[a];
        }
        if (b.status == Brute::Found) {
          ASSERT_NE(r.status, plan::Status::Infeasible) << where << ": " << r.note;
          ASSERT_LE(r.lower_bound, b.length) << where << " " << r.lower_bound_method;  // a bound, when one is given
        }
      }
    }
  }
  std::cout << "worlds with exits: " << worlds << "; world x move kind collectable: " << collectable
            << ", not: " << not_collectable << ", skipped as too big for the brute force: " << skipped << "\n";
  for (std::size_t a = 0; a < algorithms.size(); ++a)
    std::cout << to_string(algorithms[a]) << (widths[a] ? " width " + std::to_string(widths[a]) : "") << ": plan on " << found[a] << " of " << collectable << " collectable ("
              << 100.0 * found[a] / collectable << " %), of optimal length on " << optimal[a] << "\n";
  EXPECT_GE(worlds, 300);
  EXPECT_GE(collectable, 300);
  // Floors measured on this seed (docs/algorithms.md), a few points below the rates seen.
  // Measured: greedy 484 of 511 (94.7 %), beam 511 (100 %; 496 of them optimal at width
  // 2), collect_ab 357 (69.9 %: moving a onto b pushes others into exits or onto
  // sensitive cells, and it has no way around that).
  EXPECT_GE(found[0] * 100, collectable * 90);
  EXPECT_GE(found[1] * 100, collectable * 98);
  EXPECT_GE(found[2] * 100, collectable * 65);
  EXPECT_GE(found[3] * 100, collectable * 95);
}

World row(const std::string& cells) {  // one row: '.' free, 'E' exit, 'X' sensitive; all but exits full
  std::vector<CellKind> k;
  for (char c : cells) k.push_back(c == 'E' ? CellKind::Exit : c == 'X' ? CellKind::Sensitive : CellKind::Free);
  return World(static_cast<int>(k.size()), 1, 1, k);
}

TEST(ExitsValidator, ChecksLossesAndSensitiveRests) {
  const World w = row("..E");
  Goal none, one, all;
  one.allow_loss = 1;
  all.allow_loss = any_loss;
  // "r": the particle at 1 is lost, the other one alone remains.
  const auto r = parse_plan("r", 2);
  auto v = checkers::validate(w, Model{}, r, none);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.lost, 1u);
  EXPECT_TRUE(checkers::validate(w, Model{}, r, one).ok);
  EXPECT_TRUE(checkers::validate(w, Model{}, r, all).ok);
  // Maximal "r" loses both: not a collection, whatever the allowance.
  v = checkers::validate(w, Model{MoveKind::Maximal}, r, all);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.lost, 2u);
  EXPECT_TRUE(checkers::validate(w, Model{MoveKind::Maximal}, parse_plan("l", 2), none).ok);
  // Sensitive: "ll" collects on the sensitive cell (resting there after both commands).
  const World x = row("X..");
  v = checkers::validate(x, Model{}, parse_plan("ll", 2), none);
  EXPECT_FALSE(v.ok);
  ASSERT_TRUE(v.sensitive_step);
  EXPECT_EQ(*v.sensitive_step, 1u);
  Goal ignore;
  ignore.ignore_sensitive = true;
  EXPECT_TRUE(checkers::validate(x, Model{}, parse_plan("ll", 2), ignore).ok);
  // Maximal moves slide across it: "r" takes every particle to the far cell, none rests on X.
  const World y = row(".X.");
  v = checkers::validate(y, Model{MoveKind::Maximal}, parse_plan("r", 2), none);
  EXPECT_TRUE(v.ok) << v.reason;
  EXPECT_FALSE(v.sensitive_step);
}

// repair with exits and sensitive cells: on tiny random worlds with exits the fewest walls
// (at most 2) that make the goal achievable, by brute force over every wall set (the
// brute force above on each walled world), equal repair()'s answer; its plan meets the
// goal on the repaired world.
World walled(const World& w, const std::vector<std::int32_t>& walls) {
  std::vector<CellKind> kinds;
  for (std::int32_t i = 0; i < w.grid_size(); ++i) kinds.push_back(w.kind(i));
  for (auto c : walls) kinds[static_cast<std::size_t>(c)] = CellKind::Obstacle;
  return World(w.width(), w.height(), w.layers(), kinds, w.particles());
}

TEST(ExitsRepair, MinimumWallsMatchBruteForce) {
  std::mt19937_64 rng(2128);
  int needed = 0, impossible = 0, none_needed = 0, compared = 0;
  for (int i = 0; i < 60000 && (needed < 60 || needed + impossible < 200); ++i) {
    test::RandomWorldOptions o;
    o.max_width = 5;
    o.max_height = 4;
    o.connected = true;
    o.exit_density = 0.12;
    o.sensitive_density = i % 3 == 0 ? 0.12 : 0.0;
    o.obstacle_density = std::uniform_real_distribution<double>(0.1, 0.4)(rng);
    World w = test::random_world(rng, o);
    if (w.exits().empty() || w.free_count() > 12 || w.free_count() < 4) continue;
    std::vector<std::int32_t> cells;
    for (auto c : w.free_cells())
      if (!w.is_exit(c)) cells.push_back(c);
    std::shuffle(cells.begin(), cells.end(), rng);
    cells.resize(std::min<std::size_t>(cells.size(), std::uniform_int_distribution<std::size_t>(2, 3)(rng)));
    w.set_particles(cells);
    const int variant = i % 4;
    const bool all = variant == 2, ignore = variant == 3;
    const std::size_t k = variant == 1 ? 1 : 0;
    const Model m{i % 2 ? MoveKind::Maximal : MoveKind::Discrete, (i / 2) % 2 ? ParticleSize::Large : ParticleSize::Small,
                  false};
    std::vector<std::int32_t> cand;
    for (auto c : w.free_cells())
      if (!w.is_exit(c) && !w.is_target(c) && !w.initial().test(static_cast<std::size_t>(c))) cand.push_back(c);
    std::optional<std::size_t> expect;
    bool too_big = false;
    for (std::size_t size = 0; size <= 2 && !expect && !too_big; ++size)
      for (std::uint32_t mask = 0; mask < (1u << cand.size()) && !expect; ++mask) {
        if (static_cast<std::size_t>(__builtin_popcount(mask)) != size) continue;
        std::vector<std::int32_t> walls;
        for (std::size_t j = 0; j < cand.size(); ++j)
          if (mask >> j & 1u) walls.push_back(cand[j]);
        const Brute b = brute_force(walled(w, walls), m, k, all, ignore, 50'000);
        if (b.status == Brute::TooBig) too_big = true;
        if (b.status == Brute::Found) expect = size;
      }
    if (too_big || (expect == 0u && none_needed >= 30) || (!expect && impossible >= 100)) continue;
    plan::RepairRequest q;
    q.max_walls = 2;
    q.allow_loss = all ? any_loss : k;
    q.ignore_sensitive = ignore;
    const auto r = plan::repair(w, m, q, Budget{});
    const std::string where = "world " + std::to_string(i) + " variant " + std::to_string(variant) + " " + model_line(m);
    ++compared;
    if (!expect) {
      ++impossible;
      ASSERT_EQ(r.answer, analysis::Verdict::NotCollectable) << where << " " << r.method;
      continue;
    }
    ++(*expect == 0 ? none_needed : needed);
    ASSERT_EQ(r.answer, analysis::Verdict::Collectable) << where << " " << r.method;
    EXPECT_EQ(r.walls.size(), *expect) << where;
    EXPECT_TRUE(r.minimal) << where;
    ASSERT_TRUE(r.plan && r.plan->has_plan) << where;
    Goal goal;
    goal.allow_loss = q.allow_loss;
    goal.ignore_sensitive = ignore;
    EXPECT_TRUE(checkers::validate(walled(w, r.walls), m, r.plan->plan, goal).ok) << where;
  }
  std::cout << "compared " << compared << ": walls needed " << needed << ", none needed " << none_needed
            << ", impossible with 2 " << impossible << "\n";
  EXPECT_GE(needed + impossible, 200);
  EXPECT_GE(needed, 60);
  EXPECT_GE(impossible, 20);
}

// instances/exits/: the expected answers of its README (derived by hand there).
struct Expected {
  const char* file;
  Model model;
  bool ignore_sensitive;
  std::size_t allow_loss;
  bool collectable;
  int length;  // -1: not stated
};

TEST(ExitsInstances, ReadmeAnswers) {
  const Model ds{}, ms{MoveKind::Maximal}, dl{MoveKind::Discrete, ParticleSize::Large, true},
      ml{MoveKind::Maximal, ParticleSize::Large, true};
  const std::vector<Expected> cases = {
      {"outflow_vessel.tilt", ds, false, 0, true, 8},
      {"outflow_vessel.tilt", ms, false, 0, true, 2},
      {"outflow_vessel.tilt", dl, false, 0, true, 0},
      {"outflow_vessel.tilt", ml, false, 0, true, 0},
      {"bottle_exit.tilt", ms, false, 0, false, -1},
      {"bottle_exit.tilt", ms, false, any_loss, false, -1},
      {"bottle_exit.tilt", ds, false, 0, true, -1},
      {"sensitive_chamber.tilt", ds, false, 0, false, -1},
      {"sensitive_chamber.tilt", ds, true, 0, true, -1},
      {"sensitive_chamber.tilt", ms, false, 0, true, 2},
      {"sensitive_chamber.tilt", dl, false, 0, false, -1},
      {"sensitive_chamber.tilt", ml, false, 0, true, 2},
  };
  for (const auto& c : cases) {
    const World w = io::read_world(std::string(TILT_SOURCE_DIR) + "/instances/exits/" + c.file);
    const std::string where = std::string(c.file) + " " + model_line(c.model) + (c.ignore_sensitive ? " ignore" : "") +
                              " loss " + std::to_string(c.allow_loss);
    Goal goal;
    goal.allow_loss = c.allow_loss;
    goal.ignore_sensitive = c.ignore_sensitive;
    const auto d = analysis::decide(w, c.model, Budget(), goal);
    EXPECT_EQ(d.analysis.verdict, c.collectable ? analysis::Verdict::Collectable : analysis::Verdict::NotCollectable)
        << where << ": " << d.analysis.explanation;
    plan::CollectRequest q;
    q.progress = false;
    q.allow_loss = c.allow_loss;
    q.ignore_sensitive = c.ignore_sensitive;
    const auto r = plan::collect(w, c.model, q, Budget());
    EXPECT_EQ(r.status, c.collectable ? plan::Status::Found : plan::Status::Infeasible) << where;
    if (c.length >= 0 && r.has_plan) {
      EXPECT_EQ(r.plan.size(), static_cast<std::size_t>(c.length)) << where << " plan " << to_string(r.plan);
      EXPECT_TRUE(r.optimal) << where;
    }
  }
}

}  // namespace
}  // namespace tilt
