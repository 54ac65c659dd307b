#include "marionette/formats/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>

#include "marionette/formats/interrupt_cleanup.hpp"

namespace marionette {
namespace {

// Symbolic links followed before giving up (as the kernel's own limit, ELOOP).
constexpr int kMaxSymlinkHops = 40;
// Names tried for a temporary before giving up (each one taken by another file).
constexpr int kMaxTemporaryNames = 100;
// How much read() asks for at a time, bytes.
constexpr std::size_t kReadChunk = std::size_t{1} << 20;

std::string reason(int error) {
  return std::strerror(error);
}

std::string megabytes(std::uintmax_t bytes) {
  return std::to_string((bytes + (std::uintmax_t{1} << 20) - 1) >> 20) + " MB";
}

std::string too_large(const std::filesystem::path& path, std::uintmax_t bytes) {
  return path.string() + ": is " + megabytes(bytes) + ", more than the " +
         megabytes(kMaxInputFileBytes) + " an input file may have";
}

// `path` with its symbolic links followed (a missing final target is fine: it will be created).
Result<std::filesystem::path> follow_links(const std::filesystem::path& path) {
  std::filesystem::path at = path;
  for (int hop = 0; hop < kMaxSymlinkHops; ++hop) {
    struct stat st {};
    if (::lstat(at.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return at;
    std::string link(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : PATH_MAX), '\0');
    const ssize_t n = ::readlink(at.c_str(), link.data(), link.size());
    if (n < 0) return make_error(path.string() + ": cannot write (" + reason(errno) + ")");
    link.resize(static_cast<std::size_t>(n));
    const std::filesystem::path to(link);
    at = to.is_absolute() ? to : at.parent_path() / to;
  }
  return make_error(path.string() + ": cannot write (" + reason(ELOOP) + ")");
}

// A fresh temporary beside `target`, created with 0666 less the umask; its fd, or -1 (errno set).
int create_temporary(const std::filesystem::path& target, std::filesystem::path& temp) {
  static std::atomic<unsigned> counter{0};
  std::random_device seed;
  std::mt19937 rng(seed() ^ static_cast<unsigned>(::getpid()) ^ counter.fetch_add(1));
  const std::filesystem::path dir = target.parent_path();
  const std::string base = "." + target.filename().string() + ".partial-";
  for (int attempt = 0; attempt < kMaxTemporaryNames; ++attempt) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "%06x", static_cast<unsigned>(rng() & 0xffffff));
    temp = dir / (base + suffix);
    const int fd = ::open(temp.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  errno = EEXIST;
  return -1;
}

}  // namespace

std::string file_kind(unsigned mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISREG(mode)) return "a regular file";
  return "not a file";
}

Result<std::string> read_file(const std::filesystem::path& path) {
  const std::string shown = path.string();
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused below)
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return make_error(shown + ": cannot open (" + reason(errno) + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int error = errno;
    ::close(fd);
    return make_error(shown + ": cannot open (" + reason(error) + ")");
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return make_error(shown + ": not a regular file (" + file_kind(st.st_mode) +
                      "), expected a file");
  }
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > kMaxInputFileBytes) {
    ::close(fd);
    return make_error(too_large(path, size));
  }
  // the file may grow while it is read: never past the cap
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  std::string chunk(kReadChunk, '\0');
  for (;;) {
    const ssize_t n = ::read(fd, chunk.data(), chunk.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      return make_error(shown + ": read failed (" + reason(error) + ")");
    }
    if (n == 0) break;
    text.append(chunk.data(), static_cast<std::size_t>(n));
    if (text.size() > kMaxInputFileBytes) {
      ::close(fd);
      return make_error(too_large(path, text.size()));
    }
  }
  ::close(fd);
  return text;
}

