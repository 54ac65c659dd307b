// VideoEncoder: H.264 MP4 files from raw RGB frames, by piping them to an `ffmpeg` process.
//
// No OpenGL, no window system: the posing window (its V key) and `marionette record` (OSMesa)
// both hand it frames they read back. The command it runs is
//   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - [-vf vflip] -c:v libx264 -preset P
//          -crf C -pix_fmt yuv420p -movflags +faststart -f mp4 TEMP
// where TEMP is the temporary of an AtomicFile (file_io.hpp) beside the final path: ffmpeg writes
// it, and finish() checks that ffmpeg exited with 0 and printed nothing (it runs at -loglevel
// error, and some write errors do not change its exit status), that TEMP is a whole MP4 (its
// top-level boxes, ftyp, moov and mdat among them, fill the file exactly: a full disk leaves a
// truncated one), and only then commits it (fsync, rename), so the final name never holds a
// half-written video and the old file stays on any failure. ffmpeg's messages come back through
// a pipe (no log file on disk), and its last line becomes the error. ffmpeg runs in its own
// process group, and a SIGINT, SIGTERM or SIGHUP kills it and removes TEMP
// (interrupt_cleanup.hpp).
//
// Frames are width x height x 3 bytes, rows top first (media::Image's layout) unless the
// encoder was opened with bottom_up (glReadPixels / OSMesa row order), which makes ffmpeg flip
// them. POSIX only (posix_spawn, pipes, poll).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "marionette/formats/file_io.hpp"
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
  // settings are unusable, the path cannot be written (a missing folder, a directory or device
  // at the path), or ffmpeg is not installed.
  static Result<std::unique_ptr<VideoEncoder>> open(const std::filesystem::path& path,
                                                    const VideoSettings& settings);
  // Without finish(): stops ffmpeg and removes the temporary file (the final path is untouched).
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Sends one frame (width * height * 3 bytes). Fails with one line (and the encoder is then
  // dead: later calls fail too) when the size is wrong or ffmpeg stopped reading.
  Result<void> add_frame(std::span<const std::uint8_t> rgb);
  // Closes the pipe, waits for ffmpeg, checks the MP4 and moves it to its final path. On failure
  // the temporary file is removed and the error names the path and ffmpeg's last message.
  Result<void> finish();

  int frames() const { return frames_; }
  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temporary_path() const { return file_.temporary_path(); }

 private:
  explicit VideoEncoder(AtomicFile file) : file_(std::move(file)) {}
  Result<void> fail(const std::string& what);  // stops ffmpeg, removes the temporary
  void stop_process();
  void drain_messages(bool wait);  // reads what ffmpeg printed so far (until EOF if wait)
  int wait_for_exit();             // the wait status
  std::string ffmpeg_last_line() const;

  std::filesystem::path path_;
  AtomicFile file_;
  VideoSettings settings_;
  std::string messages_;  // the tail of ffmpeg's stderr
  int pipe_fd_ = -1;      // ffmpeg's stdin
  int message_fd_ = -1;   // ffmpeg's stderr
  int pid_ = -1;
  int cleanup_slot_ = -1;  // interrupt_cleanup.hpp
  int frames_ = 0;
  bool dead_ = false;
  bool finished_ = false;
};

// Whether `program` can be run: a path to an executable file, or a name found on PATH.
bool program_on_path(const std::string& program);

// "" when the file at `path` is a whole MP4 (ISO base media) file: its top-level boxes fill it
// exactly and include ftyp, moov and mdat; else what is wrong ("truncated: a box ends 1234 bytes
// past the end of the file").
std::string mp4_problem(const std::filesystem::path& path);

}  // namespace marionette
