// ClipFiles: the animator's clip on disk (Ctrl+S, Ctrl+O) and its autosave.
//
// It owns the clip file's path (default "<model file stem>.clip" in the working directory), the
// revisions of the clip the file and the recovery file hold, and the autosave: the clip written
// every interval, atomically, to a recovery file per character in the autosave directory, and
// offered or restored when that character comes back. The clip itself is the animator's.
#pragma once

#include <filesystem>
#include <string>

#include "marionette/numerics/result.hpp"
#include "marionette/session/animator.hpp"
#include "marionette/session/status_line.hpp"

namespace marionette {

class ClipFiles {
 public:
  static constexpr double kDefaultAutosaveSeconds = 60.0;

  // For a new character, named `stem` in file names (model_stem): its default clip path and
  // recovery file name, nothing saved yet, no recovery offered (the autosave directory and
  // interval stay).
  void reset(std::string stem);

  // --- the clip file
  const std::filesystem::path& clip_path() const { return clip_path_; }
  void set_clip_path(std::filesystem::path path) { clip_path_ = std::move(path); }
  // Saves the animator's clip atomically to clip_path(); on failure the file is untouched and
  // the line has the error. A successful save removes the autosave (the work is safe).
  Result<void> save(const Animator& animator, StatusLine& line);
  // Loads clip_path() (it must fit the character) into the animator as an edit; on failure
  // nothing changes and the line has the one-line error.
  Result<void> load(Animator& animator, const AnimatedCharacter& c, StatusLine& line);
  // Whether a clip of this revision has changes since it was last saved or loaded.
  bool modified(long revision) const { return revision != saved_revision_; }

  // --- autosave
  // Autosave is off until a directory is set (the window sets one; tests use their own).
  void set_autosave(std::filesystem::path directory,
                    double interval_seconds = kDefaultAutosaveSeconds);
  bool autosaving() const { return !autosave_dir_.empty(); }
  // The recovery file for the current character, "" with autosave off.
  std::filesystem::path autosave_file() const;
  // Counts wall-clock time (dt_seconds, unclamped); true when an interval has passed.
  bool autosave_due(double dt_seconds);
  // Writes the recovery file now if the clip changed since the last one (removes it if the clip
  // is now empty); a failure goes to the line.
  void flush_autosave(const Animator& animator, StatusLine& line);
  // Looks for the character's recovery file: restores it when the clip is empty (an undoable
  // edit; the line says so), otherwise offers it (recovery_offered()). An unreadable one is left
  // alone and the line says why.
  void check_recovery(Animator& animator, const AnimatedCharacter& c, StatusLine& line);
  bool recovery_offered() const { return recovery_offered_; }
  Result<void> restore_recovery(Animator& animator, const AnimatedCharacter& c, StatusLine& line);
  void discard_recovery(StatusLine& line);  // deletes the recovery file

 private:
  Result<void> write_autosave(const Clip& clip) const;

  std::string stem_;  // the character's name in file names (model_stem)
  std::filesystem::path clip_path_;
  long saved_revision_ = 0, autosaved_revision_ = 0;
  std::filesystem::path autosave_dir_;
  double autosave_interval_ = kDefaultAutosaveSeconds;
  double autosave_elapsed_ = 0.0;
  bool recovery_offered_ = false;
};

}  // namespace marionette
