#include "marionette/formats/clip_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>

#include "marionette/formats/file_io.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// Every field of two clips, bit for bit.
void expect_same_clip(const Clip& a, const Clip& b) {
  EXPECT_EQ(a.model, b.model);
  EXPECT_EQ(a.end, b.end);
  EXPECT_EQ(a.dof_names, b.dof_names);
  ASSERT_EQ(a.keys.size(), b.keys.size());
  for (std::size_t i = 0; i < a.keys.size(); ++i) {
    EXPECT_EQ(std::signbit(a.keys[i].time), std::signbit(b.keys[i].time));
    EXPECT_EQ(a.keys[i].time, b.keys[i].time) << "key " << i;
    EXPECT_EQ(a.keys[i].q, b.keys[i].q) << "key " << i;
  }
}

// A clip for the mixed tree with numbers that are hard to print: thirds, tiny, huge, negative.
Clip awkward_clip() {
  const Skeleton s = test::make_mixed_tree();
  Clip clip = make_clip(s, "Mixed tree, for tests");
  clip.end = ClipEnd::kLoop;
  std::mt19937 rng(3);
  for (int i = 0; i < 5; ++i) {
    std::vector<double> q = test::random_q(s, rng, 3.0);
    q[0] = 1.0 / 3.0;
    q[1] = 1e-300 * (i + 1);
    q[2] = -123456789.123456789;
    set_key(clip, 0.1 * i + 1.0 / 7.0, q);
  }
  return clip;
}

TEST(ClipFile, FormatThenParseIsExact) {
  const Clip clip = awkward_clip();
  const std::string text = format_clip(clip);
  const Result<Clip> back = parse_clip(text, "awkward.clip");
  ASSERT_TRUE(back.ok()) << back.error() << "\n" << text;
  expect_same_clip(clip, *back);
  EXPECT_EQ(format_clip(*back), text);  // and the text is stable
}

TEST(ClipFile, SaveThenLoadIsExact) {
  const std::string dir = test::make_temp_dir("clipfile");
  const std::string path = dir + "/wave.clip";
  const Clip clip = awkward_clip();
  ASSERT_TRUE(save_clip_file(clip, path).ok());
  const Skeleton s = test::make_mixed_tree();
  const Result<Clip> back = load_clip_file(path, &s);
  ASSERT_TRUE(back.ok()) << back.error();
  expect_same_clip(clip, *back);
  std::filesystem::remove_all(dir);
}

TEST(ClipFile, EmptyClipAndNoDofModelsRoundTrip) {
  Clip clip;
  clip.model = "";
  const Result<Clip> empty = parse_clip(format_clip(clip), "empty.clip");
  ASSERT_TRUE(empty.ok()) << empty.error();
  expect_same_clip(clip, *empty);
  set_key(clip, 0.0, {});
  set_key(clip, 2.5, {});
  const Result<Clip> two = parse_clip(format_clip(clip), "fixed.clip");
  ASSERT_TRUE(two.ok()) << two.error();
  expect_same_clip(clip, *two);
}

TEST(ClipFile, TheDocumentedExampleLoadsForArm2) {
  // the first code block of docs/clips.md, so the documentation cannot drift from the parser
  const Result<std::string> doc = read_file(test::models_dir() + "/../docs/clips.md");
  ASSERT_TRUE(doc.ok()) << doc.error();
  const std::size_t start = doc->find("```\n") + 4;
  const std::string example = doc->substr(start, doc->find("```", start) - start);
  const Model arm = test::load_bundled("arm2.model");
  const Result<Clip> clip = parse_clip(example, "docs/clips.md", &arm.skeleton);
  ASSERT_TRUE(clip.ok()) << clip.error();
  EXPECT_EQ(clip->model, "Two-link planar arm");
  EXPECT_EQ(clip->end, ClipEnd::kLoop);
  ASSERT_EQ(clip->keys.size(), 4u);
  EXPECT_EQ(clip->keys[2].time, 1.25);
  EXPECT_EQ(clip->keys[2].q, (std::vector<double>{0.7854, -1.2}));
}

