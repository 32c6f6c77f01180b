// The questions moved out of the program, driven through the library without it (issue 17):
// smt::solve against the paper BFS's optimum on random small worlds and its request checks,
// checkers::simulate against a direct engine replay, choose_model's defaults, check bounds /
// worst, info's JSON, and the paper experiment's refusals.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <functional>

#include "checkers/check_questions.hpp"
#include "support/test_support.hpp"
#include "checkers/simulation.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/model_choice.hpp"
#include "tilt/experiments/child_pool.hpp"
#include "tilt/experiments/paper.hpp"
#include "tilt/experiments/unit_sweep.hpp"
#include "tilt/generate/polyomino.hpp"
#include "tilt/geometry/world_info.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/plan/bfs.hpp"
#include "tilt/smt/question.hpp"

namespace tilt {
namespace {

// A 3 x 2 room: particles at (2,1) and (2,2), targets at (1,2) and (2,2).
World room(const std::string& header = "") { return io::parse_tilt(header + "#####\n#.o.#\n#T*.#\n#####\n", "room"); }

using test::input_error_file;

TEST(SmtQuestion, FindsTheBfsOptimumOnRandomWorlds) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const World w = generate::random_polyomino(7 + static_cast<int>(seed), seed);
    const Engine e(w, Model{});
    const auto bfs = plan::paper_bfs(e, e.start(), Limits{});
    ASSERT_EQ(bfs.status, plan::Status::Found);
    smt::SmtRequest q;
    q.max_horizon = 40;
    const auto r = smt::solve(w, Model{}, q, Budget(), "poly");
    ASSERT_EQ(r.answer.status, smt::SmtStatus::Found) << "seed " << seed;
    EXPECT_EQ(r.answer.plan.size(), bfs.plan.size()) << "seed " << seed;
    EXPECT_TRUE(r.verified);
    const auto j = smt::to_json(r);
    EXPECT_EQ(j["answer"], "yes");
    EXPECT_EQ(j["length"], bfs.plan.size());
    EXPECT_EQ(j["lower_bound"], bfs.plan.size());
    EXPECT_EQ(j["particle_count"], w.particles().size());
  }
  // A horizon below the optimum: a proof that none exists that short.
  smt::SmtRequest q;
  q.max_horizon = 0;
  const auto r = smt::solve(room(), Model{}, q, Budget(), "room");
  EXPECT_EQ(r.answer.status, smt::SmtStatus::NoneWithinHorizon);
  EXPECT_EQ(smt::to_json(r)["answer"], "no");
}

TEST(SmtQuestion, ChecksTheRequestAgainstTheWorld) {
  const World w = room();
  const auto solve = [&](const smt::SmtRequest& q) { (void)smt::solve(w, Model{}, q, Budget(), "room"); };
  smt::SmtRequest q;
  q.goal = GoalKind::Deliver;
  q.cell = w.index(1, 1, 0);
  EXPECT_EQ(input_error_file([&] { solve(q); }), "--cell");
  q = {};
  q.goal = GoalKind::Occupy;
  EXPECT_EQ(input_error_file([&] { solve(q); }), "--cell");
  q = {};
  q.goal = GoalKind::Deliver;
  EXPECT_EQ(input_error_file([&] { solve(q); }), "room");  // no designated particle
  q.particle = w.index(1, 1, 0);                          // a free cell without a particle
  EXPECT_EQ(input_error_file([&] { solve(q); }), "--particle");
  q = {};
  q.particle = w.index(2, 1, 0);
  EXPECT_EQ(input_error_file([&] { solve(q); }), "--particle");  // not a deliver goal
  q = {};
  q.goal = GoalKind::Reach;
  EXPECT_EQ(input_error_file([&] { solve(q); }), "--target-config");
  const World other = io::parse_tilt("####\n#o.#\n####\n", "small");
  q.target = &other;
  q.target_name = "small";
  EXPECT_EQ(input_error_file([&] { solve(q); }), "small");
  // Delivering the particle at (2,1) to a target: one move down onto (2,2).
  q = {};
  q.goal = GoalKind::Deliver;
  q.particle = w.index(2, 1, 0);
  const auto r = smt::solve(w, Model{}, q, Budget(), "room");
  ASSERT_EQ(r.answer.status, smt::SmtStatus::Found);
  EXPECT_EQ(r.answer.plan.size(), 1u);
}

