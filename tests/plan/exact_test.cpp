// Exact planners (paper_bfs, exact_search) against an independent brute-force oracle:
// a breadth-first search over std::set<Cell> configurations whose single steps come from
// the reference simulator (checkers/, never the fast engine). Every returned plan is
// replayed by checkers::validate. The paper's optimal lengths for its 17 solved maps are
// reproduced from ../shared/worlds/becker (skipped when absent).
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "checkers/plan_validator.hpp"
#include "checkers/reference_simulator.hpp"
#include "support/test_support.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/generate/polyomino.hpp"
#include "tilt/plan/bfs.hpp"
#include "tilt/plan/exact/test_hooks.hpp"
#include "tilt/plan/exact_search.hpp"

namespace tilt {
namespace {

using Config = std::set<Cell>;

// One command applied to a configuration, by the reference simulator.
Config ref_step(const World& world, const Model& model, const Config& c, Direction d) {
  World w = world;
  std::vector<std::int32_t> ps;
  for (const auto& cell : c) ps.push_back(w.index(cell));
  w.set_particles(ps);
  checkers::ReferenceSimulator sim(w, model);
  sim.apply(d);
  auto occ = sim.occupied_cells();
  return Config(occ.begin(), occ.end());
}

bool ref_collected(const World& world, const Model& model, const Config& c, std::optional<Cell> cell) {
  if (cell) return c.empty() || (c.size() == 1 && *c.begin() == *cell);
  World w = world;
  std::vector<std::int32_t> ps;
  for (const auto& x : c) ps.push_back(w.index(x));
  w.set_particles(ps);
  return checkers::ReferenceSimulator(w, model).collected();
}

// Shortest collecting plan length by plain BFS, or nothing when none exists.
std::optional<std::size_t> oracle(const World& world, const Model& model, std::optional<Cell> cell = {}) {
  Config start;
  {
    checkers::ReferenceSimulator sim(world, model);  // delivers sticky starters
    auto occ = sim.occupied_cells();
    start = Config(occ.begin(), occ.end());
  }
  std::map<Config, std::size_t> dist{{start, 0}};
  std::queue<Config> q;
  q.push(start);
  while (!q.empty()) {
    Config c = q.front();
    q.pop();
    const std::size_t dc = dist[c];
    if (ref_collected(world, model, c, cell)) return dc;
    for (auto d : world.directions()) {
      Config n = ref_step(world, model, c, d);
      if (dist.emplace(n, dc + 1).second) q.push(n);
    }
  }
  return std::nullopt;
}

std::string describe(const World& w) {
  std::ostringstream o;
  for (int y = 0; y < w.height(); ++y) {
    for (int x = 0; x < w.width(); ++x) {
      const auto i = w.index(x, y);
      const bool p = std::find(w.particles().begin(), w.particles().end(), i) != w.particles().end();
      o << (!w.is_free(i) ? '#' : w.is_target(i) ? (p ? '*' : 'T') : (p ? 'o' : '.'));
    }
    o << '\n';
  }
  return o.str();
}

void expect_valid(const World& w, const Model& m, const plan::PlanResult& r, std::optional<std::int32_t> cell,
                  const std::string& ctx) {
  ASSERT_TRUE(r.has_plan) << ctx;
  Goal g;
  g.cell = cell;
  auto v = checkers::validate(w, m, r.plan, g);
  EXPECT_TRUE(v.ok) << ctx << " plan " << to_string(r.plan) << ": " << v.reason;
}

struct Case {
  Model model;
  test::RandomWorldOptions opt;
  int count;
};

// adjust (optional): changes the options for one world before its search; search: the
// solver's entry (exact_search unless a test hook is asked for).
using Search = plan::PlanResult (*)(const Engine&, const Bitset&, const Limits&, const plan::ExactOptions&);
void run_differential(const Case& cs, std::uint64_t seed0, bool use_bfs_too, const plan::ExactOptions& eo = {},
                      const std::string& strategy_word = "", int* with_word_out = nullptr,
                      const std::function<void(const Engine&, plan::ExactOptions&)>& adjust = {},
                      Search search = plan::exact_search,
                      const std::function<void(const plan::PlanResult&)>& inspect = {}) {
  std::mt19937_64 rng(seed0);
  int found = 0, infeasible = 0, with_word = 0;
  for (int k = 0; k < cs.count; ++k) {
    const std::uint64_t seed = seed0 * 1000 + static_cast<std::uint64_t>(k);
    rng.seed(seed);
    World w = test::random_world(rng, cs.opt);
    Engine e(w, cs.model);
    const std::string ctx = "seed " + std::to_string(seed) + "\n" + describe(w);
    const auto want = oracle(w, cs.model);
    Limits lim;
    lim.max_seconds = 20;
    plan::ExactOptions options = eo;
    if (adjust) adjust(e, options);
    auto r = search(e, e.start(), lim, options);
    if (!strategy_word.empty() && r.strategy.find(strategy_word) != std::string::npos) ++with_word;
    if (with_word_out) *with_word_out = with_word;
    if (inspect) inspect(r);
    if (want) {
      ++found;
      ASSERT_EQ(r.status, plan::Status::Found) << ctx << r.note;
      EXPECT_TRUE(r.optimal) << ctx;
      EXPECT_EQ(r.plan.size(), *want) << ctx << "plan " << to_string(r.plan);
      EXPECT_EQ(r.lower_bound, *want) << ctx;
      expect_valid(w, cs.model, r, std::nullopt, ctx);
    } else {
      ++infeasible;
      EXPECT_EQ(r.status, plan::Status::Infeasible) << ctx << r.note;
      EXPECT_FALSE(r.optimal) << ctx;
    }
    if (use_bfs_too) {
      auto b = plan::paper_bfs(e, e.start(), lim);
      if (want) {
        ASSERT_EQ(b.status, plan::Status::Found) << ctx;
        EXPECT_EQ(b.plan.size(), *want) << ctx;
        expect_valid(w, cs.model, b, std::nullopt, ctx);
      } else {
        EXPECT_EQ(b.status, plan::Status::Infeasible) << ctx;
      }
    }
  }
  // The sample must exercise both outcomes where the model allows failures.
  ::testing::Test::RecordProperty("found", found);
  ::testing::Test::RecordProperty("infeasible", infeasible);
  EXPECT_GT(found, cs.count / 4);
}

// Every cell full, small particles, discrete moves, worlds of up to width x 5 cells.
Case discrete_full(int count, int width) {
  Case cs{Model{MoveKind::Discrete, ParticleSize::Small, false}, {}, count};
  cs.opt.max_width = width;
  cs.opt.max_height = 5;
  cs.opt.obstacle_density = 0.25;
  return cs;
}

TEST(ExactSearch, MatchesBruteForceSmallDiscrete) {
  Case cs{Model{MoveKind::Discrete, ParticleSize::Small, false}, {}, 160};
  cs.opt.max_width = 5;
  cs.opt.max_height = 4;
  cs.opt.obstacle_density = 0.25;
  cs.opt.particle_density = 1.0;
  run_differential(cs, 11, true);
}

TEST(ExactSearch, MatchesBruteForceSmallDiscretePartialStart) {
  Case cs{Model{MoveKind::Discrete, ParticleSize::Small, false}, {}, 80};
  cs.opt.max_width = 5;
  cs.opt.max_height = 5;
  cs.opt.obstacle_density = 0.3;
  cs.opt.particle_density = 0.4;
  run_differential(cs, 12, false);
}

TEST(ExactSearch, MatchesBruteForceWithQuadruplesFirst) {
  const Case cs = discrete_full(80, 5);
  plan::ExactOptions eo;
  eo.quadruples_after = 0;
  int used = 0;
  run_differential(cs, 19, false, eo, "quadruples", &used);
  EXPECT_GT(used, cs.count / 2);  // the quadruple table was really in force
}

// The incumbent: an optimal plan padded with six commands (a collected swarm stays
// collected), so the search must find the shorter plans itself.
void use_padded_optimum(const Engine& e, plan::ExactOptions& o) {
  auto best = plan::exact_search(e, e.start(), Limits{});
  if (!best.has_plan) return;
  Plan padded = best.plan;
  const auto dirs = e.world().directions();
  for (std::size_t k = 0; k < 6; ++k) padded.push_back(dirs[k % dirs.size()]);
  o.incumbent = padded;
}

TEST(ExactSearch, MatchesBruteForceFromAPoorUpperBound) {
  // The only upper bound is an optimal plan padded with six commands (a collected swarm
  // stays collected), so the search must find shorter plans itself, with every bound in
  // force (quadruples from the start); an inadmissible bound would stop it early.
  const Case cs = discrete_full(80, 6);
  plan::ExactOptions eo;
  eo.quadruples_after = 0;
  eo.greedy_incumbent = false;
  int used = 0;
  run_differential(cs, 29, false, eo, "quadruples", &used, use_padded_optimum);
  EXPECT_GT(used, cs.count / 2);
}

TEST(ExactSearch, MatchesBruteForceWithTheSubSwarmBound) {
  // On worlds too large for the quadruple table the start's bound is raised to the exact
  // distance of a few chosen particles; here (through the test hook) on small worlds,
  // without the table and with the padded optimum as the only upper bound, so a bound
  // above the optimum would make the search miss it.
  const Case cs = discrete_full(60, 6);
  plan::ExactOptions eo;
  eo.quadruples = false;
  eo.greedy_incumbent = false;
  int raised = 0;
  run_differential(cs, 43, false, eo, "+sub-swarm", &raised, use_padded_optimum,
                   plan::detail::exact_search_sub_swarm_anywhere);
  ::testing::Test::RecordProperty("raised", raised);
  EXPECT_GT(raised, 0);  // the sub-swarm bound was above the triple and axis bounds
}

// How many nodes the sub-swarm bound of expanded nodes raised, from the result's note (-1:
// the answer came before the search).
long node_sub_swarm_raises(const plan::PlanResult& r) {
  const auto end = r.note.find(" nodes raised");
  if (end == std::string::npos) return -1;
  const auto begin = r.note.rfind(' ', end - 1);
  return std::atol(r.note.c_str() + begin + 1);
}

TEST(ExactSearch, MatchesBruteForceWithNodeSubSwarms) {
  // The bound of every expanded node raised to what a small A* proves about a sub-swarm
  // of its particles: with the quadruple table and without it (triples), with sub-searches
  // that run out of nodes at once and with ones that finish, and with the padded optimum
  // as the only upper bound, so a bound above the true distance makes the search miss the
  // optimum.
  struct Variant {
    bool quadruples;
    std::size_t size;
    std::uint64_t nodes;
    int width;  // the quadruple table's bound is exact on most configurations of smaller worlds
  };
  for (const Variant v : {Variant{true, 5, 2, 8}, Variant{true, 6, 5000, 8}, Variant{false, 5, 5000, 6}}) {
    const Case cs = discrete_full(40, v.width);
    plan::ExactOptions eo;
    eo.quadruples = v.quadruples;
    eo.quadruples_after = 0;
    eo.greedy_incumbent = false;
    eo.node_sub_swarm = v.size;
    eo.node_sub_swarm_nodes = v.nodes;
    long raised = 0;
    run_differential(cs, 47, false, eo, "", nullptr, use_padded_optimum, plan::exact_search,
                     [&](const plan::PlanResult& r) { raised += std::max(0L, node_sub_swarm_raises(r)); });
    EXPECT_GT(raised, 0) << "quadruples " << v.quadruples << ", size " << v.size << ", nodes " << v.nodes;
  }
}

TEST(ExactSearch, MatchesBruteForceWithShortOrNoFourthLists) {
  // The local search over quadruples reads each triple's best fourth cells from a list and
  // falls back to the table when none of them is in the configuration: lists of two cells
  // make the fall-back frequent on these small worlds (full lists cover every cell there);
  // without lists the triple scan seeds the quadruples. Set-up as in the test above.
  for (int fourth_cells : {1, 0}) {
    const Case cs = discrete_full(50, 6);
    plan::ExactOptions eo;
    eo.quadruples_after = 0;
    eo.greedy_incumbent = false;
    eo.fourth_cells = fourth_cells;
    int used = 0;
    run_differential(cs, 37 + static_cast<std::uint64_t>(fourth_cells), false, eo, "quadruples", &used,
                     use_padded_optimum);
    EXPECT_GT(used, cs.count / 2);
  }
}

TEST(ExactSearch, FourthListsAgreeWithTheQuadrupleTable) {
  // Every list entry against the table, and no unlisted cell above the list, on random
  // polyominoes (full lists: 20 cells; short ones: 60 cells) and a maximal-move world.
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const World w = generate::random_polyomino(seed == 1 ? 20 : 60, seed);
    for (auto mk : {MoveKind::Discrete, MoveKind::Maximal}) {
      Engine e(w, Model{mk, ParticleSize::Small, false});
      for (int cells : {42, 5}) EXPECT_EQ(plan::detail::fourth_list_errors(e, cells), 0) << "seed " << seed;
    }
  }
  World tiny = generate::random_polyomino(6, 1);
  EXPECT_EQ(plan::detail::fourth_list_errors(Engine(tiny, Model{MoveKind::Discrete, ParticleSize::Small, false}), 42),
            -1);
}

// The merge distance of every set of at most four cells by a fixpoint over those sets
// (D(S) = 1 + min over commands of D(image), D(one cell) = 0), with images from the
// reference simulator; keys are sorted grid cells. 255 = never merges.
std::map<std::vector<std::int32_t>, int> small_set_distances(const World& world, const Model& model) {
  const auto& free = world.free_cells();
  std::vector<std::vector<std::int32_t>> sets;
  const auto n = static_cast<std::int32_t>(free.size());
  for (std::int32_t a = 0; a < n; ++a) {
    sets.push_back({free[a]});
    for (std::int32_t b = a + 1; b < n; ++b) {
      sets.push_back({free[a], free[b]});
      for (std::int32_t c = b + 1; c < n; ++c) {
        sets.push_back({free[a], free[b], free[c]});
        for (std::int32_t d = c + 1; d < n; ++d) sets.push_back({free[a], free[b], free[c], free[d]});
      }
    }
  }
  for (auto& s : sets) std::sort(s.begin(), s.end());
  std::map<std::vector<std::int32_t>, std::vector<std::vector<std::int32_t>>> images;
  for (const auto& s : sets)
    for (auto dir : world.directions()) {
      Config c;
      for (auto g : s) c.insert(world.cell(g));
      std::vector<std::int32_t> img;
      for (const auto& x : ref_step(world, model, c, dir)) img.push_back(world.index(x));
      std::sort(img.begin(), img.end());
      images[s].push_back(img);
    }
  std::map<std::vector<std::int32_t>, int> dist;
  for (const auto& s : sets) dist[s] = s.size() == 1 ? 0 : 255;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& s : sets)
      for (const auto& img : images[s]) {
        const int v = dist.at(img);
        if (v < 255 && v + 1 < dist[s]) {
          dist[s] = v + 1;
          changed = true;
        }
      }
  }
  return dist;
}

