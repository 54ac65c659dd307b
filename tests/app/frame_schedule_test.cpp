#include "marionette/app/frame_schedule.hpp"

#include <gtest/gtest.h>

namespace marionette::app {
namespace {

constexpr double kInterval = 1.0 / 50.0;  // 50 frames per second: 20 ms

TEST(FrameSchedule, NoLimitNeverWaits) {
  FrameSchedule s(0.0, 0.0);
  EXPECT_EQ(s.wait(0.001), 0.0);
  EXPECT_EQ(s.wait(5.0), 0.0);
}

TEST(FrameSchedule, AFastFrameWaitsForItsSlot) {
  FrameSchedule s(50.0, 1.0);
  EXPECT_NEAR(s.wait(1.005), kInterval - 0.005, 1e-12);
  // the sleep overshot by 3 ms: the next frame starts at 1.023 and still ends on the schedule
  EXPECT_NEAR(s.wait(1.030), 2 * kInterval - 0.030, 1e-12);
}

TEST(FrameSchedule, ALateFrameIsMadeUpByTheNextOnes) {
  FrameSchedule s(50.0, 0.0);
  // a 50 ms pause in the first frame: 30 ms behind, so the next frames do not wait
  EXPECT_EQ(s.wait(0.050), 0.0);
  EXPECT_EQ(s.wait(0.055), 0.0);                     // due at 0.040
  EXPECT_NEAR(s.wait(0.058), 0.060 - 0.058, 1e-12);  // back on the schedule
  // three frames in 60 ms, as if the pause had not happened
}

TEST(FrameSchedule, AFrameFarBehindStartsTheScheduleAnew) {
  FrameSchedule s(50.0, 0.0);
  const double end = (FrameSchedule::kCatchUpFrames + 2) * kInterval;
  EXPECT_EQ(s.wait(end), 0.0);
  // no burst: the next frame keeps a whole interval after the late one
  EXPECT_NEAR(s.wait(end + 0.004), kInterval - 0.004, 1e-12);
}

TEST(FrameSchedule, RestartAfterAPause) {
  FrameSchedule s(50.0, 0.0);
  s.restart(10.0);
  EXPECT_NEAR(s.wait(10.002), kInterval - 0.002, 1e-12);
}

}  // namespace
}  // namespace marionette::app
