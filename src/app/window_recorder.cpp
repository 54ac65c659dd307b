// The posing window's recorder (V): the scene read back from the framebuffer every frame while
// the session records, into an MP4 through media's video encoder, else into numbered PNG frames.
#include "window_recorder.hpp"

#include <algorithm>
#include <chrono>
#include <string>

#include "marionette/media/image.hpp"
#include "marionette/render/framebuffer.hpp"

namespace marionette::app {

void WindowRecorder::frame(PosingSession& session, int width, int height) {
  poll(session);
  if (!session.recording()) {
    finish(session);
    return;
  }
  if (!started_) start(session, width, height);
  if (!session.recording()) return;
  const media::Image image = render::read_framebuffer(width, height);
  if (video_) {
    // the video keeps its first size: a resized window's frames are cropped or padded
    std::vector<std::uint8_t>& rgb = scratch_;
    rgb.assign(static_cast<std::size_t>(video_width_) * video_height_ * 3, 0);
    const int w = std::min(video_width_, image.width), h = std::min(video_height_, image.height);
    for (int y = 0; y < h; ++y)
      std::copy_n(image.rgb.data() + static_cast<std::size_t>(y) * image.width * 3, w * 3,
                  rgb.data() + static_cast<std::size_t>(y) * video_width_ * 3);
    Result<void> added = video_->add_frame(rgb);
    if (!added) {
      video_.reset();
      session.recording_failed(added.error());
      started_ = false;
      return;
    }
    session.next_frame_path();  // counts the frame
    return;
  }
  Result<void> written = media::write_png(image, session.next_frame_path());
  if (!written) {
    session.recording_failed(written.error());
    started_ = false;
  }
}

void WindowRecorder::finish(PosingSession& session) {
  if (!started_) return;
  started_ = false;
  if (!video_) {
    if (session.recording()) session.toggle_recording();
    return;
  }
  if (session.recording()) session.toggle_recording();
  wait(session);  // one finishing at a time
  finishing_path_ = video_->path();
  finishing_frames_ = video_->frames();
  finishing_ =
      std::async(std::launch::async, [video = std::move(video_)] { return video->finish(); });
}

void WindowRecorder::poll(PosingSession& session, bool block) {
  if (!finishing_.valid()) return;
  if (!block && finishing_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  const Result<void> done = finishing_.get();
  if (!done)
    session.recording_failed(done.error());
  else
    session.set_info("recorded " + std::to_string(finishing_frames_) + " frames to " +
                     finishing_path_.string());
}

void WindowRecorder::start(PosingSession& session, int width, int height) {
  started_ = true;
  if (!program_on_path("ffmpeg")) {
    session.set_info("recording PNG frames to " + session.recording_dir().string() +
                     " (no ffmpeg for an MP4)");
    return;
  }
  VideoSettings settings;
  settings.width = std::max(VideoEncoder::kMinSide, width & ~1);  // yuv420p: even sides
  settings.height = std::max(VideoEncoder::kMinSide, height & ~1);
  settings.fps = kRecordingFps;
  const std::filesystem::path path = session.recording_dir() / "recording.mp4";
  Result<std::unique_ptr<VideoEncoder>> opened = VideoEncoder::open(path, settings);
  if (!opened) {
    session.set_info("recording PNG frames (no MP4: " + opened.error() + ")");
    return;
  }
  video_ = std::move(opened).value();
  video_width_ = settings.width;
  video_height_ = settings.height;
  session.set_info("recording " + path.string() + " (V stops)");
}

}  // namespace marionette::app
