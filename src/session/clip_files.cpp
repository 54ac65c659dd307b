// The animator's clip file and its autosave: saving, loading, the recovery file per character.
#include "marionette/session/clip_files.hpp"

#include <cmath>
#include <system_error>

#include "marionette/formats/clip_file.hpp"

namespace marionette {

void ClipFiles::reset(std::string stem) {
  stem_ = std::move(stem);
  clip_path_ = stem_ + ".clip";
  saved_revision_ = autosaved_revision_ = 0;
  autosave_elapsed_ = 0.0;
  recovery_offered_ = false;
}

// --- the clip file

Result<void> ClipFiles::save(const Animator& animator, StatusLine& line) {
  if (clip_path_.empty()) {
    line.fail("no clip file to save to");
    return make_error(line.status());
  }
  Result<void> saved = save_clip_file(animator.clip(), clip_path_);
  if (!saved) {
    line.fail("cannot save the clip: " + saved.error());
    return make_error(line.status());
  }
  saved_revision_ = animator.revision();
  // the work is safe in the file: the recovery file would only offer it again
  if (!autosave_dir_.empty()) {
    std::error_code ec;
    std::filesystem::remove(autosave_file(), ec);
    autosaved_revision_ = animator.revision();
  }
  line.note("saved " + std::to_string(animator.clip().keys.size()) + " keys to " +
            clip_path_.string());
  return {};
}

Result<void> ClipFiles::load(Animator& animator, const AnimatedCharacter& c, StatusLine& line) {
  Result<Clip> loaded = load_clip_file(clip_path_, &c.skeleton);
  if (!loaded) {
    line.fail(loaded.error());
    return make_error(line.status());
  }
  animator.replace_clip(c, std::move(loaded).value());
  saved_revision_ = animator.revision();
  line.note("loaded " + std::to_string(animator.clip().keys.size()) + " keys from " +
            clip_path_.string());
  return {};
}

// --- autosave

void ClipFiles::set_autosave(std::filesystem::path directory, double interval_seconds) {
  autosave_dir_ = std::move(directory);
  autosave_interval_ =
      std::isfinite(interval_seconds) && interval_seconds > 0.0 ? interval_seconds : 1.0;
  autosave_elapsed_ = 0.0;
}

std::filesystem::path ClipFiles::autosave_file() const {
  if (autosave_dir_.empty()) return {};
  return autosave_dir_ / (stem_ + ".clip");
}

bool ClipFiles::autosave_due(double dt_seconds) {
  if (autosave_dir_.empty() || !std::isfinite(dt_seconds) || dt_seconds <= 0.0) return false;
  autosave_elapsed_ += dt_seconds;
  if (autosave_elapsed_ < autosave_interval_) return false;
  autosave_elapsed_ = 0.0;
  return true;
}

Result<void> ClipFiles::write_autosave(const Clip& clip) const {
  std::error_code ec;
  if (clip.keys.empty()) {
    std::filesystem::remove(autosave_file(), ec);
    return {};
  }
  std::filesystem::create_directories(autosave_dir_, ec);
  if (ec) return make_error(autosave_dir_.string() + ": " + ec.message());
  return save_clip_file(clip, autosave_file());
}

void ClipFiles::flush_autosave(const Animator& animator, StatusLine& line) {
  if (autosave_dir_.empty() || animator.revision() == autosaved_revision_) return;
  Result<void> written = write_autosave(animator.clip());
  if (!written) {
    line.fail("autosave failed: " + written.error());
    return;
  }
  autosaved_revision_ = animator.revision();
}

void ClipFiles::check_recovery(Animator& animator, const AnimatedCharacter& c, StatusLine& line) {
  recovery_offered_ = false;
  const std::filesystem::path file = autosave_file();
  std::error_code ec;
  if (file.empty() || !std::filesystem::exists(file, ec)) return;
  Result<Clip> loaded = load_clip_file(file, &c.skeleton);
  if (!loaded) {
    line.fail("autosave not restored: " + loaded.error());
    return;
  }
  if (loaded->keys.empty()) return;
  if (!animator.clip().keys.empty()) {
    recovery_offered_ = true;
    line.note("an autosave of this character's clip is there: Restore in the timeline");
    return;
  }
  Result<void> restored = restore_recovery(animator, c, line);
  (void)restored;  // it loaded a moment ago; restore_recovery says so if not
}

Result<void> ClipFiles::restore_recovery(Animator& animator, const AnimatedCharacter& c,
                                         StatusLine& line) {
  const std::filesystem::path file = autosave_file();
  Result<Clip> loaded = load_clip_file(file, &c.skeleton);
  recovery_offered_ = false;
  if (!loaded) {
    line.fail("autosave not restored: " + loaded.error());
    return make_error(line.status());
  }
  animator.replace_clip(c, std::move(loaded).value());
  autosaved_revision_ = animator.revision();  // what the file holds; still unsaved
  line.note("restored " + std::to_string(animator.clip().keys.size()) + " keys from the autosave " +
            file.string());
  return {};
}

void ClipFiles::discard_recovery(StatusLine& line) {
  std::error_code ec;
  std::filesystem::remove(autosave_file(), ec);
  recovery_offered_ = false;
  autosaved_revision_ = -1;  // the current clip is not in the file any more
  line.note("autosave discarded");
}

}  // namespace marionette
