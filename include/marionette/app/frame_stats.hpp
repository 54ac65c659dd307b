// Frame timing for the window's panel and its state file: the work time of each frame (input,
// update, draw, swap; not the wait for the next frame) and the rate frames are shown at.
#pragma once

#include <vector>

namespace marionette::app {

class FrameStats {
 public:
  // Frames in the panel's running average.
  static constexpr int kRecentFrames = 60;
  // Frames left out of summary() while the window settles (first frames build shaders, fonts).
  static constexpr int kWarmupFrames = 10;
  // Frames kept for summary() at most (about 4.6 hours at 60 fps).
  static constexpr std::size_t kMaxFrames = 1000000;

  // One frame: its work time and the time it started, and of the work the update's (IK steps or
  // animation) and the drawing's (scene and panel), seconds.
  void add(double work_seconds, double start_seconds, double update_seconds = 0.0,
           double draw_seconds = 0.0);

  int frames() const { return static_cast<int>(work_.size()); }
  // Mean work time over the last kRecentFrames frames, milliseconds (0 before the first frame).
  double recent_work_ms() const;
  // The same for the update and the drawing.
  double recent_update_ms() const;
  double recent_draw_ms() const;
  // Frames per second over the last kRecentFrames frame starts (0 before the second frame).
  double recent_fps() const;

  struct Summary {
    int frames = 0;  // frames summarised (after the warm-up)
    double mean_ms = 0.0, median_ms = 0.0, p95_ms = 0.0, max_ms = 0.0;
    double mean_update_ms = 0.0, mean_draw_ms = 0.0;
    double fps = 0.0;  // frames shown per second over the summarised frames
    // The fewest frames started in any one second of the summarised frames (a second starting at
    // a frame's start, and ending before the last frame did); 0 when they span less than a second.
    int worst_second_frames = 0;
  };
  Summary summary() const;

 private:
  static double recent_mean_ms(const std::vector<double>& seconds);
  std::vector<double> work_, start_, update_, draw_;  // seconds
};

}  // namespace marionette::app
