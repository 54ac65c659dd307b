// VideoEncoder: frames piped to ffmpeg (see video_encoder.hpp for the command and the contract).
#include "marionette/media/video_encoder.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "marionette/formats/interrupt_cleanup.hpp"

extern char** environ;

namespace marionette {
namespace {

// The ffmpeg messages kept for an error line, characters.
constexpr std::size_t kMaxMessage = 200;
// The tail of ffmpeg's stderr kept in memory, bytes (it prints little at -loglevel error).
constexpr std::size_t kMaxKeptMessages = 4096;

std::string errno_text(int error) {
  return std::strerror(error);
}

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

std::uint64_t big_endian(const unsigned char* b, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | b[i];
  return v;
}

}  // namespace

bool program_on_path(const std::string& program) {
  if (program.empty()) return false;
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  const char* path_env = std::getenv("PATH");
  const std::string path = path_env ? path_env : "/usr/bin:/bin";
  for (std::size_t pos = 0;;) {
    const std::size_t colon = path.find(':', pos);
    std::string dir = path.substr(pos, colon == std::string::npos ? colon : colon - pos);
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + program;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0)
      return true;
    if (colon == std::string::npos) return false;
    pos = colon + 1;
  }
}

std::string mp4_problem(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return "cannot read it back (" + errno_text(errno) + ")";
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    return "cannot read it back (" + errno_text(errno) + ")";
  }
  const auto size = static_cast<std::uint64_t>(st.st_size);
  bool ftyp = false, moov = false, mdat = false;
  std::string problem;
  // top-level boxes: a 32-bit size (1: a 64-bit size follows, 0: to the end) and a 4-byte type
  for (std::uint64_t pos = 0; pos < size && problem.empty();) {
    unsigned char h[16];
    if (size - pos < 8 || ::pread(fd, h, 8, static_cast<off_t>(pos)) != 8) {
      problem = "truncated: " + std::to_string(size - pos) + " stray bytes at the end";
      break;
    }
    const std::string type(reinterpret_cast<const char*>(h + 4), 4);
    std::uint64_t box = big_endian(h, 4), header = 8;
    if (box == 1) {
      if (size - pos < 16 || ::pread(fd, h + 8, 8, static_cast<off_t>(pos + 8)) != 8) {
        problem = "truncated inside the header of the box at byte " + std::to_string(pos);
        break;
      }
      box = big_endian(h + 8, 8);
      header = 16;
    } else if (box == 0) {
      box = size - pos;
    }
    if (box < header) {
      problem = "a box at byte " + std::to_string(pos) + " is shorter than its header";
    } else if (box > size - pos) {
      problem = "truncated: the '" + type + "' box at byte " + std::to_string(pos) + " ends " +
                std::to_string(box - (size - pos)) + " bytes past the end of the file";
    } else {
      ftyp |= type == "ftyp";
      moov |= type == "moov";
      mdat |= type == "mdat";
      pos += box;
    }
  }
  ::close(fd);
  if (!problem.empty()) return problem;
  if (size == 0) return "the file is empty";
  if (!ftyp || !moov || !mdat)
    return std::string("no '") +
           (!moov   ? "moov"
            : !mdat ? "mdat"
                    : "ftyp") +
           "' box (not a finished MP4)";
  return "";
}

