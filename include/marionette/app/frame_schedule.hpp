// When the window's next frame is due, for a frame-rate limit. Frames keep to a schedule of one
// interval apart from the first: a frame's wait ends where the schedule says, not an interval
// after the frame ended (which would lose the sleep's overshoot every frame). A frame that ends
// late, as when this machine pauses the process for tens of milliseconds, is made up by the next
// frames not waiting until they are back on the schedule, so the rate holds; a frame later than
// kCatchUpFrames intervals (a minimised window, a debugger) starts the schedule anew instead of
// being followed by a burst.
#pragma once

namespace marionette::app {

class FrameSchedule {
 public:
  // Frames a late frame may be behind the schedule and still be made up (a quarter of a second
  // at 60 fps: this machine's pauses last up to about that).
  static constexpr double kCatchUpFrames = 15.0;

  // frames_per_second <= 0: no limit (wait() is always 0). first: when the first frame starts,
  // seconds.
  FrameSchedule(double frames_per_second, double first);

  // A frame ended at `end` (seconds): how long to wait before the next one starts, seconds.
  double wait(double end);
  // Starts the schedule anew at `now` (after a pause with no frames, such as a minimised window).
  void restart(double now) { due_ = now; }

 private:
  double interval_ = 0.0;  // seconds; 0: no limit
  double due_ = 0.0;       // when the next frame is due to start
};

}  // namespace marionette::app