TEST(SimulateQuestion, AgreesWithADirectReplay) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const World w = generate::random_polyomino(20, seed);
    for (const Model m : {Model{}, Model{MoveKind::Maximal, ParticleSize::Small, false},
                          Model{MoveKind::Discrete, ParticleSize::Large, false}}) {
      const Plan plan = parse_plan("ulldrrudlu", 2, "plan");
      const auto s = checkers::simulate(w, m, plan, checkers::CrossCheck::Always);
      const Engine e(w, m);
      Bitset c = e.start();
      e.apply(c, plan);
      std::vector<std::int32_t> cells;
      c.for_each([&](std::size_t i) { cells.push_back(static_cast<std::int32_t>(i)); });
      EXPECT_EQ(s.final_cells, cells);
      EXPECT_EQ(s.collected, e.collected(c));
      EXPECT_TRUE(s.cross_checked);
      const auto j = checkers::to_json(s, w);
      EXPECT_EQ(j["unique"], cells.size());
      EXPECT_EQ(j["length"], plan.size());
      EXPECT_TRUE(j["designated_delivered"].is_null());
    }
  }
  const World w = room();
  EXPECT_FALSE(checkers::simulate(w, Model{}, {}, checkers::CrossCheck::Never).cross_checked);
}

TEST(ModelChoice, TheWorldsLineIsTheDefaultAndOptionsWin) {
  const World plain = room();
  EXPECT_EQ(choose_model(plain, {}), Model{});
  const World declared = room("; model maximal large non-sticky\n");
  const Model m = choose_model(declared, {});
  EXPECT_EQ(m.move, MoveKind::Maximal);
  EXPECT_EQ(m.size, ParticleSize::Large);
  EXPECT_FALSE(m.sticky);
  ModelChoice c;
  c.move = MoveKind::Discrete;
  c.sticky = true;
  const Model o = choose_model(declared, c);
  EXPECT_EQ(o.move, MoveKind::Discrete);
  EXPECT_EQ(o.size, ParticleSize::Large);
  EXPECT_TRUE(o.sticky);
  EXPECT_EQ(override_note(declared, {c.move, {}, {}}, "--model", "--particles", "--no-sticky"),
            "--model discrete overrides the world's '; model maximal large non-sticky'");
  EXPECT_EQ(override_note(plain, c, "--model", "--particles", "--no-sticky"), "");
  EXPECT_TRUE(choose_model(room("; model discrete large\n"), {}).sticky);
}

TEST(CheckQuestions, BoundsRefuseWhatCannotRunAndReportWhatRan) {
  checkers::SweepOptions s;
  s.checkers = {"bogus"};
  EXPECT_EQ(input_error_file([&] { (void)checkers::run_bounds(s); }), "--checker");
  s.checkers = {"theorem1_pair"};
  s.families = {"nope"};
  EXPECT_EQ(input_error_file([&] { (void)checkers::run_bounds(s); }), "--family");
  s.families = {};
  s.seeds = 1;
  s.min_size = 3;  // vascular, one of theorem1_pair's families, starts at 5
  s.max_size = 4;
  EXPECT_EQ(input_error_file([&] { (void)checkers::run_bounds(s); }), "--sizes");
  s.min_size = 5;
  s.max_size = 6;
  const auto reports = checkers::run_bounds(s);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_GT(reports[0].runs.size(), 0u);
  const auto j = checkers::bounds_json(reports, s);
  EXPECT_EQ(j["checkers"].size(), 1u);
  EXPECT_EQ(j["checkers"][0]["runs"], reports[0].runs.size());
  EXPECT_EQ(j["holds"], reports[0].holds);
}

