// Reading and writing whole files, with writes that never lose the old file.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "marionette/numerics/result.hpp"

namespace marionette {

// The whole file, or "PATH: cannot open (reason)".
Result<std::string> read_file(const std::filesystem::path& path);

// Writes `content` to a temporary file beside `path`, flushes it, then renames it over `path`, so
// `path` holds either the old or the complete new content, never a mix. On failure the temporary
// is removed and the error names the path and the reason (e.g. "No space left on device").
Result<void> write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace marionette
