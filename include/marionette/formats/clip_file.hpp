// Clip files (.clip): keyframes as text, one key per line, documented in docs/clips.md.
//
// Loading never returns a half-read clip: the result is a whole Clip or one error line
// "FILE:LINE: what was expected". Writing produces text that loads back to the same clip, bit for
// bit (numbers are written with enough digits), and saves atomically: a failed save leaves the old
// file intact.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "marionette/motion/clip.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

// Parses clip text; `file_name` is only used in error messages. With a skeleton, the clip's DOF
// header must match it (check_clip), and a mismatch is reported at the 'dofs' line.
Result<Clip> parse_clip(std::string_view text, std::string_view file_name,
                        const Skeleton* skeleton = nullptr);

// The clip as .clip text.
std::string format_clip(const Clip& clip);

// Reads a .clip file (see parse_clip).
Result<Clip> load_clip_file(const std::filesystem::path& path, const Skeleton* skeleton = nullptr);

// Writes a .clip file atomically (temporary file, then rename). Fails without touching the file if
// the clip cannot be written as text that reads back (a DOF name with a space, keys out of order).
Result<void> save_clip_file(const Clip& clip, const std::filesystem::path& path);

}  // namespace marionette
