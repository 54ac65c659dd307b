// The posing session's recording: a new numbered folder per recording and the frames' names.
#include "marionette/session/recording_control.hpp"

#include <cstdio>
#include <system_error>

namespace marionette {

void RecordingControl::start(const std::string& stem, StatusLine& line) {
  std::error_code ec;
  const std::filesystem::path root = root_.empty() ? "." : root_;
  for (int n = 1; n <= kMaxRecordingFolders; ++n) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "-rec-%03d", n);
    const std::filesystem::path dir = root / (stem + suffix);
    if (std::filesystem::exists(dir, ec)) continue;
    if (!std::filesystem::create_directories(dir, ec)) {
      line.fail("cannot record: " + dir.string() + ": " + ec.message());
      return;
    }
    dir_ = dir;
    frames_ = 0;
    recording_ = true;
    line.note("recording PNG frames to " + dir.string() + " (V stops)");
    return;
  }
  line.fail("cannot record: " + root.string() + " already has " +
            std::to_string(kMaxRecordingFolders) + " recordings of this character");
}

void RecordingControl::stop(StatusLine& line) {
  recording_ = false;
  line.note("recorded " + std::to_string(frames_) + " frames in " + dir_.string());
}

std::filesystem::path RecordingControl::next_frame_path() {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", ++frames_);
  return dir_ / name;
}

void RecordingControl::failed(const std::string& error, StatusLine& line) {
  recording_ = false;
  line.fail("recording stopped: " + error);
}

}  // namespace marionette