TEST(ClipFile, CommentsBlankLinesAndCrLfAreFine) {
  const char* text =
      "# a clip\r\n\r\nmarionette-clip 1\r\nmodel  Arm  # trailing comment\r\n"
      "dofs a b\r\n\tkey 0 1 2 # first\r\nkey +1.5 -1e-3 3\r\n";
  const Result<Clip> clip = parse_clip(text, "crlf.clip");
  ASSERT_TRUE(clip.ok()) << clip.error();
  EXPECT_EQ(clip->model, "Arm");
  EXPECT_EQ(clip->end, ClipEnd::kClamp);
  ASSERT_EQ(clip->keys.size(), 2u);
  EXPECT_EQ(clip->keys[1].time, 1.5);
  EXPECT_EQ(clip->keys[1].q, (std::vector<double>{-1e-3, 3}));
}

TEST(ClipFile, MalformedFilesNameTheLine) {
  struct Case {
    const char* text;
    const char* error;
  };
  const char* const head = "marionette-clip 1\nmodel Arm\ndofs a b\n";
  const std::string h(head);
  const std::string texts[] = {
      "model Arm\n",
      "marionette-clip 2\n",
      h + "key 0 1\n",
      h + "key 0 1 x\n",
      h + "key 1 0 0\nkey 1 0 0\n",
      h + "key 0 0 nan\n",
      h + "frame 0 0 0\n",
      h + "end bounce\n",
      h + "dofs a b\n",
      h + "key 0 0 0\nend loop\n",
      "marionette-clip 1\nmodel Arm\nkey 0 0 0\n",
      "marionette-clip 1\ndofs a b\nkey 0 0 0\n",
      "marionette-clip 1\nmodel Arm\ndofs a b a\n",
      "marionette-clip 1\nmodel Arm\n\n# no dofs\n",
      "",
      h + "marionette-clip 1\n",
  };
  const char* const errors[] = {
      "bad.clip:1: expected 'marionette-clip 1' as the first line, got 'model'",
      "bad.clip:1: unsupported clip format version '2', expected 1",
      "bad.clip:4: expected 3 numbers after 'key' (the time, then 2 values, one per DOF), got 2",
      "bad.clip:4: expected a number for DOF 'b', got 'x'",
      "bad.clip:5: key time '1' is not after the previous key's 1 (times must increase)",
      "bad.clip:4: expected a number for DOF 'b', got 'nan'",
      "bad.clip:4: unknown keyword 'frame' (expected one of: model, end, dofs, key)",
      "bad.clip:4: expected 'clamp' or 'loop' after 'end', got 'bounce'",
      "bad.clip:4: 'dofs' given twice (first at line 3)",
      "bad.clip:5: 'end' must come before the first key",
      "bad.clip:3: expected a 'dofs' line (the DOF names) before the first key",
      "bad.clip:3: expected a 'model' line before the first key",
      "bad.clip:3: DOF name 'a' appears twice",
      "bad.clip:4: expected a 'dofs' line (the DOF names)",
      "bad.clip:1: expected 'marionette-clip 1' as the first line, got nothing",
      "bad.clip:4: 'marionette-clip' may only be the first line",
  };
  static_assert(std::size(texts) == std::size(errors));
  for (std::size_t i = 0; i < std::size(texts); ++i) {
    const Result<Clip> r = parse_clip(texts[i], "bad.clip");
    ASSERT_FALSE(r.ok()) << "case " << i << " parsed:\n" << texts[i];
    EXPECT_EQ(r.error(), errors[i]) << "case " << i;
  }
}

