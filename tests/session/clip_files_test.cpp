// The clip files alone, with an animator: save and load (modified until saved, a failed load
// changes nothing), the autosave's wall clock, and the recovery file restored or offered.
#include "marionette/session/clip_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "keyed_chain.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

// The chain, its animator and the files, in a directory of their own.
struct Files : test::KeyedChain {
  ClipFiles files;
  std::filesystem::path dir = test::make_temp_dir("clip_files");

  Files() : KeyedChain(2) { files.reset("chain"); }
  ~Files() { std::filesystem::remove_all(dir); }
};

TEST(ClipFiles, SavedClipsLoadBackAndAFailedLoadChangesNothing) {
  Files f;
  EXPECT_EQ(f.files.clip_path(), "chain.clip");
  f.files.set_clip_path(f.dir / "a.clip");
  f.animator.store_key(f.character(), f.line);
  EXPECT_TRUE(f.files.modified(f.animator.revision()));
  ASSERT_TRUE(f.files.save(f.animator, f.line)) << f.line.status();
  EXPECT_FALSE(f.files.modified(f.animator.revision()));
  EXPECT_NE(f.line.info().find("saved 1 keys"), std::string::npos) << f.line.info();
  // a missing file: the clip and the history stay
  f.files.set_clip_path(f.dir / "missing.clip");
  const int depth = f.animator.undo_depth();
  EXPECT_FALSE(f.files.load(f.animator, f.character(), f.line));
  EXPECT_FALSE(f.line.status().empty());
  EXPECT_EQ(f.animator.undo_depth(), depth);
  EXPECT_EQ(f.animator.clip().keys.size(), 1u);
  // loading is an edit and leaves the clip unmodified
  f.files.set_clip_path(f.dir / "a.clip");
  f.animator.delete_key(f.character(), 0);
  ASSERT_TRUE(f.files.load(f.animator, f.character(), f.line)) << f.line.status();
  EXPECT_EQ(f.animator.clip().keys.size(), 1u);
  EXPECT_FALSE(f.files.modified(f.animator.revision()));
  EXPECT_EQ(f.animator.undo_depth(), depth + 2);
}

TEST(ClipFiles, TheAutosaveCountsWallClockTimeOnlyWhenADirectoryIsSet) {
  Files f;
  EXPECT_FALSE(f.files.autosave_due(1000.0));  // off
  EXPECT_TRUE(f.files.autosave_file().empty());
  f.files.set_autosave(f.dir / "auto", 1.0);
  EXPECT_EQ(f.files.autosave_file(), f.dir / "auto" / "chain.clip");
  EXPECT_FALSE(f.files.autosave_due(0.6));
  EXPECT_FALSE(f.files.autosave_due(std::nan("")));
  EXPECT_FALSE(f.files.autosave_due(-5.0));
  EXPECT_TRUE(f.files.autosave_due(0.6));   // 1.2 s: due, and the count starts again
  EXPECT_FALSE(f.files.autosave_due(0.6));  // 0.6 s
  // a flush writes the clip once per change; an empty clip removes the file
  f.files.flush_autosave(f.animator, f.line);
  EXPECT_FALSE(std::filesystem::exists(f.files.autosave_file()));
  f.animator.store_key(f.character(), f.line);
  f.files.flush_autosave(f.animator, f.line);
  ASSERT_TRUE(std::filesystem::exists(f.files.autosave_file())) << f.line.status();
  std::filesystem::remove(f.files.autosave_file());
  f.files.flush_autosave(f.animator, f.line);  // no change since
  EXPECT_FALSE(std::filesystem::exists(f.files.autosave_file()));
}

TEST(ClipFiles, ARecoveryFileIsRestoredIntoAnEmptyClipAndOfferedOverAnother) {
  Files f;
  f.files.set_autosave(f.dir, 1.0);
  f.animator.store_key(f.character(), f.line);
  f.animator.store_key(f.character(), f.line);
  f.files.flush_autosave(f.animator, f.line);
  // the same character again, with an empty clip: restored, undoable, still unsaved
  f.animator.reset(f.skeleton);
  f.files.reset("chain");
  f.files.check_recovery(f.animator, f.character(), f.line);
  EXPECT_FALSE(f.files.recovery_offered());
  EXPECT_EQ(f.animator.clip().keys.size(), 2u);
  EXPECT_TRUE(f.animator.can_undo());
  EXPECT_TRUE(f.files.modified(f.animator.revision()));
  // with a clip of its own: offered, then discarded
  f.animator.reset(f.skeleton);
  f.files.reset("chain");
  f.animator.store_key(f.character(), f.line);
  f.files.check_recovery(f.animator, f.character(), f.line);
  EXPECT_TRUE(f.files.recovery_offered());
  EXPECT_EQ(f.animator.clip().keys.size(), 1u);
  f.files.discard_recovery(f.line);
  EXPECT_FALSE(f.files.recovery_offered());
  EXPECT_FALSE(std::filesystem::exists(f.files.autosave_file()));
}

}  // namespace
}  // namespace marionette
