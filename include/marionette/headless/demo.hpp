// The demo shown when there is no display: the highlight demo script (demos/highlight.demo)
// rendered offscreen to an MP4.
#pragma once

#include <filesystem>
#include <iosfwd>

namespace marionette::cli {

// Renders the highlight demo to the video `path` and prints where it went; returns the exit
// status (1 with one line if OSMesa or ffmpeg is missing or fails).
int render_demo(const std::filesystem::path& path, std::ostream& out, std::ostream& err);

// Where the demo goes by default: marionette-demo.mp4 in the temporary directory.
std::filesystem::path default_demo_path();

}  // namespace marionette::cli