Result<std::unique_ptr<VideoEncoder>> VideoEncoder::open(const std::filesystem::path& path,
                                                         const VideoSettings& settings) {
  const std::string shown = path.string();
  if (settings.width < kMinSide || settings.height < kMinSide || settings.width > kMaxSide ||
      settings.height > kMaxSide || settings.width % 2 != 0 || settings.height % 2 != 0)
    return make_error(shown + ": video frames must be even sizes from " + std::to_string(kMinSide) +
                      " to " + std::to_string(kMaxSide) + " pixels, got " +
                      std::to_string(settings.width) + "x" + std::to_string(settings.height));
  if (settings.fps < 1 || settings.fps > kMaxFps)
    return make_error(shown + ": frame rate must be 1.." + std::to_string(kMaxFps) + ", got " +
                      std::to_string(settings.fps));
  if (path.filename().empty()) return make_error(shown + ": expected a file name for the video");
  if (!program_on_path(settings.ffmpeg))
    return make_error("cannot write " + shown + ": '" + settings.ffmpeg +
                      "' not found on PATH (install ffmpeg, e.g. apt-get install ffmpeg)");

  // the temporary ffmpeg writes: also tells whether the path can be written
  Result<AtomicFile> file = AtomicFile::create(path);
  if (!file) return make_error(file.error());
  std::unique_ptr<VideoEncoder> e(new VideoEncoder(std::move(file).value()));
  e->path_ = path;
  e->settings_ = settings;

  int in[2], messages[2];
  if (::pipe2(in, O_CLOEXEC) != 0) return make_error("cannot start ffmpeg: " + errno_text(errno));
  if (::pipe2(messages, O_CLOEXEC) != 0) {
    const int error = errno;
    ::close(in[0]);
    ::close(in[1]);
    return make_error("cannot start ffmpeg: " + errno_text(error));
  }

  const std::string size = std::to_string(settings.width) + "x" + std::to_string(settings.height);
  std::vector<std::string> args = {settings.ffmpeg,
                                   "-nostdin",
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-s",
                                   size,
                                   "-r",
                                   std::to_string(settings.fps),
                                   "-i",
                                   "-"};
  if (settings.bottom_up) args.insert(args.end(), {"-vf", "vflip"});
  args.insert(args.end(), {"-c:v", "libx264", "-preset", settings.preset, "-crf",
                           std::to_string(settings.crf), "-pix_fmt", "yuv420p", "-movflags",
                           "+faststart", "-f", "mp4", e->file_.temporary_path().string()});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // ffmpeg reads the frame pipe, writes nothing to stdout, and its messages come back through
  // the other pipe; its own process group keeps a terminal's Ctrl+C for us (we stop it)
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, messages[1], STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  ::close(messages[1]);
  if (spawned != 0) {
    ::close(in[1]);
    ::close(messages[0]);
    return make_error("cannot write " + shown + ": cannot run '" + settings.ffmpeg +
                      "': " + errno_text(spawned));
  }
  e->pid_ = pid;
  e->cleanup_slot_ = kill_on_interrupt(pid);
  e->pipe_fd_ = in[1];
  e->message_fd_ = messages[0];
  // neither end may block us: ffmpeg could be waiting for us to read its messages
  ::fcntl(e->pipe_fd_, F_SETFL, ::fcntl(e->pipe_fd_, F_GETFL) | O_NONBLOCK);
  ::fcntl(e->message_fd_, F_SETFL, ::fcntl(e->message_fd_, F_GETFL) | O_NONBLOCK);
  return e;
}

VideoEncoder::~VideoEncoder() {
  if (!finished_) stop_process();
  // file_ removes the temporary unless it was committed
}

void VideoEncoder::stop_process() {
  close_fd(pipe_fd_);
  close_fd(message_fd_);
  if (pid_ > 0) {
    // the video is being thrown away: no need to let ffmpeg finish it
    ::kill(pid_, SIGKILL);
    wait_for_exit();
  }
}

int VideoEncoder::wait_for_exit() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  release_interrupt_cleanup(cleanup_slot_);
  cleanup_slot_ = -1;
  return status;
}

void VideoEncoder::drain_messages(bool wait) {
  char buffer[1024];
  while (message_fd_ >= 0) {
    const ssize_t n = ::read(message_fd_, buffer, sizeof buffer);
    if (n > 0) {
      messages_.append(buffer, static_cast<std::size_t>(n));
      if (messages_.size() > kMaxKeptMessages)
        messages_.erase(0, messages_.size() - kMaxKeptMessages);
      continue;
    }
    if (n == 0) {
      close_fd(message_fd_);  // ffmpeg closed it: it has exited or is about to
      return;
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN || !wait) {
      if (errno != EAGAIN) close_fd(message_fd_);
      return;
    }
    pollfd p{message_fd_, POLLIN, 0};
    ::poll(&p, 1, -1);
  }
}

