// VideoEncoder: H.264 MP4 files from raw RGB frames, by piping them to an `ffmpeg` process.
//
// No OpenGL, no window system: the posing window (its V key) and `marionette record` (OSMesa)
// both hand it frames they read back. The command it runs is
//   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - [-vf vflip] -c:v libx264 -preset P
//          -crf C -pix_fmt yuv420p -movflags +faststart -f mp4 TEMP
// where TEMP is a hidden file next to the final path; finish() renames TEMP over the final path
// only when ffmpeg exited with 0 and printed nothing (it runs at -loglevel error, and some write
// errors do not change its exit status), so the final name never holds a half-written video.
// What ffmpeg prints goes to a log file beside TEMP, whose last line becomes the error.
//
// Frames are width x height x 3 bytes, rows top first (media::Image's layout) unless the
// encoder was opened with bottom_up (glReadPixels / OSMesa row order), which makes ffmpeg flip
// them. POSIX only (posix_spawn, pipes).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "marionette/numerics/result.hpp"

namespace marionette {

struct VideoSettings {
  int width = 800;   // pixels; H.264 with yuv420p needs even sides
  int height = 600;  // pixels
  int fps = 30;      // frames per second
  int crf = 20;      // x264 constant rate factor: 0 lossless .. 51 worst; 18-23 is good
  // x264 speed preset: "veryfast" keeps up with rendering on two cores; "slow" gives smaller files
  std::string preset = "veryfast";
  bool bottom_up = false;         // rows arrive bottom first
  std::string ffmpeg = "ffmpeg";  // the program, looked up on PATH unless it contains a '/'
};

class VideoEncoder {
 public:
  // Frame sides allowed, pixels (even, as yuv420p needs).
  static constexpr int kMinSide = 16;
  static constexpr int kMaxSide = 8192;
  static constexpr int kMaxFps = 240;

  // Starts ffmpeg writing to a temporary file beside `path`. Fails with one line when the
  // settings are unusable, the directory cannot be written, or ffmpeg is not installed
  // ("ffmpeg not found on PATH: install it (apt-get install ffmpeg) to write videos").
  static Result<std::unique_ptr<VideoEncoder>> open(const std::filesystem::path& path,
                                                    const VideoSettings& settings);
  // Without finish(): stops ffmpeg and removes the temporary file (the final path is untouched).
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Sends one frame (width * height * 3 bytes). Fails with one line (and the encoder is then
  // dead: later calls fail too) when the size is wrong or ffmpeg stopped reading.
  Result<void> add_frame(std::span<const std::uint8_t> rgb);
  // Closes the pipe, waits for ffmpeg and moves the video to its final path. On failure the
  // temporary file is removed and the error names the path and ffmpeg's last message.
  Result<void> finish();

  int frames() const { return frames_; }
  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temporary_path() const { return temp_path_; }

 private:
  VideoEncoder() = default;
  Result<void> fail(const std::string& what);  // stops ffmpeg, removes the temporaries
  void stop_process();
  std::string ffmpeg_last_line() const;

  std::filesystem::path path_, temp_path_, log_path_;
  VideoSettings settings_;
  int pipe_fd_ = -1;
  int pid_ = -1;
  int frames_ = 0;
  bool dead_ = false;
  bool finished_ = false;
};

// Whether `program` can be run: a path to an executable file, or a name found on PATH.
bool program_on_path(const std::string& program);

}  // namespace marionette
