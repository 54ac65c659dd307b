// Recording without a window: a demo script or a clip played on a posing session, rendered with
// OSMesa frame by frame, written as numbered PNG frames and/or an H.264 MP4 (VideoEncoder).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "marionette/session/posing_session.hpp"

namespace marionette::cli {

struct RecordJob {
  std::string command = "record";             // for messages: "marionette record: ..."
  std::optional<std::filesystem::path> demo;  // a .demo script, or
  std::optional<std::filesystem::path> clip;  // a .clip file for the session's character
  int fps = 30;
  bool ui = false;                              // draw the window's panel too
  std::optional<std::filesystem::path> frames;  // folder for frame_000001.png, ...
  std::optional<std::filesystem::path> video;   // the MP4
};

// Frame file names: frame_000001.png, counted from 1.
std::string frame_file_name(int frame_number);

// The folder of the bundled demo scripts (demos/), next to the executable's build tree or in the
// source tree.
std::filesystem::path bundled_demos_dir();
// --demo VALUE: a bare name ("highlight") is demos/NAME.demo, anything else a file.
std::filesystem::path demo_path_arg(const std::string& value);

// Plays and renders the job on `session`. Prints progress to err (in place on a terminal), the
// written files to out. Returns the exit status: 2 for a bad script or clip (one line), 1 when
// rendering or the video failed (one line; PNG frames asked for are still written).
int record(const RecordJob& job, PosingSession& session, std::ostream& out, std::ostream& err);

}  // namespace marionette::cli
