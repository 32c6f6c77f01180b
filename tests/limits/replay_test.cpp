// Independent replay: every command that prints a plan (collect, smt, reduce) says
// `verified: true`, and that answer comes from the checkers: a plan corrupted on purpose
// (one letter flipped) is rejected by checkers::validate, and `simulate --json` on the
// corrupted plan says collected false while the original says true.
#include "checkers/plan_validator.hpp"
#include "limits/limits_support.hpp"
#include "tilt/core/direction.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::test::limits {
namespace {

TEST(Replay, EveryPlanPrintingCommandSaysVerified) {
  for (const char* a : {"bfs", "exact", "greedy", "beam", "collect_ab"}) {
    const auto r = tiltlab({"collect", small_room(), "--algorithm", a, "--json"});
    ASSERT_EQ(r.exit_code, 0) << a << r.err;
    EXPECT_EQ(json_of(r)["verified"], true) << a;
  }
  const auto s = tiltlab({"smt", small_room(), "--max-horizon", "8", "--json"});
  ASSERT_EQ(s.exit_code, 10) << s.out << s.err;
  EXPECT_EQ(json_of(s)["verified"], true);
  const auto cnf = write_file("replay.cnf", "p cnf 2 2\n1 2 0\n-1 2 0\n");
  const auto red = tiltlab({"reduce", cnf, "-o", (scratch() / "replay.tilt").string(), "--assignment", "-1 2",
                            "--json"});
  ASSERT_EQ(red.exit_code, 0) << red.err;
  EXPECT_EQ(json_of(red)["verified"], true);
}

TEST(Replay, CorruptedPlanIsRejected) {
  const auto r = tiltlab({"collect", small_room(), "--algorithm", "exact", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string plan_text = json_of(r)["plan"];
  ASSERT_FALSE(plan_text.empty());
  const World w = io::read_world(small_room());
  const Model model{MoveKind::Discrete, ParticleSize::Small, false};
  const Goal goal{};
  const Plan plan = parse_plan(plan_text, 2);
  ASSERT_TRUE(checkers::validate(w, model, plan, goal).ok);
  // Flip letters until one corruption no longer collects (the plan is optimal, so dropping
  // its effect at some step must break it); every flip is checked both ways.
  int rejected = 0;
  for (std::size_t i = 0; i < plan_text.size(); ++i)
    for (char c : std::string("udlr")) {
      if (c == plan_text[i]) continue;
      std::string bad = plan_text;
      bad[i] = c;
      const auto v = checkers::validate(w, model, parse_plan(bad, 2), goal);
      const auto sim = tiltlab({"simulate", small_room(), "--moves", bad, "--json"});
      ASSERT_EQ(sim.exit_code, 0) << sim.err;
      EXPECT_EQ(json_of(sim)["collected"].get<bool>(), v.ok) << bad;
      if (!v.ok) {
        ++rejected;
        EXPECT_FALSE(v.reason.empty());
      }
    }
  EXPECT_GT(rejected, 0) << "no single-letter corruption of " << plan_text << " was rejected";
  const auto good = tiltlab({"simulate", small_room(), "--moves", plan_text, "--json"});
  EXPECT_EQ(json_of(good)["collected"], true);
}

}  // namespace
}  // namespace tilt::test::limits
