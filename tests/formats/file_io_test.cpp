#include "marionette/formats/file_io.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>

#include "run_command.hpp"

namespace marionette {
namespace {

TEST(FileIo, WriteThenReadBack) {
  const std::string dir = test::make_temp_dir("fileio");
  const std::string path = dir + "/a.txt";
  ASSERT_TRUE(write_file_atomic(path, "hello\n").ok());
  EXPECT_EQ(*read_file(path), "hello\n");
  ASSERT_TRUE(write_file_atomic(path, "replaced").ok());
  EXPECT_EQ(*read_file(path), "replaced");
  // no temporaries left behind
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(FileIo, FailedWriteKeepsTheOldFile) {
  const std::string dir = test::make_temp_dir("fileio");
  const std::string path = dir + "/keep.txt";
  ASSERT_TRUE(write_file_atomic(path, "old content").ok());
  // a path through a regular file can never be written (this holds for root too, unlike a
  // read-only directory)
  const Result<void> r = write_file_atomic(path + "/child.txt", "new");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find(path + "/child.txt: cannot write"), std::string::npos) << r.error();
  EXPECT_EQ(*read_file(path), "old content");
  std::filesystem::remove_all(dir);
}

TEST(FileIo, ReadErrorsNameThePath) {
  const Result<std::string> r = read_file("/nonexistent/file.model");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "/nonexistent/file.model: cannot open (No such file or directory)");
  EXPECT_EQ(read_file("/tmp").error(), "/tmp: not a regular file (a directory), expected a file");
}

TEST(FileIo, InputsMustBeRegularFilesOfABoundedSize) {
  const std::string dir = test::make_temp_dir("fileio");
  // a FIFO is refused at once, not waited on (no writer ever comes)
  const std::string fifo = dir + "/pipe.model";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(read_file(fifo).error(), fifo + ": not a regular file (a FIFO), expected a file");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  // a device that never ends is not read
  EXPECT_EQ(read_file("/dev/zero").error(),
            "/dev/zero: not a regular file (a character device), expected a file");
  // a file past the cap (sparse: it takes no disk) is refused by its size, not read
  const std::string big = dir + "/big.model";
  ASSERT_TRUE(write_file_atomic(big, "joint a fixed\n").ok());
  std::filesystem::resize_file(big, kMaxInputFileBytes + 1);
  EXPECT_EQ(read_file(big).error(),
            big + ": is 257 MB, more than the 256 MB an input file may have");
  // at the cap it reads
  std::filesystem::resize_file(big, 1024);
  EXPECT_EQ(read_file(big)->size(), 1024u);
  std::filesystem::remove_all(dir);
}

TEST(FileIo, AnAtomicFileReplacesOnlyOnCommit) {
  const std::string dir = test::make_temp_dir("fileio");
  const std::string path = dir + "/work.txt";
  ASSERT_TRUE(write_file_atomic(path, "old").ok());
  {
    Result<AtomicFile> f = AtomicFile::create(path);
    ASSERT_TRUE(f.ok()) << f.error();
    ASSERT_TRUE(f->write("half").ok());
    EXPECT_EQ(f->temporary_path().parent_path(), std::filesystem::path(dir));
    EXPECT_TRUE(std::filesystem::exists(f->temporary_path()));
    EXPECT_EQ(*read_file(path), "old");
  }  // no commit: the temporary goes, the old file stays
  EXPECT_EQ(*read_file(path), "old");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++files;
  EXPECT_EQ(files, 1);
  Result<AtomicFile> f = AtomicFile::create(path);
  ASSERT_TRUE(f.ok());
  ASSERT_TRUE(f->write("new ").ok());
  ASSERT_TRUE(f->write("content").ok());
  ASSERT_TRUE(f->commit().ok());
  EXPECT_EQ(*read_file(path), "new content");
  EXPECT_FALSE(f->commit().ok());  // once only
  std::filesystem::remove_all(dir);
}

TEST(FileIo, AnInterruptRemovesTheTemporary) {
  // a child process half-way through a write gets SIGTERM (then SIGINT): it dies of the signal,
  // and neither the temporary nor a changed file is left
  const std::string dir = test::make_temp_dir("fileio");
  const std::string path = dir + "/work.txt";
  ASSERT_TRUE(write_file_atomic(path, "old").ok());
  for (int signal_number : {SIGTERM, SIGINT}) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      Result<AtomicFile> f = AtomicFile::create(path);
      if (!f || !f->write("half of the new").ok()) ::_exit(3);
      ::raise(signal_number);
      ::_exit(4);  // not reached
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
    EXPECT_EQ(WTERMSIG(status), signal_number);
    EXPECT_EQ(*read_file(path), "old");
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++files;
    EXPECT_EQ(files, 1) << "signal " << signal_number;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace marionette
