// The progress line: formatting, quiet by default off a terminal, drawing in Always mode.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tilt/core/progress.hpp"

using namespace tilt;

namespace {
std::string read_all(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string out;
  char buf[256];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  return out;
}
}  // namespace

TEST(Progress, CompactCounts) {
  EXPECT_EQ(compact_count(999), "999");
  EXPECT_EQ(compact_count(12345), "12.3k");
  EXPECT_EQ(compact_count(4.5e6), "4.5M");
  EXPECT_EQ(compact_count(2e9), "2.0G");
}

TEST(Progress, LineHasNodesDepthBoundsRate) {
  ProgressState s;
  s.nodes = 20000;
  s.depth = 7;
  s.lower = 5;
  s.upper = 9;
  s.note = "map 03";
  EXPECT_EQ(format_progress("exact", s, 2.0), "[exact] map 03 nodes 20.0k depth 7 bounds [5, 9] rate 10.0k/s 2.0s");
  s.lower.reset();
  EXPECT_NE(format_progress("exact", s, 2.0).find("bounds [?, 9]"), std::string::npos);
}

TEST(Progress, SilentWhenNotATerminalOrQuiet) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("x", Progress::Mode::Auto, f);  // a regular file is not a terminal
    EXPECT_FALSE(p.enabled());
    for (int i = 0; i < 1000; ++i) p.update(i, 1);
    EXPECT_EQ(p.state().nodes, 999u);
  }
  EXPECT_EQ(read_all(f), "");
  std::fclose(f);
  set_progress_quiet(true);
  EXPECT_TRUE(progress_quiet());
  Progress q("x", Progress::Mode::Auto, stderr);
  EXPECT_FALSE(q.enabled());
  set_progress_quiet(false);
}

TEST(Progress, AlwaysModeDrawsAndErases) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("bfs", Progress::Mode::Always, f, 1000.0);  // long interval: one draw only
    EXPECT_TRUE(p.enabled());
    for (int i = 1; i <= 500; ++i) p.update(static_cast<std::uint64_t>(i), 3, 2, 8);
  }
  std::string out = read_all(f);
  EXPECT_EQ(out.rfind("\r[bfs] nodes 1 depth 3 bounds [2, 8]", 0), 0u) << out;
  EXPECT_EQ(out.substr(out.size() - 4), "\r\x1b[K");  // erased at the end
  std::size_t draws = 0;
  for (std::size_t p = out.find("[bfs]"); p != std::string::npos; p = out.find("[bfs]", p + 1)) ++draws;
  EXPECT_EQ(draws, 1u);
  std::fclose(f);
}

TEST(Progress, SweepLineHasDoneTotalFailuresAndTimeLeft) {
  ProgressState s;
  s.nodes = 21;
  s.total = 84;
  s.failed = 2;
  EXPECT_EQ(format_progress("bench", s, 30.0), "[bench] 21/84 done (25%), 2 failed, ETA 1m30s, 30.0s");
  s.nodes = 84;
  EXPECT_EQ(format_progress("bench", s, 30.0), "[bench] 84/84 done (100%), 2 failed, 30.0s");  // nothing left
}

TEST(Progress, LinesModeWritesPlainLinesOffATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("bench", Progress::Mode::Lines, f, 0.0);
    EXPECT_TRUE(p.enabled());
    ProgressState s;
    s.total = 4;
    for (std::uint64_t i = 1; i <= 2; ++i) {
      s.nodes = i;
      p.update(s);
      p.draw();
    }
  }
  const std::string out = read_all(f);
  EXPECT_EQ(out.find('\r'), std::string::npos) << out;  // no in-place redraws, no erasing
  EXPECT_NE(out.find("[bench] 2/4 done (50%), 0 failed"), std::string::npos) << out;
  EXPECT_EQ(out.back(), '\n');
  std::fclose(f);
}