Result<AtomicFile> AtomicFile::create(const std::filesystem::path& path) {
  const std::string shown = path.string();
  if (path.filename().empty()) return make_error(shown + ": expected a file name");
  Result<std::filesystem::path> target = follow_links(path);
  if (!target) return make_error(target.error());
  AtomicFile f;
  f.shown_ = path;
  f.target_ = *target;
  struct stat st {};
  if (::stat(f.target_.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode))
      return make_error(shown + ": not a regular file (" + file_kind(st.st_mode) +
                        "), not replaced");
    f.keep_mode_ = true;
    f.mode_ = st.st_mode & 07777;
    f.uid_ = st.st_uid;
    f.gid_ = st.st_gid;
  } else if (errno != ENOENT) {
    return make_error(shown + ": cannot write (" + reason(errno) + ")");
  }
  f.fd_ = create_temporary(f.target_, f.temp_);
  if (f.fd_ < 0) return make_error(shown + ": cannot write (" + reason(errno) + ")");
  f.cleanup_slot_ = remove_on_interrupt(f.temp_.string());
  return f;
}

AtomicFile::AtomicFile(AtomicFile&& o) noexcept
    : shown_(std::move(o.shown_)),
      target_(std::move(o.target_)),
      temp_(std::move(o.temp_)),
      fd_(o.fd_),
      cleanup_slot_(o.cleanup_slot_),
      keep_mode_(o.keep_mode_),
      mode_(o.mode_),
      uid_(o.uid_),
      gid_(o.gid_) {
  o.fd_ = -1;
  o.cleanup_slot_ = -1;
  o.temp_.clear();
}

AtomicFile& AtomicFile::operator=(AtomicFile&& o) noexcept {
  if (this != &o) {
    discard();
    shown_ = std::move(o.shown_);
    target_ = std::move(o.target_);
    temp_ = std::move(o.temp_);
    fd_ = o.fd_;
    cleanup_slot_ = o.cleanup_slot_;
    keep_mode_ = o.keep_mode_;
    mode_ = o.mode_;
    uid_ = o.uid_;
    gid_ = o.gid_;
    o.fd_ = -1;
    o.cleanup_slot_ = -1;
    o.temp_.clear();
  }
  return *this;
}

AtomicFile::~AtomicFile() {
  discard();
}

void AtomicFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
  release_interrupt_cleanup(cleanup_slot_);
  cleanup_slot_ = -1;
}

Result<void> AtomicFile::fail(const std::string& what, int error) {
  discard();
  return make_error(shown_.string() + ": " + what + " (" + reason(error) + ")");
}

Result<void> AtomicFile::write(std::string_view bytes) {
  if (fd_ < 0) return make_error(shown_.string() + ": write failed (the file is closed)");
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail("write failed", errno);
    if (n == 0) return fail("write failed", EIO);
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return {};
}

Result<void> AtomicFile::commit() {
  if (fd_ < 0) return make_error(shown_.string() + ": write failed (the file is closed)");
  if (::fsync(fd_) != 0) return fail("write failed", errno);
  if (keep_mode_) {
    // the old owner where allowed (root), then the old permissions
    if (::fchown(fd_, uid_, gid_) != 0) {
      // not ours to give away: the file stays the writer's
    }
    if (::fchmod(fd_, mode_) != 0) return fail("cannot keep the permissions", errno);
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) return fail("write failed", errno);
  if (::rename(temp_.c_str(), target_.c_str()) != 0) return fail("cannot replace", errno);
  temp_.clear();
  release_interrupt_cleanup(cleanup_slot_);
  cleanup_slot_ = -1;
  // the rename itself made durable; the new file is in place whatever this answers
  std::filesystem::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  if (const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dfd >= 0) {
    if (::fsync(dfd) != 0) {
      // some file systems cannot sync a directory; the data itself was synced above
    }
    ::close(dfd);
  }
  return {};
}

Result<void> write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  Result<AtomicFile> file = AtomicFile::create(path);
  if (!file) return make_error(file.error());
  if (Result<void> w = file->write(content); !w) return w;
  return file->commit();
}

}  // namespace marionette
