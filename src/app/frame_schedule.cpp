#include "marionette/app/frame_schedule.hpp"

namespace marionette::app {

FrameSchedule::FrameSchedule(double frames_per_second, double first)
    : interval_(frames_per_second > 0.0 ? 1.0 / frames_per_second : 0.0), due_(first) {}

double FrameSchedule::wait(double end) {
  if (interval_ <= 0.0) return 0.0;
  due_ += interval_;
  if (end - due_ > kCatchUpFrames * interval_) due_ = end;  // too far behind to make up
  return due_ > end ? due_ - end : 0.0;
}

}  // namespace marionette::app