TEST(ClipFile, DofsMustMatchTheModelWhenOneIsGiven) {
  const Model arm = test::load_bundled("arm2.model");
  const Result<Clip> renamed = parse_clip(
      "marionette-clip 1\nmodel Arm\n# comment\ndofs shoulder elbow.x\n", "w.clip", &arm.skeleton);
  ASSERT_FALSE(renamed.ok());
  EXPECT_EQ(renamed.error(),
            "w.clip:4: DOF 1 is 'elbow.x' in the clip but 'elbow' in the model 'Two-link planar "
            "arm'");
  const Result<Clip> fewer =
      parse_clip("marionette-clip 1\nmodel Arm\ndofs shoulder\n", "w.clip", &arm.skeleton);
  ASSERT_FALSE(fewer.ok());
  EXPECT_EQ(fewer.error(),
            "w.clip:3: the clip has 1 DOF but the model 'Two-link planar arm' has 2");
  // without a model the same header is fine
  EXPECT_TRUE(parse_clip("marionette-clip 1\nmodel Arm\ndofs shoulder\n", "w.clip").ok());
}

TEST(ClipFile, LoadErrorsNameTheFile) {
  EXPECT_EQ(load_clip_file("/nonexistent/a.clip").error(),
            "/nonexistent/a.clip: cannot open (No such file or directory)");
}

TEST(ClipFile, SaveRefusesWhatCouldNotBeReadBack) {
  const std::string dir = test::make_temp_dir("clipfile");
  const std::string path = dir + "/bad.clip";
  Clip clip;
  clip.model = "m";
  clip.dof_names = {"two words"};
  EXPECT_EQ(save_clip_file(clip, path).error(),
            path + ": DOF name 'two words' cannot be written (it must be one word without '#')");
  clip.dof_names = {"a"};
  clip.keys = {{1.0, {0.0}}, {0.5, {0.0}}};
  EXPECT_EQ(save_clip_file(clip, path).error(),
            path + ": key 1: times must be finite and increase");
  EXPECT_FALSE(std::filesystem::exists(path));
  std::filesystem::remove_all(dir);
}

// The files in `dir`, to show a failed save left no temporary behind.
int file_count(const std::string& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++n;
  return n;
}

TEST(ClipFile, AWriteErrorDuringSaveKeepsTheOldFile) {
  // A real write error part way through the new content: the process's file size limit
  // (RLIMIT_FSIZE) makes write() fail with EFBIG once the temporary file reaches 100 bytes. This
  // works for root too, unlike a read-only directory. SIGXFSZ is ignored so that write() returns
  // the error instead of the signal ending the test.
  const std::string dir = test::make_temp_dir("clipfile");
  const std::string path = dir + "/keep.clip";
  Clip old_clip;
  old_clip.model = "old";
  ASSERT_TRUE(save_clip_file(old_clip, path).ok());
  const Result<std::string> before = read_file(path);
  ASSERT_TRUE(before.ok());

  const Clip big = awkward_clip();  // well over 100 bytes
  ASSERT_GT(format_clip(big).size(), 1000u);
  struct rlimit saved;
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = 100;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const Result<void> r = save_clip_file(big, path);
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);

  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), path + ": write failed (File too large)");
  EXPECT_EQ(*read_file(path), *before);  // the old content, whole
  EXPECT_TRUE(parse_clip(*read_file(path), path).ok());
  EXPECT_EQ(file_count(dir), 1);  // no temporary left behind
  std::filesystem::remove_all(dir);
}

TEST(ClipFile, AnUnwritableTemporaryKeepsTheOldFile) {
  // The temporary is PATH.tmp-XXXXXX beside the file. With a 250-character file name the file
  // itself can exist but its temporary's name is over the 255-byte limit, so the save fails
  // before writing anything, and the old file must still be there.
  const std::string dir = test::make_temp_dir("clipfile");
  const std::string path = dir + "/" + std::string(245, 'c') + ".clip";
  Clip old_clip;
  old_clip.model = "old";
  std::ofstream(path) << format_clip(old_clip);  // not write_file_atomic: it cannot, here
  const Result<void> r = save_clip_file(awkward_clip(), path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), path + ": cannot write (File name too long)");
  const Result<Clip> still = load_clip_file(path);
  ASSERT_TRUE(still.ok()) << still.error();
  EXPECT_EQ(still->model, "old");
  EXPECT_EQ(file_count(dir), 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace marionette
