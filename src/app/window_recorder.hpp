// The posing window's recorder (V): every frame of the scene, while the session records, into an
// MP4 through media's video encoder (ffmpeg) when it is installed, else numbered PNG frames.
#pragma once

#include <cstdint>
#include <filesystem>
#include <future>
#include <memory>
#include <vector>

#include "marionette/media/video_encoder.hpp"
#include "marionette/numerics/result.hpp"
#include "marionette/session/posing_session.hpp"

namespace marionette::app {

// While recording (V) every frame advances the session by this much, so the frames make a video
// of this rate however long each takes to draw and write, frames per second.
constexpr int kRecordingFps = 30;

// V's output: an MP4 through ffmpeg when it is installed, else numbered PNG frames.
class WindowRecorder {
 public:
  // Called every frame after the scene is drawn (before the panel: the video shows the scene).
  void frame(PosingSession& session, int width, int height);

  // Ends a recording (V again, or the window closing). ffmpeg encodes the last frames and the
  // video moves to its final name in the background, so the window does not stall meanwhile;
  // poll() reports the outcome when it is there.
  void finish(PosingSession& session);

  // Reports a finished video in the panel; with `block`, waits for it first.
  void poll(PosingSession& session, bool block = false);
  void wait(PosingSession& session) { poll(session, /*block=*/true); }

 private:
  void start(PosingSession& session, int width, int height);

  bool started_ = false;
  std::unique_ptr<VideoEncoder> video_;
  int video_width_ = 0, video_height_ = 0;
  std::future<Result<void>> finishing_;  // the last video's finish(), in the background
  std::filesystem::path finishing_path_;
  int finishing_frames_ = 0;
  std::vector<std::uint8_t> scratch_;
};

}  // namespace marionette::app