TEST(ExactSearch, QuadrupleTableMatchesAFixpointOverSmallSets) {
  // The table built level by level on the build threads (a level found by scanning the
  // table, entries lowered by compare-and-swap) against the plain fixpoint, entry by entry.
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const World w = generate::random_polyomino(seed <= 2 ? 14 : 18, seed);
    for (auto mk : {MoveKind::Discrete, MoveKind::Maximal}) {
      const Model model{mk, ParticleSize::Small, false};
      const auto table = plan::detail::quadruple_table(Engine(w, model));
      ASSERT_FALSE(table.empty());
      const auto dist = small_set_distances(w, model);
      const auto& free = w.free_cells();
      const auto n = static_cast<std::int32_t>(free.size());
      std::size_t idx = 0;
      long errors = 0;
      for (std::int32_t l = 3; l < n; ++l)
        for (std::int32_t k = 2; k < l; ++k)
          for (std::int32_t j = 1; j < k; ++j)
            for (std::int32_t i = 0; i < j; ++i, ++idx) {
              std::vector<std::int32_t> key = {free[i], free[j], free[k], free[l]};
              std::sort(key.begin(), key.end());
              if (table.at(idx) != dist.at(key)) ++errors;
            }
      EXPECT_EQ(idx, table.size());
      EXPECT_EQ(errors, 0) << "seed " << seed << (mk == MoveKind::Discrete ? " discrete" : " maximal");
      checked += static_cast<int>(idx);
    }
  }
  EXPECT_GT(checked, 5000);
}

