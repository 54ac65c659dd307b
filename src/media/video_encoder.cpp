// VideoEncoder: frames piped to ffmpeg (see video_encoder.hpp for the command and the contract).
#include "marionette/media/video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

extern char** environ;

namespace marionette {
namespace {

// The ffmpeg messages kept for an error line, characters.
constexpr std::size_t kMaxMessage = 200;

std::string errno_text(int error) {
  return std::strerror(error);
}

// write() that does not kill the process with SIGPIPE when the reader is gone: SIGPIPE is blocked
// in this thread for the call and a pending one is consumed, so the error comes back as EPIPE.
bool write_all(int fd, const std::uint8_t* data, std::size_t size, int& error) {
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = errno;
      ok = false;
      break;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  if (!ok && error == EPIPE) {
    // the signal was raised while blocked: take it so it does not fire when unblocked
    const timespec no_wait{0, 0};
    sigtimedwait(&pipe_set, nullptr, &no_wait);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return ok;
}

std::filesystem::path hidden_sibling(const std::filesystem::path& path, const std::string& suffix) {
  const std::filesystem::path dir = path.parent_path();
  return dir / ("." + path.filename().string() + ".partial-" + std::to_string(::getpid()) + suffix);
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

  std::unique_ptr<VideoEncoder> e(new VideoEncoder());
  e->path_ = path;
  e->settings_ = settings;
  e->temp_path_ = hidden_sibling(path, ".mp4");
  e->log_path_ = hidden_sibling(path, ".log");

  // the log first: it also tells whether the directory is writable
  const int log_fd = ::open(e->log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0)
    return make_error(
        "cannot write " + shown + ": " + errno_text(errno) + " (in " +
        (path.parent_path().empty() ? std::string(".") : path.parent_path().string()) + ")");
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    const int error = errno;
    ::close(log_fd);
    std::filesystem::remove(e->log_path_);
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
                           "+faststart", "-f", "mp4", e->temp_path_.string()});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // ffmpeg reads the pipe, writes nothing to stdout, and its messages go to the log
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  ::close(log_fd);
  if (spawned != 0) {
    ::close(fds[1]);
    std::filesystem::remove(e->log_path_);
    return make_error("cannot write " + shown + ": cannot run '" + settings.ffmpeg +
                      "': " + errno_text(spawned));
  }
  e->pid_ = pid;
  e->pipe_fd_ = fds[1];
  return e;
}

VideoEncoder::~VideoEncoder() {
  if (!finished_) {
    stop_process();
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
    std::filesystem::remove(log_path_, ec);
  }
}

void VideoEncoder::stop_process() {
  if (pipe_fd_ >= 0) {
    ::close(pipe_fd_);
    pipe_fd_ = -1;
  }
  if (pid_ > 0) {
    // the video is being thrown away: no need to let ffmpeg finish it
    if (!finished_) ::kill(pid_, SIGTERM);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
}

std::string VideoEncoder::ffmpeg_last_line() const {
  std::ifstream in(log_path_);
  std::string line, last;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) last = line;
  }
  if (last.size() > kMaxMessage) last = last.substr(0, kMaxMessage) + "...";
  return last;
}

Result<void> VideoEncoder::fail(const std::string& what) {
  std::string message = path_.string() + ": " + what;
  const std::string said = ffmpeg_last_line();
  if (!said.empty()) message += " (ffmpeg: " + said + ")";
  dead_ = true;
  stop_process();
  std::error_code ec;
  std::filesystem::remove(temp_path_, ec);
  std::filesystem::remove(log_path_, ec);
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
  int error = 0;
  if (!write_all(pipe_fd_, rgb.data(), rgb.size(), error))
    return fail("ffmpeg stopped reading frames at frame " + std::to_string(frames_ + 1) + " (" +
                errno_text(error) + ")");
  ++frames_;
  return {};
}

Result<void> VideoEncoder::finish() {
  if (dead_ || finished_) return make_error(path_.string() + ": the video encoder has stopped");
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return fail(WIFEXITED(status)
                    ? "ffmpeg failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")"
                    : "ffmpeg was killed by signal " +
                          std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0));
  // ffmpeg runs at -loglevel error: anything it said is an error, even when it exits with 0 (it
  // does after some write errors, e.g. a full disk while writing the trailer)
  if (!ffmpeg_last_line().empty()) return fail("ffmpeg reported an error");
  std::error_code ec;
  if (frames_ == 0 || !std::filesystem::exists(temp_path_, ec) ||
      std::filesystem::file_size(temp_path_, ec) == 0)
    return fail(frames_ == 0 ? "no frames were recorded" : "ffmpeg wrote no video");
  std::filesystem::rename(temp_path_, path_, ec);
  if (ec) return fail("cannot move the finished video into place: " + ec.message());
  finished_ = true;
  std::filesystem::remove(log_path_, ec);
  return {};
}

}  // namespace marionette