std::string VideoEncoder::ffmpeg_last_line() const {
  std::string last;
  std::size_t pos = 0;
  while (pos < messages_.size()) {
    const std::size_t end = std::min(messages_.find('\n', pos), messages_.size());
    std::string line = messages_.substr(pos, end - pos);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) last = line;
    pos = end + 1;
  }
  if (last.size() > kMaxMessage) last = last.substr(0, kMaxMessage) + "...";
  return last;
}

Result<void> VideoEncoder::fail(const std::string& what) {
  drain_messages(false);
  std::string message = path_.string() + ": " + what;
  const std::string said = ffmpeg_last_line();
  if (!said.empty()) message += " (ffmpeg: " + said + ")";
  dead_ = true;
  stop_process();
  file_.discard();
  return make_error(message);
}

Result<void> VideoEncoder::add_frame(std::span<const std::uint8_t> rgb) {
  if (dead_ || finished_) return make_error(path_.string() + ": the video encoder has stopped");
  const std::size_t expected =
      static_cast<std::size_t>(settings_.width) * static_cast<std::size_t>(settings_.height) * 3;
  if (rgb.size() != expected)
    return make_error(path_.string() + ": frame " + std::to_string(frames_ + 1) + " has " +
                      std::to_string(rgb.size()) + " bytes, expected " + std::to_string(expected) +
                      " (" + std::to_string(settings_.width) + "x" +
                      std::to_string(settings_.height) + " RGB)");
  // SIGPIPE blocked for the writes (a pending one consumed), so a reader that is gone comes back
  // as EPIPE instead of killing the process
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  const std::uint8_t* data = rgb.data();
  std::size_t left = rgb.size();
  int error = 0;
  while (left > 0 && error == 0) {
    // room in the frame pipe, or messages to take so ffmpeg does not block on them
    pollfd p[2] = {{pipe_fd_, POLLOUT, 0}, {message_fd_, POLLIN, 0}};
    if (::poll(p, 2, -1) < 0) {
      if (errno != EINTR) error = errno;
      continue;
    }
    if (p[1].revents != 0) drain_messages(false);
    if (p[0].revents == 0) continue;
    const ssize_t n = ::write(pipe_fd_, data, left);
    if (n > 0) {
      data += n;
      left -= static_cast<std::size_t>(n);
    } else if (n < 0 && errno != EINTR && errno != EAGAIN) {
      error = errno;
    }
  }
  if (error == EPIPE) {
    const timespec no_wait{0, 0};
    sigtimedwait(&pipe_set, nullptr, &no_wait);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  if (error != 0)
    return fail("ffmpeg stopped reading frames at frame " + std::to_string(frames_ + 1) + " (" +
                errno_text(error) + ")");
  ++frames_;
  return {};
}

Result<void> VideoEncoder::finish() {
  if (dead_ || finished_) return make_error(path_.string() + ": the video encoder has stopped");
  close_fd(pipe_fd_);
  drain_messages(true);  // until ffmpeg closes its end
  const int status = wait_for_exit();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return fail(WIFEXITED(status)
                    ? "ffmpeg failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")"
                    : "ffmpeg was killed by signal " +
                          std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0));
  // ffmpeg runs at -loglevel error: anything it said is an error, even when it exits with 0 (it
  // does after some write errors, e.g. a full disk while writing the trailer)
  if (!ffmpeg_last_line().empty()) return fail("ffmpeg reported an error");
  if (frames_ == 0) return fail("no frames were recorded");
  // a full disk can leave a truncated file with no word from ffmpeg
  if (const std::string problem = mp4_problem(file_.temporary_path()); !problem.empty())
    return fail("ffmpeg wrote an unfinished video (" + problem + ")");
  Result<void> committed = file_.commit();
  if (!committed) {
    dead_ = true;
    return committed;
  }
  finished_ = true;
  return {};
}

}  // namespace marionette
