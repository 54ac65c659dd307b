#include "marionette/app/frame_stats.hpp"

#include <gtest/gtest.h>

namespace marionette::app {
namespace {

TEST(FrameStats, EmptyAndRecent) {
  FrameStats s;
  EXPECT_EQ(s.recent_work_ms(), 0.0);
  EXPECT_EQ(s.recent_fps(), 0.0);
  EXPECT_EQ(s.summary().frames, 0);
  // 100 frames at 50 per second, each 2 ms of work
  for (int i = 0; i < 100; ++i) s.add(0.002, i * 0.02);
  EXPECT_EQ(s.frames(), 100);
  EXPECT_NEAR(s.recent_work_ms(), 2.0, 1e-12);
  EXPECT_NEAR(s.recent_fps(), 50.0, 1e-9);
}

TEST(FrameStats, SummaryLeavesOutTheWarmupAndSortsOutliers) {
  FrameStats s;
  for (int i = 0; i < FrameStats::kWarmupFrames; ++i) s.add(1.0, i);  // slow first frames
  const int start = FrameStats::kWarmupFrames;
  for (int i = 0; i < 100; ++i) s.add(i == 50 ? 0.030 : 0.004, start + i * 0.0125);
  const FrameStats::Summary sum = s.summary();
  EXPECT_EQ(sum.frames, 100);
  EXPECT_NEAR(sum.mean_ms, (99 * 4.0 + 30.0) / 100, 1e-9);
  EXPECT_NEAR(sum.median_ms, 4.0, 1e-9);
  EXPECT_NEAR(sum.p95_ms, 4.0, 1e-9);
  EXPECT_NEAR(sum.max_ms, 30.0, 1e-9);
  EXPECT_NEAR(sum.fps, 80.0, 1e-6);
}

TEST(FrameStats, TheWorkIsSplitIntoUpdateAndDraw) {
  FrameStats s;
  for (int i = 0; i < FrameStats::kWarmupFrames; ++i) s.add(1.0, i, 0.5, 0.5);
  const int start = FrameStats::kWarmupFrames;
  for (int i = 0; i < 100; ++i) s.add(0.010, start + i * 0.0125, 0.001, 0.008);
  EXPECT_NEAR(s.recent_update_ms(), 1.0, 1e-9);
  EXPECT_NEAR(s.recent_draw_ms(), 8.0, 1e-9);
  const FrameStats::Summary sum = s.summary();
  EXPECT_NEAR(sum.mean_update_ms, 1.0, 1e-9);  // the warm-up's slow frames left out
  EXPECT_NEAR(sum.mean_draw_ms, 8.0, 1e-9);
}

TEST(FrameStats, TheWorstSecondCountsTheFramesOfItsSlowestSecond) {
  FrameStats s;
  for (int i = 0; i < FrameStats::kWarmupFrames; ++i) s.add(1.0, i);
  // 3 s at 64 frames per second (times exact in binary), but no frame for the 25 from the 64th
  const double start = FrameStats::kWarmupFrames;
  for (int i = 0; i < 3 * 64; ++i)
    if (i < 64 || i >= 64 + 25) s.add(0.005, start + i / 64.0);
  const FrameStats::Summary sum = s.summary();
  EXPECT_EQ(sum.frames, 3 * 64 - 25);
  EXPECT_NEAR(sum.fps, (sum.frames - 1) / (3.0 - 1.0 / 64), 1e-9);
  // the seconds that hold the whole gap have 64 - 25 frames
  EXPECT_EQ(sum.worst_second_frames, 64 - 25);
}

TEST(FrameStats, NoWorstSecondInARunShorterThanASecond) {
  FrameStats s;
  for (int i = 0; i < FrameStats::kWarmupFrames + 50; ++i) s.add(0.005, i * 0.01);
  EXPECT_EQ(s.summary().worst_second_frames, 0);
}

}  // namespace
}  // namespace marionette::app
