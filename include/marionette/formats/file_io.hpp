// Reading and writing whole files: inputs are regular files of a bounded size, and every write
// goes through one atomic writer that never loses the old file.
//
// The writer's contract (AtomicFile, write_file_atomic), for every file any command or the window
// writes:
//   - the new content goes to a temporary file in the same folder as the file it replaces
//     (".NAME.partial-XXXXXX"), so the final rename stays on one file system;
//   - every write, the fsync and the close are checked; on any failure the temporary is removed,
//     the old file is untouched, and the error is one line naming the path and the reason
//     ("out.png: write failed (No space left on device)");
//   - a path that names a symbolic link writes through it to its target (the link stays); a path
//     whose target exists and is not a regular file (a device, FIFO, socket or directory) is
//     refused before anything is written ("/dev/null: not a regular file (a character device)");
//   - the new file keeps the old file's permissions (and owner, where allowed); a new file gets
//     0666 less the umask, as any program's would;
//   - a SIGINT, SIGTERM, SIGHUP or SIGPIPE while the temporary exists removes it
//     (interrupt_cleanup.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "marionette/numerics/result.hpp"

namespace marionette {

// The largest input file any loader reads, bytes (256 MiB): far beyond any character, clip or
// script (the biggest bundled file is under 1 MB), small enough to hold in memory.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{256} << 20;

// The whole of a regular file of at most kMaxInputFileBytes, or one line saying why not:
// "PATH: cannot open (reason)", "PATH: not a regular file (a FIFO)", "PATH: is 300 MB, more than
// the 256 MB an input file may have". Opening never blocks (a FIFO is refused, not waited on).
Result<std::string> read_file(const std::filesystem::path& path);

// What kind of file `mode` (from stat) is, in words: "a directory", "a FIFO", ...
std::string file_kind(unsigned mode);

// A new version of a file, written to a temporary beside it and moved into place by commit().
// Without commit() (an error, an exception) the temporary is removed and the old file stays.
class AtomicFile {
 public:
  // Follows symbolic links at `path`, refuses a target that exists and is not a regular file,
  // and creates the temporary beside the target. Errors name `path`.
  static Result<AtomicFile> create(const std::filesystem::path& path);
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  // Appends bytes to the temporary (every write checked).
  Result<void> write(std::string_view bytes);
  // fsync, the old file's permissions, close, rename over the target, fsync of the folder. On
  // failure the temporary is removed and the old file is untouched.
  Result<void> commit();
  // Removes the temporary; the old file stays.
  void discard();

  // The temporary's path (another process, e.g. ffmpeg, may write the content there).
  const std::filesystem::path& temporary_path() const { return temp_; }
  // The path it was created for (errors name it).
  const std::filesystem::path& path() const { return shown_; }
  // The file commit() replaces: `path` with its symbolic links followed.
  const std::filesystem::path& target() const { return target_; }

 private:
  AtomicFile() = default;
  Result<void> fail(const std::string& what, int error);

  std::filesystem::path shown_, target_, temp_;
  int fd_ = -1;
  int cleanup_slot_ = -1;  // interrupt_cleanup.hpp
  bool keep_mode_ = false;
  unsigned mode_ = 0;
  unsigned uid_ = 0, gid_ = 0;
};

// The whole of `content` written to `path` through an AtomicFile.
Result<void> write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace marionette
