// Saving never loses work: every writer goes through one atomic writer (file_io.hpp's AtomicFile: a
// temporary beside the file, every write checked, fsync, rename), so a full disk or an unwritable
// path gives one line and leaves the old file whole, with no temporary behind; what is at the path
// and is not a regular file (a directory, FIFO, socket, device) is refused, not replaced; a
// symbolic link is written through; the old file's permissions are kept. Here the library's
// writers (save_model_file, save_clip_file, save_bvh_file, PNGs); saving_commands_test.cpp runs
// every command that writes a file.
//
// A full disk is simulated with the file size limit (RLIMIT_FSIZE: write() fails with EFBIG once
// the temporary reaches the limit; SIGXFSZ ignored so write() returns the error), which works for
// root too, unlike a read-only directory; an unwritable path is one through a regular file, into a
// missing directory, or onto a directory.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>

#include "marionette/formats/bvh.hpp"
#include "marionette/formats/clip_file.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/kinematics/pose.hpp"
#include "marionette/media/image.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// The file size limit that stands for a full disk, bytes (every new content here is larger).
constexpr rlim_t kFullDiskBytes = 100;

std::string slurp(const std::string& path) {
  const Result<std::string> text = read_file(path);
  return text ? *text : "(unreadable: " + text.error() + ")";
}

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Runs `save` with the file size limit lowered to stand for a full disk.
Result<void> with_full_disk(const std::function<Result<void>()>& save) {
  struct rlimit saved;
  if (getrlimit(RLIMIT_FSIZE, &saved) != 0) return make_error("getrlimit failed");
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = kFullDiskBytes;
  setrlimit(RLIMIT_FSIZE, &small);
  Result<void> r = save();
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  return r;
}

// A clip for arm2 with enough keys to be well over the limits above.
Clip arm_clip(int keys = 40) {
  Clip clip = make_clip(test::load_bundled("arm2.model").skeleton);
  for (int i = 0; i < keys; ++i) set_key(clip, 0.1 * i, {0.01 * i, -0.02 * i});
  return clip;
}

// One writer, as a function of the path it writes.
struct Writer {
  std::string name;
  std::function<Result<void>(const std::string& path)> save;
};

std::vector<Writer> writers() {
  return {
      {"save_model_file",
       [](const std::string& path) {
         return save_model_file(test::load_bundled("humanoid.model"), path);
       }},
      {"save_clip_file", [](const std::string& path) { return save_clip_file(arm_clip(), path); }},
      {"save_bvh_file",
       [](const std::string& path) {
         return save_bvh_file(test::load_bundled("arm2.model").skeleton, arm_clip(), path);
       }},
      {"write_png",
       [](const std::string& path) {
         media::Image image(64, 64);
         for (std::size_t i = 0; i < image.rgb.size(); ++i)
           image.rgb[i] = static_cast<std::uint8_t>(i * 37);  // noise: no tiny compressed file
         return media::write_png(image, path);
       }},
  };
}

void PrintTo(const Writer& w, std::ostream* out) {
  *out << w.name;
}

class Saving : public ::testing::TestWithParam<Writer> {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("saving");
    path_ = dir_ + "/work.file";
    ASSERT_TRUE(write_file_atomic(path_, "the old work, which must survive\n").ok());
    old_ = slurp(path_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // the old file whole, and nothing else in its directory
  void expect_old_file_kept() {
    EXPECT_EQ(slurp(path_), old_);
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"work.file"});
  }

  std::string dir_, path_, old_;
};

TEST_P(Saving, WritesAndReplaces) {
  ASSERT_TRUE(GetParam().save(path_).ok());
  EXPECT_NE(slurp(path_), old_);
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"work.file"});
  // a new file gets what any program's would: 0666 less the umask
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const std::string fresh = dir_ + "/fresh.file";
  ASSERT_TRUE(GetParam().save(fresh).ok());
  EXPECT_EQ(static_cast<mode_t>(std::filesystem::status(fresh).permissions() &
                                std::filesystem::perms::all),
            0666 & ~mask);
}

TEST_P(Saving, AFullDiskKeepsTheOldFile) {
  const Result<void> r = with_full_disk([&] { return GetParam().save(path_); });
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), path_ + ": write failed (File too large)");
  expect_old_file_kept();
}

TEST_P(Saving, APathThroughAFileIsRefused) {
  const std::string bad = path_ + "/child";
  const Result<void> r = GetParam().save(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), bad + ": cannot write (Not a directory)");
  expect_old_file_kept();
}

TEST_P(Saving, AMissingDirectoryIsRefused) {
  const std::string bad = dir_ + "/missing/work.file";
  const Result<void> r = GetParam().save(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), bad + ": cannot write (No such file or directory)");
  expect_old_file_kept();
}

TEST_P(Saving, ADirectoryIsNotReplaced) {
  const std::string sub = dir_ + "/folder";
  std::filesystem::create_directory(sub);
  const Result<void> r = GetParam().save(sub);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), sub + ": not a regular file (a directory), not replaced");
  EXPECT_TRUE(std::filesystem::is_directory(sub));
  EXPECT_TRUE(std::filesystem::is_empty(sub));
  std::filesystem::remove(sub);
  expect_old_file_kept();
}

TEST_P(Saving, AFifoOrSocketIsNotReplaced) {
  const std::string fifo = dir_ + "/pipe", socket_path = dir_ + "/socket";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int sock = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::snprintf(address.sun_path, sizeof address.sun_path, "%s", socket_path.c_str());
  ASSERT_EQ(::bind(sock, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  for (const auto& [path, kind] :
       {std::pair<std::string, std::string>{fifo, "a FIFO"}, {socket_path, "a socket"}}) {
    const Result<void> r = GetParam().save(path);
    ASSERT_FALSE(r.ok()) << path;
    EXPECT_EQ(r.error(), path + ": not a regular file (" + kind + "), not replaced");
  }
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  EXPECT_TRUE(std::filesystem::is_socket(socket_path));
  ::close(sock);
  std::filesystem::remove(fifo);
  std::filesystem::remove(socket_path);
  expect_old_file_kept();
}

TEST_P(Saving, ALinkToADeviceIsRefusedAndTheLinkStays) {
  // render --out /dev/null, run as root, once replaced the device node: a link to /dev/full here
  const std::string link = dir_ + "/full";
  std::filesystem::create_symlink("/dev/full", link);
  const Result<void> r = GetParam().save(link);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), link + ": not a regular file (a character device), not replaced");
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full"));
  std::filesystem::remove(link);
  expect_old_file_kept();
}

TEST_P(Saving, ASymbolicLinkIsWrittenThroughAndThePermissionsKept) {
  // work.file is the link's target; its owner-only permissions survive the save
  std::filesystem::permissions(
      path_, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  const std::string link = dir_ + "/link";
  std::filesystem::create_symlink("work.file", link);
  ASSERT_TRUE(GetParam().save(link).ok());
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_NE(slurp(path_), old_);
  EXPECT_EQ(std::filesystem::status(path_).permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"link", "work.file"}));
  // a link to a file not there yet makes the file
  const std::string dangling = dir_ + "/to-new";
  std::filesystem::create_symlink("new.file", dangling);
  ASSERT_TRUE(GetParam().save(dangling).ok());
  EXPECT_TRUE(std::filesystem::is_symlink(dangling));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir_ + "/new.file"));
}

INSTANTIATE_TEST_SUITE_P(Writers, Saving, ::testing::ValuesIn(writers()),
                         [](const ::testing::TestParamInfo<Writer>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace marionette