TEST(CheckQuestions, WorstSweepsEverySide) {
  checkers::WorstOptions o;
  o.iterations = 20;
  EXPECT_EQ(input_error_file([&] { (void)checkers::run_worst(o, 3, 65); }), "--sizes");
  EXPECT_EQ(input_error_file([&] { (void)checkers::run_worst(o, 4, 3); }), "--sizes");
  const auto sweep = checkers::run_worst(o, 3, 4);
  ASSERT_EQ(sweep.rows.size(), 2u);
  EXPECT_EQ(sweep.rows[1].side, 4);
  const auto j = checkers::worst_json(sweep);
  ASSERT_EQ(j["worlds"].size(), 2u);
  EXPECT_EQ(j["worlds"][0]["n"], 9);
  EXPECT_EQ(j["worlds"][1]["commands"], sweep.rows[1].result.commands);
  EXPECT_EQ(j["objective"], "collect_ab");
  EXPECT_EQ(j["strategy"], "connect_to_first");
}

// Two child processes at once, as `--jobs 2` does.
const checkers::TaskMap two_children = [](std::size_t n, const std::function<std::string(std::size_t)>& work) {
  experiments::UnitOptions o;
  o.jobs = 2;
  return experiments::unit_map(o, "test", {})(n, work);
};

// Every field of a run, doubles to the last bit.
std::string describe(const checkers::BoundRun& r) {
  char nums[160];
  std::snprintf(nums, sizeof nums, "%a %a %a %a", r.x, r.observed, r.bound, r.ratio);
  return r.family + " " + std::to_string(r.size) + " " + std::to_string(r.seed) + " " + r.strategy + " " +
         std::to_string(r.width) + "x" + std::to_string(r.height) + " " + std::to_string(r.free_cells) + " " +
         std::to_string(r.particles) + " " + nums + " " + std::to_string(r.valid) + std::to_string(r.holds) + " " +
         r.status + " " + r.note + " " + r.world_tilt;
}

TEST(CheckQuestions, BoundsUnitsInChildrenGiveTheSameReports) {
  checkers::SweepOptions s;
  s.quick = true;
  const auto serial = checkers::run_bounds(s);
  const auto parallel = checkers::run_bounds(s, two_children);
  ASSERT_EQ(serial.size(), checkers::checker_names().size());
  ASSERT_EQ(parallel.size(), serial.size());
  std::size_t runs = 0;
  for (std::size_t k = 0; k < serial.size(); ++k) {
    ASSERT_EQ(parallel[k].runs.size(), serial[k].runs.size()) << serial[k].name;
    EXPECT_EQ(parallel[k].skipped, serial[k].skipped);
    EXPECT_EQ(parallel[k].note, serial[k].note);
    for (std::size_t i = 0; i < serial[k].runs.size(); ++i)
      EXPECT_EQ(describe(parallel[k].runs[i]), describe(serial[k].runs[i])) << serial[k].name << " run " << i;
    runs += serial[k].runs.size();
  }
  EXPECT_GT(runs, 1000u);  // the whole quick sweep, not an empty one
  EXPECT_EQ(checkers::bounds_json(parallel, s).dump(), checkers::bounds_json(serial, s).dump());
  // A size a family refuses is refused the same way from a child.
  s.checkers = {"theorem1_pair"};
  s.min_size = 3;
  s.max_size = 4;
  EXPECT_EQ(input_error_file([&] { (void)checkers::run_bounds(s, two_children); }), "--sizes");
}

TEST(CheckQuestions, UnitRunsSurviveTheirJson) {
  checkers::BoundUnitRuns u;
  checkers::BoundRun r;
  r.family = "comb";
  r.size = 7;
  r.seed = 3;
  r.x = 0.1;
  r.observed = 5;
  r.bound = 0;
  r.ratio = INFINITY;  // observed > 0 against a bound of 0
  r.note = "observed 5 > bound 0";
  r.world_tilt = "###\n#o#\n###\n";
  u.runs["theorem1_refined"].push_back(r);
  u.skipped["theorem3_swarm"] = 2;
  const auto back = checkers::unit_runs_from_json(nlohmann::json::parse(checkers::unit_runs_json(u).dump()));
  ASSERT_EQ(back.runs.at("theorem1_refined").size(), 1u);
  EXPECT_EQ(describe(back.runs.at("theorem1_refined")[0]), describe(r));
  EXPECT_EQ(back.skipped, u.skipped);
}