TEST(ExactSearch, MatchesBruteForceWithoutAxisBounds) {
  // The plain merge-distance bounds alone (the axis letter counts are on everywhere else).
  const Case cs = discrete_full(60, 5);
  plan::ExactOptions eo;
  eo.axis_bounds = false;
  int with_axes = 0;
  run_differential(cs, 23, false, eo, "+axes", &with_axes);
  EXPECT_EQ(with_axes, 0);
}

TEST(ExactSearch, MatchesBruteForceAfterQuadrupleRestart) {
  for (auto mk : {MoveKind::Discrete, MoveKind::Maximal}) {
    Case cs{Model{mk, ParticleSize::Small, false}, {}, 60};
    cs.opt.max_width = 6;
    cs.opt.max_height = 5;
    cs.opt.obstacle_density = 0.25;
    cs.opt.particle_density = mk == MoveKind::Discrete ? 1.0 : 0.6;
    plan::ExactOptions eo;
    eo.quadruples_after = 1;  // restart after one node with the triple bound
    eo.beam_width = 0;        // the beam's plan is often optimal here and would end the search first
    int restarted = 0;
    run_differential(cs, mk == MoveKind::Discrete ? 20 : 22, false, eo, "after 1 nodes", &restarted);
    // Maximal moves usually finish within a node or two; discrete ones restart often.
    EXPECT_GT(restarted, mk == MoveKind::Discrete ? 5 : 0);
  }
}

