// The demo shown when there is no display: for now one PNG of the first bundled character.
#pragma once

#include <filesystem>
#include <iosfwd>

namespace marionette::cli {

// Renders the demo to `path` and prints where it went; returns the exit status.
int render_demo(const std::filesystem::path& path, std::ostream& out, std::ostream& err);

// Where the demo goes by default: marionette-demo.png in the temporary directory.
std::filesystem::path default_demo_path();

}  // namespace marionette::cli
