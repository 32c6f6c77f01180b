// The hand-drawn Fig. 3 instances (instances/impossible/): the verdicts, reasons, witnesses
// and exhausted-set sizes listed in instances/impossible/README.md.
#include <gtest/gtest.h>


#include "checkers/plan_validator.hpp"
#include "tilt/analysis/verdict.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::analysis {
namespace {

std::string instance(const std::string& name) {
  return std::string(TILT_SOURCE_DIR) + "/instances/impossible/" + name;
}

struct Expect {
  const char* file;
  MoveKind move;
  ParticleSize size;
  Verdict verdict;
  Reason reason;
  std::uint64_t configurations;  // expected exhausted-set size (0 = not checked)
};

TEST(Fig3Instances, VerdictsMatchTheReadme) {
  using enum MoveKind;
  using enum ParticleSize;
  const std::vector<Expect> table = {
      {"fig3a_disconnected.tilt", Discrete, Small, Verdict::NotCollectable, Reason::Disconnected, 0},
      {"fig3a_disconnected.tilt", Maximal, Small, Verdict::NotCollectable, Reason::Disconnected, 0},
      {"fig3a_disconnected.tilt", Discrete, Large, Verdict::NotCollectable, Reason::Disconnected, 0},
      {"fig3a_disconnected.tilt", Maximal, Large, Verdict::NotCollectable, Reason::Disconnected, 0},
      {"fig3b_bottles.tilt", Maximal, Small, Verdict::NotCollectable, Reason::Trapped, 0},
      {"fig3b_bottles.tilt", Discrete, Small, Verdict::Collectable, Reason::DiscreteConnected, 0},
      {"fig3b_bottles.tilt", Maximal, Large, Verdict::NotCollectable, Reason::Exhausted, 6},
      {"fig3b_bottles.tilt", Discrete, Large, Verdict::Collectable, Reason::Found, 0},
      {"fig3b_bottles_full.tilt", Maximal, Small, Verdict::NotCollectable, Reason::Trapped, 0},
      {"fig3b_bottles_full.tilt", Discrete, Small, Verdict::Collectable, Reason::DiscreteConnected, 0},
      {"fig3d_large.tilt", Maximal, Large, Verdict::NotCollectable, Reason::Exhausted, 7},
      {"fig3d_large.tilt", Discrete, Large, Verdict::Collectable, Reason::Found, 0},
      {"fig3d_large.tilt", Discrete, Small, Verdict::Collectable, Reason::DiscreteConnected, 0},
      {"fig3d_large.tilt", Maximal, Small, Verdict::Collectable, Reason::AllPairsMergeable, 0},
  };
  for (const auto& e : table) {
    const World w = io::read_world(instance(e.file));
    const Model model{e.move, e.size, false};
    const Analysis a = analyze(w, model, Limits{});
    const std::string where = std::string(e.file) + " " + std::string(to_string(e.move)) + "/" +
                              std::string(to_string(e.size));
    EXPECT_EQ(a.verdict, e.verdict) << where;
    EXPECT_EQ(a.reason, e.reason) << where << ": " << a.explanation;
    if (e.configurations) EXPECT_EQ(a.facts.configurations, e.configurations) << where;
    if (a.plan) EXPECT_TRUE(checkers::validate(w, model, *a.plan, Goal{}).ok) << where;
  }
  // The bottles' witnesses are exactly the two chambers' corner sets.
  const World w = io::read_world(instance("fig3b_bottles.tilt"));
  const Analysis a = analyze(w, Model{MoveKind::Maximal, ParticleSize::Small, false}, Limits{});
  ASSERT_EQ(a.witness_regions.size(), 2u);
  auto cells = [&](std::initializer_list<std::pair<int, int>> xy) {
    std::vector<std::int32_t> out;
    for (auto [x, y] : xy) out.push_back(w.index(x, y));
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(a.witness_regions[0], cells({{2, 3}, {4, 3}, {2, 5}, {4, 5}}));
  EXPECT_EQ(a.witness_regions[1], cells({{8, 3}, {10, 3}, {8, 5}, {10, 5}}));
  EXPECT_EQ(a.witness_cells, (std::vector<std::int32_t>{w.index(2, 5), w.index(10, 5)}));
}

}  // namespace
}  // namespace tilt::analysis