TEST(ExactSearch, MatchesBruteForceOnTwoThreadsInSmallBatches) {
  // Helper threads from the first node, batches of three (nodes of a batch share the
  // open list's top, children of one batch are stored in a fixed order), and the poor
  // upper bound of the test above so that the searches are long enough to use them.
  const Case cs = discrete_full(60, 6);
  plan::ExactOptions eo;
  eo.quadruples_after = 0;
  eo.greedy_incumbent = false;
  eo.threads = 2;
  eo.batch = 3;
  eo.parallel_after = 0;
  run_differential(cs, 31, false, eo, "", nullptr, use_padded_optimum);
}

TEST(ExactSearch, ThreadCountChangesNothing) {
  // Random polyominoes of 60-80 cells (thousands of nodes): one thread and two give the
  // same plan, bound and node count, whatever the batch size, with the sub-swarm bound of
  // expanded nodes too (its queries run on both threads).
  long raised = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const World w = generate::random_polyomino(60 + 5 * static_cast<int>(seed), seed);
    Engine e(w, Model{MoveKind::Discrete, ParticleSize::Small, false});
    for (std::size_t batch : {1, 7, 128}) {
      plan::ExactOptions one, two;
      one.threads = 1;
      two.threads = 2;
      one.batch = two.batch = batch;
      one.parallel_after = two.parallel_after = 0;
      if (batch == 7) {  // with the quadruple table from the start, the sub-swarms' heuristic
        one.node_sub_swarm = two.node_sub_swarm = 8;
        one.quadruples_after = two.quadruples_after = 0;
      }
      const auto a = plan::exact_search(e, e.start(), Limits{}, one);
      const auto b = plan::exact_search(e, e.start(), Limits{}, two);
      const std::string ctx = "seed " + std::to_string(seed) + " batch " + std::to_string(batch);
      ASSERT_EQ(a.status, plan::Status::Found) << ctx;
      EXPECT_TRUE(a.optimal) << ctx;
      EXPECT_EQ(b.status, a.status) << ctx;
      EXPECT_EQ(to_string(b.plan), to_string(a.plan)) << ctx;
      EXPECT_EQ(b.lower_bound, a.lower_bound) << ctx;
      EXPECT_EQ(b.nodes_expanded, a.nodes_expanded) << ctx;
      expect_valid(w, e.model(), b, std::nullopt, ctx);
      if (batch == 7) raised += std::max(0L, node_sub_swarm_raises(b));
    }
  }
  EXPECT_GT(raised, 0);  // the sub-swarm bound was in force
}

