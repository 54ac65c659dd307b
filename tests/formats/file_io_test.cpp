#include "marionette/formats/file_io.hpp"

#include <gtest/gtest.h>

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
  EXPECT_EQ(read_file("/tmp").error(), "/tmp: is a directory, expected a file");
}

}  // namespace
}  // namespace marionette