TEST(CheckQuestions, WorstSidesInChildrenGiveTheSameAnswer) {
  checkers::WorstOptions o;
  o.iterations = 150;
  o.seed = 7;
  const auto serial = checkers::run_worst(o, 3, 6);
  const auto parallel = checkers::run_worst(o, 3, 6, two_children);
  EXPECT_EQ(checkers::worst_json(parallel).dump(), checkers::worst_json(serial).dump());
  ASSERT_EQ(parallel.rows.size(), 4u);
  for (std::size_t k = 0; k < serial.rows.size(); ++k) {
    const auto &a = serial.rows[k].result, &b = parallel.rows[k].result;
    EXPECT_EQ(io::format_tilt(b.world), io::format_tilt(a.world));
    EXPECT_EQ(b.trace, a.trace);
    EXPECT_EQ(b.evaluations, a.evaluations);
    EXPECT_EQ(b.improvements, a.improvements);
  }
}

TEST(InfoQuestion, CountsTheRoom) {
  const auto j = geometry::info_json(room());
  EXPECT_EQ(j["free_cells"], 6);
  EXPECT_EQ(j["particle_count"], 2);
  EXPECT_EQ(j["targets"], 2);
  EXPECT_EQ(j["diameter"], 3);
  EXPECT_EQ(j["components"], 1);
  EXPECT_FALSE(j.contains("world"));
}

TEST(PaperExperiment, RefusesASharedFolderWithoutWorlds) {
  const auto dir = std::filesystem::temp_directory_path() / ("tiltlab_paper_" + std::to_string(::getpid()));
  experiments::PaperRequest q;
  q.out = (dir / "out").string();
  q.shared = dir.string();  // no worlds/ inside
  std::filesystem::create_directories(dir);
  EXPECT_EQ(input_error_file([&] { (void)experiments::run_paper(q, Budget()); }), "--shared");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));  // refused before anything was written
  std::filesystem::remove_all(dir);
}

TEST(PaperExperiment, RunsOnTheSharedMapsThroughTheLibrary) {
  // The quick experiment on ../shared's 21 maps, without the program.
  const auto shared = test::shared_path("worlds/becker");
  if (!shared) GTEST_SKIP() << "../shared/worlds/becker not present";
  const auto dir = std::filesystem::temp_directory_path() / ("tiltlab_paper_run_" + std::to_string(::getpid()));
  experiments::PaperRequest q;
  q.out = dir.string();
  q.shared = shared->parent_path().parent_path().string();
  q.quick = true;
  q.png = false;
  const auto r = experiments::run_paper(q, Budget());
  EXPECT_GT(r.runs, 21u);
  const auto& o = r.numbers["optimal_vs_greedy"];
  EXPECT_EQ(o["maps"], 21);
  for (const auto& [rule, ratio] : o["mean_ratio"].items()) EXPECT_GE(ratio.get<double>(), 1.0) << rule;
  EXPECT_GE(o["mean_ratio_best_greedy"].get<double>(), 1.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.md"));
  // Every optimum the paper gives is tiltlab's (columns 3 and 4 of the table; the paper's
  // BFS did not finish the largest maps, whose column 3 is empty).
  std::ifstream csv(dir / "optimal_vs_greedy.csv");
  std::string line;
  std::getline(csv, line);
  int rows = 0, compared = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 4u) << line;
    if (!f[2].empty()) {
      EXPECT_EQ(f[2], f[3]) << line;
      ++compared;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 21);
  EXPECT_GE(compared, 15);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tilt