TEST(ExactSearch, MatchesBruteForceSmallMaximal) {
  Case cs{Model{MoveKind::Maximal, ParticleSize::Small, false}, {}, 100};
  cs.opt.max_width = 5;
  cs.opt.max_height = 4;
  cs.opt.obstacle_density = 0.3;
  cs.opt.particle_density = 0.7;
  run_differential(cs, 13, true);
}

TEST(ExactSearch, MatchesBruteForceSmall3D) {
  Case cs{Model{MoveKind::Discrete, ParticleSize::Small, false}, {}, 30};
  cs.opt.max_width = 3;
  cs.opt.max_height = 3;
  cs.opt.max_layers = 2;
  cs.opt.obstacle_density = 0.3;
  run_differential(cs, 14, false);
}

TEST(ExactSearch, MatchesBruteForceLarge) {
  for (auto mk : {MoveKind::Discrete, MoveKind::Maximal}) {
    Case cs{Model{mk, ParticleSize::Large, false}, {}, 40};
    cs.opt.max_width = 4;
    cs.opt.max_height = 4;
    cs.opt.obstacle_density = 0.25;
    cs.opt.particle_density = 0.35;
    run_differential(cs, mk == MoveKind::Discrete ? 15 : 16, true);
  }
}

TEST(ExactSearch, MatchesBruteForceLargeSticky) {
  for (auto mk : {MoveKind::Discrete, MoveKind::Maximal}) {
    Case cs{Model{mk, ParticleSize::Large, true}, {}, 30};
    cs.opt.max_width = 4;
    cs.opt.max_height = 4;
    cs.opt.obstacle_density = 0.2;
    cs.opt.particle_density = 0.4;
    cs.opt.target_density = 0.1;
    cs.opt.connected = true;
    run_differential(cs, mk == MoveKind::Discrete ? 17 : 18, false);
  }
}

