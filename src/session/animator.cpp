// The posing session's keyframes, playback and undo history.
#include "marionette/session/animator.hpp"

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

// Two keys closer than this are at the same time, seconds.
constexpr double kSameKeyTime = 1e-6;

int key_index_at(const Clip& clip, double time) {
  for (int i = 0; i < static_cast<int>(clip.keys.size()); ++i)
    if (std::abs(clip.keys[i].time - time) < kSameKeyTime) return i;
  return -1;
}

}  // namespace

Animator::Animator() = default;
Animator::~Animator() = default;
Animator::Animator(Animator&&) noexcept = default;
Animator& Animator::operator=(Animator&&) noexcept = default;

void Animator::reset(const Skeleton& skeleton) {
  clip_ = make_clip(skeleton, skeleton.name());
  revision_ = last_revision_ = 0;
  playhead_ = 0.0;
  selected_key_ = -1;
  playing_ = false;
  undo_.clear();
  redo_.clear();
  edit_depth_ = 0;
  pending_edit_.reset();
}

// --- keys

bool Animator::set_playhead(double seconds) {
  if (!std::isfinite(seconds)) return false;
  playhead_ = std::clamp(seconds, 0.0, kMaxKeyTime);
  return !clip_.keys.empty() && !playing_;
}

void Animator::set_key_step(double seconds) {
  if (std::isfinite(seconds)) key_step_ = std::clamp(seconds, kMinKeyStep, kMaxKeyStep);
}

bool Animator::select_key(int index) {
  if (index < 0 || index >= static_cast<int>(clip_.keys.size())) {
    selected_key_ = -1;
    return false;
  }
  selected_key_ = index;
  playing_ = false;
  return true;
}

void Animator::store_key(const AnimatedCharacter& c, StatusLine& line) {
  playing_ = false;
  checkpoint(c);
  set_key(clip_, playhead_, c.pose.q);
  selected_key_ = key_index_at(clip_, playhead_);
  clip_changed();
  line.note("key " + std::to_string(selected_key_ + 1) + " of " +
            std::to_string(clip_.keys.size()) + " at " + format_seconds(playhead_));
  playhead_ = std::min(playhead_ + key_step_, kMaxKeyTime);
}

Result<void> Animator::move_key(const AnimatedCharacter& c, int index, double seconds,
                                StatusLine& line) {
  if (index < 0 || index >= static_cast<int>(clip_.keys.size())) {
    line.fail("no key " + std::to_string(index + 1));
    return make_error(line.status());
  }
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds > kMaxKeyTime) {
    line.fail("a key's time must be between 0 and " + format_seconds(kMaxKeyTime));
    return make_error(line.status());
  }
  const int other = key_index_at(clip_, seconds);
  if (other >= 0 && other != index) {
    line.fail("key " + std::to_string(other + 1) + " is already at " + format_seconds(seconds));
    return make_error(line.status());
  }
  if (clip_.keys[static_cast<std::size_t>(index)].time == seconds) return {};
  checkpoint(c);
  std::vector<double> q = std::move(clip_.keys[static_cast<std::size_t>(index)].q);
  clip_.keys.erase(clip_.keys.begin() + index);
  set_key(clip_, seconds, std::move(q));
  selected_key_ = key_index_at(clip_, seconds);
  clip_changed();
  return {};
}

void Animator::delete_key(const AnimatedCharacter& c, int index) {
  if (index < 0 || index >= static_cast<int>(clip_.keys.size())) return;
  checkpoint(c);
  clip_.keys.erase(clip_.keys.begin() + index);
  if (clip_.keys.empty()) playing_ = false;
  selected_key_ = -1;
  clip_changed();
}

void Animator::repose_key(const AnimatedCharacter& c, int index, StatusLine& line) {
  if (index < 0 || index >= static_cast<int>(clip_.keys.size())) return;
  checkpoint(c);
  clip_.keys[static_cast<std::size_t>(index)].q = c.pose.q;
  selected_key_ = index;
  clip_changed();
  line.note("key " + std::to_string(index + 1) + " re-posed");
}

void Animator::replace_clip(const AnimatedCharacter& c, Clip clip) {
  playing_ = false;
  checkpoint(c);
  clip_ = std::move(clip);
  selected_key_ = -1;
  clip_changed();
  playhead_after_last_key();
}

void Animator::playhead_after_last_key() {
  playhead_ = clip_.keys.empty() ? 0.0 : clip_.end_time() + key_step_;
}

// --- playback

bool Animator::play(bool walking, StatusLine& line) {
  if (clip_.keys.empty()) {
    line.fail("no keys to play: K stores the pose as a key");
    return false;
  }
  if (walking) {
    line.fail("stop walking (G) to play the clip");
    return false;
  }
  if (playhead_ < clip_.start_time() || playhead_ >= clip_.end_time())
    playhead_ = clip_.start_time();
  playing_ = true;
  return true;
}

bool Animator::advance(double dt) {
  if (!playing_) return false;
  if (clip_.keys.empty()) {
    playing_ = false;
    return false;
  }
  playhead_ += dt;
  const double length = clip_.duration();
  if (playhead_ > clip_.end_time())
    playhead_ = length > 0.0
                    ? clip_.start_time() + std::fmod(playhead_ - clip_.start_time(), length)
                    : clip_.start_time();
  return true;
}

void Animator::pose_at_playhead(const Skeleton& skeleton, Pose& pose) const {
  sample_clip(skeleton, clip_, playhead_, pose.q);
  forward_kinematics(skeleton, pose);
}

// --- undo and redo

Animator::Snapshot Animator::snapshot(const AnimatedCharacter& c) const {
  return {clip_, c.pose.q, c.pins, selected_key_, playhead_, revision_};
}

void Animator::restore(const AnimatedCharacter& c, const Snapshot& snap) {
  clip_ = snap.clip;
  revision_ = snap.revision;
  selected_key_ = snap.selected_key;
  playhead_ = snap.playhead;
  playing_ = false;
  c.pins = snap.pins;
  c.pose.q = snap.q;
  forward_kinematics(c.skeleton, c.pose);
}

void Animator::checkpoint(const AnimatedCharacter& c) {
  if (edit_depth_ > 0) {
    // inside begin_edit / end_edit: the state at begin_edit, recorded on the first change
    if (!pending_edit_) return;
    undo_.push_back(std::move(*pending_edit_));
    pending_edit_.reset();
  } else {
    undo_.push_back(snapshot(c));
  }
  if (static_cast<int>(undo_.size()) > kMaxUndo) undo_.erase(undo_.begin());
  redo_.clear();
}

void Animator::begin_edit(const AnimatedCharacter& c) {
  if (edit_depth_++ == 0) pending_edit_ = std::make_unique<Snapshot>(snapshot(c));
}

void Animator::end_edit() {
  if (edit_depth_ > 0 && --edit_depth_ == 0) pending_edit_.reset();
}

bool Animator::step_history(std::vector<Snapshot>& from, std::vector<Snapshot>& to,
                            const AnimatedCharacter& c) {
  if (from.empty()) return false;
  to.push_back(snapshot(c));
  restore(c, from.back());
  from.pop_back();
  return true;
}

bool Animator::undo(const AnimatedCharacter& c, StatusLine& line) {
  if (!step_history(undo_, redo_, c)) return false;
  line.note("undone (" + std::to_string(undo_.size()) + " more)");
  return true;
}

bool Animator::redo(const AnimatedCharacter& c, StatusLine& line) {
  if (!step_history(redo_, undo_, c)) return false;
  line.note("redone (" + std::to_string(redo_.size()) + " more)");
  return true;
}

}  // namespace marionette
