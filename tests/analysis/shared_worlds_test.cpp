// Verdicts on the real worlds of ../shared/worlds (every free cell holds a particle), all
// four models: every verdict that finishes within the limits is checked — plans by the
// independent validator, the component count against the io library's summary, trapped
// witnesses by an independent forward closure of the two witness cells (disjoint reachable
// sets), and the discrete-moves theorem (Theorem 1, decided at once) against the pair graph
// on every connected world where the pair graph fits.
// Skipped cleanly when ../shared is absent. Built twice: the default executable checks the
// small worlds (.map files up to 10 kB), test_analysis_long (CTest label `long`) the big
// ones (warehouse, Boston, bootybay, maze512, leaf).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "checkers/plan_validator.hpp"
#include "support/test_support.hpp"
#include "tilt/analysis/verdict.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/io/world_io.hpp"
#include "tilt/io/world_summary.hpp"

namespace tilt::analysis {
namespace {

// Cells a lone small particle can reach from `c` (forward closure with the engine).
std::set<std::int32_t> closure(const Engine& e, std::int32_t c) {
  std::set<std::int32_t> seen{c};
  std::vector<std::int32_t> stack{c};
  Bitset none(static_cast<std::size_t>(e.world().grid_size()));
  while (!stack.empty()) {
    const auto x = stack.back();
    stack.pop_back();
    for (auto d : e.world().directions()) {
      const auto y = e.track(none, x, d);
      if (seen.insert(y).second) stack.push_back(y);
    }
  }
  return seen;
}

void check_world(const std::filesystem::path& path, double seconds) {
  const World w = io::read_world(path.string());
  const auto summary = io::summarize(w, 1);
  for (auto size : {ParticleSize::Small, ParticleSize::Large})
    for (auto move : {MoveKind::Discrete, MoveKind::Maximal}) {
      const Model model{move, size, false};
      Limits limits;
      limits.max_seconds = seconds;
      limits.max_memory_mb = 1024;
      limits.max_nodes = 20000;
      const Analysis a = analyze(w, model, limits);
      const std::string where = path.filename().string() + " " + std::string(to_string(move)) + "/" +
                                std::string(to_string(size)) + " " + std::string(to_string(a.reason));
      if (a.plan) {
        const auto v = checkers::validate(w, model, *a.plan, Goal{});
        EXPECT_TRUE(v.ok) << where << ": " << v.reason;
      }
      EXPECT_EQ(a.facts.components, summary.components) << where;
      if (a.reason == Reason::Disconnected) EXPECT_GT(summary.components, 1) << where;
      if (summary.components == 1 && size == ParticleSize::Small && move == MoveKind::Discrete) {
        // Theorem 1 decides at once; where the pair graph fits, it must prove the same.
        EXPECT_EQ(a.verdict, Verdict::Collectable) << where;
        EXPECT_EQ(a.reason, Reason::DiscreteConnected) << where;
        const Analysis b = analyze(w, model, limits, AnalyzeOptions{.theory_first = false});
        if (b.facts.pair_graph_built) {
          EXPECT_EQ(b.reason, Reason::AllPairsMergeable) << where;
        }
      }
      if (a.reason == Reason::Trapped || a.reason == Reason::UnmergeablePair) {
        ASSERT_EQ(a.witness_cells.size(), 2u) << where;
        const Engine e(w, model);
        const auto r0 = closure(e, a.witness_cells[0]), r1 = closure(e, a.witness_cells[1]);
        if (a.reason == Reason::Trapped) {
          // Trapped particles have disjoint reachable sets.
          for (auto c : r0) EXPECT_FALSE(r1.count(c)) << where;
        }
      }
      std::cout << "[ world    ] " << where << " -> " << to_string(a.verdict) << " (" << a.facts.seconds
                << " s)\n";
    }
}

std::vector<std::filesystem::path> shared_worlds(bool big) {
  std::vector<std::filesystem::path> out;
  for (const char* dir : {"worlds/becker", "worlds/movingai", "worlds/leaf"}) {
    const auto p = test::shared_path(dir);
    if (!p) continue;
    for (const auto& f : std::filesystem::directory_iterator(*p)) {
      if (f.path().extension() != ".map") continue;
      const bool is_big = std::filesystem::file_size(f.path()) > 10000;
      if (is_big == big) out.push_back(f.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

#if !TILT_ANALYSIS_LONG
TEST(SharedWorlds, SmallWorldVerdicts) {
  const auto worlds = shared_worlds(false);
  if (worlds.empty()) GTEST_SKIP() << "../shared/worlds not found";
  for (const auto& p : worlds) check_world(p, 1.0);
}

#else
TEST(SharedWorlds, BigWorldVerdicts) {
  const auto worlds = shared_worlds(true);
  if (worlds.empty()) GTEST_SKIP() << "../shared/worlds not found";
  for (const auto& p : worlds) check_world(p, 30.0);
}
#endif

}  // namespace
}  // namespace tilt::analysis