TEST(ExactSearch, CollectsInTheAskedCell) {
  std::mt19937_64 rng;
  for (int k = 0; k < 60; ++k) {
    const std::uint64_t seed = 1900 + static_cast<std::uint64_t>(k);
    rng.seed(seed);
    test::RandomWorldOptions o;
    o.max_width = 5;
    o.max_height = 4;
    o.obstacle_density = 0.25;
    o.particle_density = 0.6;
    World w = test::random_world(rng, o);
    const auto& fc = w.free_cells();
    const std::int32_t cell = fc[std::uniform_int_distribution<std::size_t>(0, fc.size() - 1)(rng)];
    const Model m{k % 2 ? MoveKind::Maximal : MoveKind::Discrete, ParticleSize::Small, false};
    Engine e(w, m);
    const std::string ctx = "seed " + std::to_string(seed) + " cell " + std::to_string(cell) + "\n" + describe(w);
    const auto want = oracle(w, m, w.cell(cell));
    plan::ExactOptions opt;
    opt.cell = cell;
    auto r = plan::exact_search(e, e.start(), {}, opt);
    if (want) {
      ASSERT_EQ(r.status, plan::Status::Found) << ctx << r.note;
      EXPECT_EQ(r.plan.size(), *want) << ctx;
      expect_valid(w, m, r, cell, ctx);
    } else {
      EXPECT_EQ(r.status, plan::Status::Infeasible) << ctx << r.note;
    }
  }
}

TEST(ExactSearch, IncumbentIsUsedAndCheckedFirst) {
  std::mt19937_64 rng(21);
  test::RandomWorldOptions o;
  o.max_width = 5;
  o.max_height = 5;
  o.obstacle_density = 0.2;
  o.connected = true;
  for (int k = 0; k < 20; ++k) {
    World w = test::random_world(rng, o);
    Engine e(w, Model{});
    auto ref = plan::exact_search(e, e.start(), {});
    ASSERT_EQ(ref.status, plan::Status::Found);
    // An optimal incumbent without greedy: the search must prove it optimal.
    plan::ExactOptions opt;
    opt.incumbent = ref.plan;
    opt.greedy_incumbent = false;
    auto r = plan::exact_search(e, e.start(), {}, opt);
    EXPECT_EQ(r.status, plan::Status::Found);
    EXPECT_TRUE(r.optimal);
    EXPECT_EQ(r.plan.size(), ref.plan.size());
    // A bogus incumbent (does not collect) is ignored, not trusted.
    if (!ref.plan.empty()) {
      opt.incumbent = Plan{};
      auto r2 = plan::exact_search(e, e.start(), {}, opt);
      EXPECT_EQ(r2.plan.size(), ref.plan.size());
      EXPECT_NE(r2.note.find("incumbent ignored"), std::string::npos);
    }
  }
}

