// Animator: the posing session's keyframes, playback and undo (the animator's workflow, docs in
// README.md): K, P and the panel's timeline, Ctrl+Z and Ctrl+Shift+Z.
//
// It owns the clip for the current character, the playhead, the key step, the selected key, the
// playback flag and the undo and redo snapshots. It keys and restores a character the session
// lends it for one call (AnimatedCharacter: the skeleton, the pose and the pins); what else a
// change means (the mode, the pins' hold, the residual) the session does. An edit is the clip, q,
// the pins and the selection as they were before it; begin_edit() and end_edit() group the
// changes between them into one edit (a group without changes is none).
#pragma once

#include <memory>
#include <vector>

#include "marionette/kinematics/constraints.hpp"
#include "marionette/kinematics/pose.hpp"
#include "marionette/motion/clip.hpp"
#include "marionette/numerics/result.hpp"
#include "marionette/session/status_line.hpp"

namespace marionette {

// What the animator keys and restores, lent by the session for one call: the skeleton, its pose
// (q, with forward kinematics kept current) and the pins (the solver's constraints hold them).
struct AnimatedCharacter {
  const Skeleton& skeleton;
  Pose& pose;
  std::vector<Pin>& pins;
};

class Animator {
 public:
  static constexpr double kDefaultKeyStep = 1.0;  // seconds the playhead advances after K
  static constexpr double kMinKeyStep = 0.05;     // seconds
  static constexpr double kMaxKeyStep = 10.0;     // seconds
  static constexpr double kMaxKeyTime = 3600.0;   // seconds, the latest time a key may have
  static constexpr int kMaxUndo = 200;            // edits kept for undo

  Animator();
  ~Animator();
  Animator(Animator&&) noexcept;
  Animator& operator=(Animator&&) noexcept;

  // For a new character: an empty clip named for it, the playhead at 0, no key selected,
  // stopped, no history (the key step stays).
  void reset(const Skeleton& skeleton);
  const Clip& clip() const { return clip_; }
  // Names the clip's content: every change gives it a new number, and undo and redo bring back
  // the number of the content they restore; a file compares it with the one it holds
  // (clip_files.hpp). Edits of the pose or the pins alone keep it.
  long revision() const { return revision_; }

  // --- keys
  // Where the next key goes and where playback is, seconds.
  double playhead() const { return playhead_; }
  // Moves the playhead (clamped into [0, kMaxKeyTime]); true if the clip is now to pose the
  // character there (it has keys and is not playing). A non-finite time changes nothing.
  bool set_playhead(double seconds);
  double key_step() const { return key_step_; }
  void set_key_step(double seconds);                  // clamped into [kMinKeyStep, kMaxKeyStep]
  int selected_key() const { return selected_key_; }  // -1 for none
  // Selects key i and stops playback (true), or selects none for -1 or no such key (false).
  bool select_key(int index);
  // K: stores the character's q as a key at the playhead (replacing a key at that very time),
  // selects it and advances the playhead by key_step(). Stops playback.
  void store_key(const AnimatedCharacter& c, StatusLine& line);
  // Moves key i to `seconds`; fails (line says why) for a negative, non-finite or too late time
  // or one another key already has. The key stays selected.
  Result<void> move_key(const AnimatedCharacter& c, int index, double seconds, StatusLine& line);
  void delete_key(const AnimatedCharacter& c, int index);
  // Overwrites key i's pose with the character's q.
  void repose_key(const AnimatedCharacter& c, int index, StatusLine& line);
  // Replaces the whole clip (a file was loaded) as an edit: no key selected, stopped, the
  // playhead a key step after its last key.
  void replace_clip(const AnimatedCharacter& c, Clip clip);

  // --- playback
  bool playing() const { return playing_; }
  // P: plays from the playhead (from the first key if the playhead is outside the keys), looping;
  // false (line says why) without keys or while walking.
  bool play(bool walking, StatusLine& line);
  void pause() { playing_ = false; }
  // While playing, advances the playhead by dt seconds, looping over the keys; false when not
  // playing (playback stops when the clip has no keys).
  bool advance(double dt);
  // Poses the character as the clip has it at the playhead (q and forward kinematics).
  void pose_at_playhead(const Skeleton& skeleton, Pose& pose) const;

  // --- undo and redo
  // Records an edit: the state before a change (unless a group is open and has one already).
  void checkpoint(const AnimatedCharacter& c);
  void begin_edit(const AnimatedCharacter& c);
  void end_edit();
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  int undo_depth() const { return static_cast<int>(undo_.size()); }
  int redo_depth() const { return static_cast<int>(redo_.size()); }
  // Restores the state before the last edit (clip, selection, playhead, the character's q posed
  // and its pins), stopped; false if there is nothing to undo.
  bool undo(const AnimatedCharacter& c, StatusLine& line);
  bool redo(const AnimatedCharacter& c, StatusLine& line);

 private:
  struct Snapshot {
    Clip clip;
    std::vector<double> q;
    std::vector<Pin> pins;
    int selected_key = -1;
    double playhead = 0.0;
    long revision = 0;  // the clip's revision, which undo and redo restore with it
  };
  Snapshot snapshot(const AnimatedCharacter& c) const;
  void restore(const AnimatedCharacter& c, const Snapshot& snap);
  // Restores the last of `from` and pushes the state it replaced onto `to`; false if `from` is
  // empty.
  bool step_history(std::vector<Snapshot>& from, std::vector<Snapshot>& to,
                    const AnimatedCharacter& c);
  // A new clip content: a revision no other content had (undo and redo bring back old ones, so a
  // clip undone to what was saved reads as unmodified, and a pin's undo as unchanged).
  void clip_changed() { revision_ = ++last_revision_; }
  void playhead_after_last_key();

  Clip clip_;
  long revision_ = 0;
  long last_revision_ = 0;  // the largest revision given out
  double playhead_ = 0.0;
  double key_step_ = kDefaultKeyStep;
  int selected_key_ = -1;
  bool playing_ = false;
  std::vector<Snapshot> undo_, redo_;
  int edit_depth_ = 0;
  std::unique_ptr<Snapshot> pending_edit_;  // the state at begin_edit(), until the first change
};

}  // namespace marionette
