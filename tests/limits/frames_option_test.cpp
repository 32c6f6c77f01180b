// `render --frames` values (cli::parse_frames_every, moved out of cmd_render.cpp so that
// fuzz_options reaches it): every accepted form, the "about eight frames" rule of auto, and
// the rejected forms with their one error line.
#include <gtest/gtest.h>

#include <string>

#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"

namespace {

using tilt::cli::parse_frames_every;

TEST(FramesOption, AcceptedForms) {
  EXPECT_EQ(parse_frames_every("every:1", 100), 1u);
  EXPECT_EQ(parse_frames_every("every:25", 100), 25u);
  EXPECT_EQ(parse_frames_every("every:007", 100), 7u);
  EXPECT_EQ(parse_frames_every("every:999999999", 5), 999999999u);
  EXPECT_EQ(parse_frames_every("all", 100), 1u);
  EXPECT_EQ(parse_frames_every("ends", 100), 0u);
}

TEST(FramesOption, AutoGivesAboutEightFrames) {
  EXPECT_EQ(parse_frames_every("auto", 0), 1u);
  EXPECT_EQ(parse_frames_every("auto", 8), 1u);
  EXPECT_EQ(parse_frames_every("auto", 9), 2u);
  EXPECT_EQ(parse_frames_every("auto", 16), 2u);
  EXPECT_EQ(parse_frames_every("auto", 17), 3u);
  for (std::size_t n = 9; n < 2000; ++n) {
    const auto every = parse_frames_every("auto", n);
    EXPECT_GE(every * 8, n) << n;      // at most 8 steps after the start ...
    EXPECT_LT((every - 1) * 8, n) << n;  // ... and the smallest such step
  }
}

TEST(FramesOption, RejectedForms) {
  for (const std::string bad : {"", "every:", "every:0", "every:000", "every:-3", "every:+3", "every:1x", "every: 2",
                                "every:1234567890", "Every:2", "auto ", "none", "every:2:3"}) {
    try {
      (void)parse_frames_every(bad, 50);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const tilt::InputError& e) {
      EXPECT_EQ(e.located(), "--frames: expected every:K (K >= 1), all, ends or auto, got '" + bad + "'") << bad;
    }
  }
}

}  // namespace