TEST(ExactSearch, LimitsGiveHonestBounds) {
  std::mt19937_64 rng(31);
  test::RandomWorldOptions o;
  o.max_width = 8;
  o.max_height = 8;
  o.obstacle_density = 0.2;
  o.connected = true;
  int stopped = 0;
  for (int k = 0; k < 20; ++k) {
    World w = test::random_world(rng, o);
    Engine e(w, Model{});
    auto full = plan::exact_search(e, e.start(), {});
    ASSERT_EQ(full.status, plan::Status::Found);
    Limits lim;
    lim.max_nodes = 5;
    plan::ExactOptions no_beam;  // the beam's plan is often optimal here: the search would end first
    no_beam.beam_width = 0;
    auto r = plan::exact_search(e, e.start(), lim, no_beam);
    if (r.status == plan::Status::LimitReached) {
      ++stopped;
      EXPECT_FALSE(r.optimal);
      EXPECT_LE(r.lower_bound, full.plan.size());
      EXPECT_LE(r.nodes_expanded, 6u);
      if (r.has_plan) {
        EXPECT_GE(r.plan.size(), full.plan.size());
        expect_valid(w, Model{}, r, std::nullopt, "limit run");
      }
    } else {
      EXPECT_EQ(r.plan.size(), full.plan.size());
    }
    Limits mem;
    mem.max_memory_mb = 1;
    auto rm = plan::exact_search(e, e.start(), mem);
    EXPECT_LE(rm.peak_memory_mb, 1u);
    EXPECT_LE(rm.lower_bound, full.plan.size());
  }
  EXPECT_GT(stopped, 0);
  // Large particles, breadth-first: the node limit stops it with a depth lower bound.
  World w = test::random_world(rng, o);
  Engine e(w, Model{MoveKind::Discrete, ParticleSize::Large, false});
  Limits lim;
  lim.max_nodes = 3;
  auto r = plan::exact_search(e, e.start(), lim);
  if (r.status == plan::Status::LimitReached) {
    EXPECT_LE(r.nodes_expanded, 4u);
  }
}

TEST(PaperBfs, CountsNodesTakenFromTheQueue) {
  // A 1 x 3 corridor full of particles: root {0,1,2}; u and d do nothing (pruned), r gives
  // {1,2}, l gives {0,1}. Queue: root, {1,2}, {0,1}; from {1,2}: r gives {2} (collected).
  // BFS then takes {0,1} and {2} from the queue: 4 configurations taken, plan "rr".
  World w(3, 1, 1, {CellKind::Free, CellKind::Free, CellKind::Free});
  Engine e(w, Model{});
  auto r = plan::paper_bfs(e, e.start(), {});
  ASSERT_EQ(r.status, plan::Status::Found);
  EXPECT_EQ(to_string(r.plan), "rr");
  EXPECT_EQ(r.nodes_expanded, 4u);
  EXPECT_NE(r.note.find("e = 5"), std::string::npos) << r.note;
}

// --- the paper's maps -------------------------------------------------------------------

World read_map(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  int h = 0, wd = 0;
  while (std::getline(in, line)) {
    if (line.rfind("height", 0) == 0) h = std::stoi(line.substr(7));
    if (line.rfind("width", 0) == 0) wd = std::stoi(line.substr(6));
    if (line.rfind("map", 0) == 0) break;
  }
  std::vector<CellKind> kinds(static_cast<std::size_t>(wd * h), CellKind::Obstacle);
  for (int y = 0; y < h && std::getline(in, line); ++y)
    for (int x = 0; x < wd && x < static_cast<int>(line.size()); ++x)
      if (line[static_cast<std::size_t>(x)] == '.' || line[static_cast<std::size_t>(x)] == 'G')
        kinds[static_cast<std::size_t>(y * wd + x)] = CellKind::Free;
  return World(wd, h, 1, std::move(kinds));
}

TEST(ExactSearch, ReproducesThePaperOptima) {
  const std::map<int, std::pair<int, int>> paper = {  // map -> (free cells, optimal moves)
      {1, {14, 10}}, {2, {18, 9}},   {3, {25, 18}},  {5, {24, 15}},  {6, {26, 16}},  {7, {27, 17}},
      {8, {28, 17}}, {9, {29, 18}},  {10, {30, 19}}, {14, {20, 14}}, {15, {21, 15}}, {16, {22, 15}},
      {17, {23, 16}}, {18, {19, 9}}, {19, {15, 11}}, {20, {16, 12}}, {21, {17, 11}}};
  int seen = 0;
  for (const auto& [id, want] : paper) {
    char name[64];
    std::snprintf(name, sizeof name, "worlds/becker/becker_map%02d.map", id);
    auto path = test::shared_path(name);
    if (!path) continue;
    ++seen;
    World w = read_map(*path);
    EXPECT_EQ(w.free_count(), want.first) << name;
    Engine e(w, Model{});
    auto r = plan::exact_search(e, e.start(), {});
    ASSERT_EQ(r.status, plan::Status::Found) << name;
    EXPECT_TRUE(r.optimal) << name;
    EXPECT_EQ(static_cast<int>(r.plan.size()), want.second) << name;
    expect_valid(w, Model{}, r, std::nullopt, name);
  }
  if (seen == 0) GTEST_SKIP() << "../shared/worlds/becker absent";
}

}  // namespace
}  // namespace tilt
