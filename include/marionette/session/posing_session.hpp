// PosingSession: everything the posing window does, without a window.
//
// It owns the character (model, pose, DLS solver with its pins), the mode, the orbit camera and
// the mouse gestures, and takes input as plain events (keys as calls, mouse positions in pixels,
// see camera.hpp). The GLFW window feeds it events and draws it; `marionette render` builds one
// from the command line and draws it the same way; tests drive it directly.
//
// Mouse, in both modes: right-drag (or left-drag on empty space) orbits, middle-drag or any drag
// with Shift pans, the wheel zooms. In inverse-kinematics mode a left press on the body adds a pin
// at the picked point (its target starts at the point) and drags its target in the plane through
// the target perpendicular to the view direction; releasing leaves the pin. A press on a pin's
// marker (its target or its body point) drags that pin's target, and a click on it (left or right,
// released within kClickSlop pixels) removes it. In forward-kinematics mode clicks only move the
// view.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "marionette/formats/json_writer.hpp"
#include "marionette/formats/model.hpp"
#include "marionette/formats/model_list.hpp"
#include "marionette/kinematics/balance.hpp"
#include "marionette/kinematics/dls.hpp"
#include "marionette/motion/clip.hpp"
#include "marionette/numerics/result.hpp"
#include "marionette/session/modes.hpp"
#include "marionette/view/camera.hpp"
#include "marionette/view/picking.hpp"

namespace marionette {

class Solver;
class WalkController;
struct SkinMesh;

class PosingSession {
 public:
  // Pixels the cursor may move between press and release for the press to count as a click.
  static constexpr double kClickSlop = 4.0;
  // Pixels from a pin's marker centre within which the cursor grabs that pin.
  static constexpr double kPinGrabRadius = 9.0;
  // IK steps per frame: the default and the range the window's slider allows.
  static constexpr int kDefaultIkSteps = 5;
  static constexpr int kMinIkSteps = 1;
  static constexpr int kMaxIkSteps = 50;
  // Range of the damping delta the window's slider allows, length^2.
  static constexpr double kMinDamping = 1e-8;
  static constexpr double kMaxDamping = 1.0;
  // Longest time step update() accepts, seconds (a stalled frame does not jump the animation).
  static constexpr double kMaxTimeStep = 0.1;

  PosingSession(Model model, const Viewport& viewport);
  ~PosingSession();
  PosingSession(PosingSession&&) noexcept;
  PosingSession& operator=(PosingSession&&) noexcept;

  // --- the character
  const Model& model() const { return *model_; }
  const Skeleton& skeleton() const { return model_->skeleton; }
  const Pose& pose() const { return pose_; }
  // Replaces the character: pins cleared, the animation restarted (forward mode) or the rest pose
  // (inverse mode), damping reset to the model's recommendation, the camera framed on it.
  void set_model(Model model);
  // Loads a character file; on failure keeps the current one and returns the one-line error,
  // which status() also shows.
  Result<void> load_model(const std::filesystem::path& path);
  // The number keys' characters.
  void set_model_list(ModelList list) { model_list_ = std::move(list); }
  const ModelList& model_list() const { return model_list_; }
  // Number key `key` (1..9): loads that bundled character, or says why not (status() too).
  Result<void> select_bundled(int key);

  // --- mode and keys
  PoseMode mode() const { return mode_; }
  // Entering inverse mode freezes the pose where the animation had it.
  void set_mode(PoseMode mode);
  void toggle_mode();  // Space
  // R: in forward mode restarts the animation, in inverse mode returns to the rest pose (the
  // pins stay and pull it back toward their targets).
  void reset_pose();
  void clear_pins();  // C
  bool help_visible() const { return help_visible_; }
  void toggle_help() { help_visible_ = !help_visible_; }  // H
  // The COM marker: the checkbox or --com, and always while balance is on.
  bool show_com() const { return show_com_ || balance_ != BalanceMode::kOff; }
  void set_show_com(bool show) { show_com_ = show; }
  // The skin (S): when visible, the skinned mesh (skin.hpp) is drawn and picked instead of the
  // rigid links, so a press on the skin pins the link that owns it most. Showing it makes the
  // current character's skin the first time; if it cannot have one, that fails (status() says
  // why) and the links stay. A new character gets its own skin while the skin is visible.
  bool skin_visible() const { return skin_visible_; }
  Result<void> set_skin_visible(bool visible);
  void toggle_skin();  // S
  // The current character's skin, nullptr if not made (yet).
  const SkinMesh* skin() const { return skin_.get(); }

  // --- state set directly (command line, tests)
  // Sets q (one value per DOF, clamped into the limits) and runs forward kinematics.
  Result<void> set_q(std::vector<double> q);
  // The forward-kinematics clock, seconds; setting it in forward mode poses the model.
  double animation_time() const { return animation_time_; }
  void set_animation_time(double seconds);
  void add_pin(const Pin& pin);
  bool remove_pin(int index);
  // Moves pin `index`'s target (as a drag would); false if there is no such pin.
  bool set_pin_target(int index, const Vec3& target);
  const std::vector<Pin>& pins() const;
  // The world point where pin i's body point is now.
  Vec3 reached(int pin) const;

  // --- the view
  OrbitCamera& camera() { return camera_; }
  const OrbitCamera& camera() const { return camera_; }
  const Viewport& viewport() const { return viewport_; }
  void set_viewport(const Viewport& viewport);
  // The default camera for this character and viewport (default_camera in camera.hpp).
  void frame_model();

  // --- mouse (pixels from the viewport's top-left corner)
  void mouse_down(MouseButton button, const Vec2& pixel, bool shift);
  void mouse_move(const Vec2& pixel);
  void mouse_up(MouseButton button, const Vec2& pixel);
  void mouse_leave();               // the cursor left the window: nothing is hovered
  void scroll(double wheel_steps);  // positive: toward the target
  // The pin whose marker (target or body point) is nearest `pixel` within kPinGrabRadius, or -1.
  // Always -1 in forward mode, where pins are neither shown nor used.
  int pin_at(const Vec2& pixel) const;
  int hovered_link() const { return hovered_link_; }  // under the cursor, inverse mode; or -1
  int hovered_pin() const { return hovered_pin_; }
  int dragged_pin() const { return gesture_ == Gesture::kDragPin ? gesture_pin_ : -1; }

  // --- time
  // One frame of dt seconds (clamped to kMaxTimeStep): forward mode advances and samples the
  // model's motion (its clip if it has one, else its sine animation: sample_model_motion); inverse
  // mode takes ik_steps_per_frame() solver steps toward the pins, if any.
  void update(double dt_seconds);

  // --- settings and status
  double damping() const;
  void set_damping(double delta);  // clamped into [kMinDamping, kMaxDamping]
  int ik_steps_per_frame() const { return ik_steps_; }
  void set_ik_steps_per_frame(int steps);  // clamped into [kMinIkSteps, kMaxIkSteps]
  // The largest pin error after the last update or pin change, metres (0 without pins).
  double residual() const { return residual_; }
  // The last failure (a model that did not load, a missing number key) as one line, or "".
  const std::string& status() const { return status_; }
  const DlsSolver& solver() const { return *solver_; }
  // The last success message (a saved clip, a restored autosave, a started walk), or "". A new
  // message replaces status() and the other way round, so the panel shows one line.
  const std::string& info() const { return info_; }
  // A message from the window (a finished recording, a saved screenshot) for info().
  void set_info(std::string message) { note(std::move(message)); }

  // --- keyframes: K, P and the panel's timeline (the animator's workflow, docs in README.md)
  // The session's clip is for the current character (emptied when the character changes). Every
  // change to it, to the pins or to the pose by a drag is an edit that undo() reverses.
  static constexpr double kDefaultKeyStep = 1.0;  // seconds the playhead advances after K
  static constexpr double kMinKeyStep = 0.05;     // seconds
  static constexpr double kMaxKeyStep = 10.0;     // seconds
  static constexpr double kMaxKeyTime = 3600.0;   // seconds, the latest time a key may have
  static constexpr int kMaxUndo = 200;            // edits kept for undo
  const Clip& clip() const { return clip_; }
  // Where the next key goes and where playback is, seconds.
  double playhead() const { return playhead_; }
  // Scrubbing: moves the playhead (clamped into [0, kMaxKeyTime]) and, when the clip has keys,
  // poses the character as the clip has it there. Posing from the timeline enters inverse mode (so
  // the animation does not overwrite the pose) and moves the pins' targets to where their points
  // now are (so they hold the pose instead of pulling it back).
  void set_playhead(double seconds);
  double key_step() const { return key_step_; }
  void set_key_step(double seconds);                  // clamped into [kMinKeyStep, kMaxKeyStep]
  int selected_key() const { return selected_key_; }  // -1 for none
  // K: stores the current pose as a key at the playhead (replacing a key at that very time),
  // selects it and advances the playhead by key_step(). Stops playback.
  void store_key();
  // Selects key i, moves the playhead to it and poses the character with it (as set_playhead).
  // -1 selects none.
  void select_key(int index);
  // Moves key i to `seconds`; fails (status() says why) for a negative, non-finite or too late
  // time or one another key already has. The key stays selected.
  Result<void> move_key(int index, double seconds);
  void delete_key(int index);
  // Overwrites key i's pose with the current pose.
  void repose_key(int index);
  bool playing() const { return playing_; }
  // P: plays the clip from the playhead (from its first key if the playhead is past the last),
  // looping, in either mode; pauses where it is. Needs a key (status() says so otherwise).
  void toggle_playback();

  // --- undo and redo (Ctrl+Z, Ctrl+Shift+Z)
  // An edit is the clip, q, the pins and the selection as they were before it. begin_edit() and
  // end_edit() group the changes between them into one edit (a finished drag is one edit; a
  // group without changes is none); the session does so itself for mouse drags.
  void begin_edit();
  void end_edit();
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  int undo_depth() const { return static_cast<int>(undo_.size()); }
  int redo_depth() const { return static_cast<int>(redo_.size()); }
  bool undo();  // false if there is nothing to undo (or a drag is under way)
  bool redo();

  // --- the clip file (Ctrl+S, Ctrl+O)
  // Default: "<model file stem>.clip" in the working directory.
  const std::filesystem::path& clip_path() const { return clip_path_; }
  void set_clip_path(std::filesystem::path path) { clip_path_ = std::move(path); }
  // Saves the clip atomically to clip_path(); on failure the file is untouched and status() has
  // the error. A successful save removes the autosave (the work is safe).
  Result<void> save_clip();
  // Loads clip_path() (it must fit this character); on failure nothing changes and status() has
  // the one-line error. Undoable.
  Result<void> load_clip();
  // Whether the clip has changes since it was last saved or loaded.
  bool clip_modified() const { return clip_revision_ != saved_revision_; }

  // --- autosave (the clip, every interval, atomically, to a recovery file per character)
  static constexpr double kDefaultAutosaveSeconds = 60.0;
  // Autosave is off until a directory is set (the window sets one; tests use their own).
  void set_autosave(std::filesystem::path directory,
                    double interval_seconds = kDefaultAutosaveSeconds);
  // The recovery file for the current character, "" with autosave off.
  std::filesystem::path autosave_file() const;
  // Writes the recovery file now if the clip changed since the last one (removes it if the clip
  // is now empty). The window calls it on exit; update() calls it every interval.
  void flush_autosave();
  // Looks for a recovery file for the current character: restores it when the clip is empty (an
  // undoable edit; info() says so), otherwise offers it (recovery_offered()). An unreadable one is
  // left alone and status() says why.
  void check_recovery();
  bool recovery_offered() const { return recovery_offered_; }
  Result<void> restore_recovery();
  void discard_recovery();  // deletes the recovery file

  // --- balance (B)
  BalanceMode balance() const { return balance_; }
  // Switching to kFixed holds the COM's floor projection where it is now. Any mode but kOff shows
  // the centre of mass.
  void set_balance(BalanceMode mode);
  // B: off <-> the last mode used (kFixed at first).
  void toggle_balance();
  // The support polygon (floor xy, counter-clockwise) of the pins on the floor: targets within
  // support_floor_height() of z = 0. Fewer than 3 points: no polygon.
  std::vector<Point2> support() const;
  double support_floor_height() const;

  // --- walking (G, arrow keys)
  static constexpr double kTurnStep = 0.25;     // rad/s added per arrow key press
  static constexpr double kMaxTurnRate = 1.0;   // rad/s
  static constexpr double kSpeedFactor = 1.25;  // per Up/Down press
  bool walking() const { return walk_ != nullptr; }
  // G: starts the walking controller (walk.hpp) from the rest pose in inverse mode, its pins
  // replacing the user's (an undoable edit), or stops it (its pins removed, the pose kept). Fails
  // for characters it cannot walk (status() says why: "walking is not available for ...").
  Result<void> toggle_walking();
  // Left/Right: turn rate +-kTurnStep (positive: left); Up/Down: speed x/÷ kSpeedFactor. Only
  // while walking.
  void steer(int steps);
  void change_speed(int steps);
  double walk_speed() const;      // m/s, 0 when not walking
  double walk_turn_rate() const;  // rad/s
  double walk_distance() const;   // metres covered since G

  // --- solver and its settings (the panel)
  // "dls" (the default) or any of solver_names(); on failure (fabrik on a tree) it stays and
  // status() says why.
  const std::string& solver_name() const { return solver_name_; }
  Result<void> set_solver(std::string_view name);
  // What the chosen solver cannot honour of the current constraints or settings, or "".
  std::string solver_limitations() const;
  const std::vector<double>& joint_weights() const { return solver_->weights(); }
  void set_joint_weight(int dof, double weight);  // weight > 0, clamped into [kMin, kMax]
  static constexpr double kMinJointWeight = 0.05;
  static constexpr double kMaxJointWeight = 20.0;
  static constexpr double kRestPull = 0.05;  // the rest pull's gain when on (dls.hpp)
  bool rest_pull() const { return solver_->settings().rest_pull > 0.0; }
  void set_rest_pull(bool on);

  // --- recording (V): the window writes a PNG per frame while this is on
  bool recording() const { return recording_; }
  // Starting makes a new folder "<model>-rec-NNN" under recording_root() (default: the working
  // directory) and counts frames from 1; failure to make it leaves recording off (status()).
  void toggle_recording();
  void set_recording_root(std::filesystem::path root) { recording_root_ = std::move(root); }
  const std::filesystem::path& recording_dir() const { return recording_dir_; }
  int recorded_frames() const { return recorded_frames_; }
  // The file for the next frame ("frame_000001.png", ...), counted.
  std::filesystem::path next_frame_path();
  // Stops recording with the error a frame's write gave.
  void recording_failed(const std::string& error);

 private:
  enum class Gesture { kNone, kPendingPinClick, kDragPin, kOrbit, kPan };

  void pose_for_mode();
  void update_hover(const Vec2& pixel);
  PickHit pick_at(const Vec2& pixel) const;  // the skin when visible, else the links
  void start_drag(int pin, const Vec2& grab_pixel);
  void refresh_residual();
  struct Snapshot {
    Clip clip;
    std::vector<double> q;
    std::vector<Pin> pins;
    int selected_key = -1;
    double playhead = 0.0;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& snap);
  void checkpoint();  // records an edit unless one is open (begin_edit)
  void clip_changed() { ++clip_revision_; }
  void pose_from_clip();
  void hold_pose_with_pins();
  void note(std::string message);
  void fail(std::string message);
  Result<void> write_autosave();
  void reset_animator();  // for a new character
  void step_solver();
  struct WalkRun;

  std::unique_ptr<Model> model_;  // on the heap: the solver refers to its skeleton
  std::unique_ptr<DlsSolver> solver_;
  Pose pose_;
  ModelList model_list_;
  PoseMode mode_ = PoseMode::kForward;
  double animation_time_ = 0.0;
  int ik_steps_ = kDefaultIkSteps;
  double residual_ = 0.0;
  bool help_visible_ = false;
  bool show_com_ = false;
  bool skin_visible_ = false;
  std::unique_ptr<SkinMesh> skin_;
  std::string status_;
  std::string info_;

  // keyframes, undo
  Clip clip_;
  double playhead_ = 0.0;
  double key_step_ = kDefaultKeyStep;
  int selected_key_ = -1;
  bool playing_ = false;
  std::vector<Snapshot> undo_, redo_;
  int edit_depth_ = 0;
  std::unique_ptr<Snapshot> pending_edit_;  // the state at begin_edit(), until the first change
  bool drag_edit_open_ = false;
  std::filesystem::path clip_path_;
  long clip_revision_ = 0, saved_revision_ = 0, autosaved_revision_ = 0;
  std::filesystem::path autosave_dir_;
  double autosave_interval_ = kDefaultAutosaveSeconds;
  double autosave_elapsed_ = 0.0;
  bool recovery_offered_ = false;

  // balance, walking, solver, recording
  BalanceMode balance_ = BalanceMode::kOff;
  BalanceMode last_balance_ = BalanceMode::kFixed;
  std::unique_ptr<WalkRun> walk_;
  std::string solver_name_ = "dls";
  std::unique_ptr<Solver> other_solver_;  // the chosen solver when it is not dls
  bool recording_ = false;
  std::filesystem::path recording_root_;
  std::filesystem::path recording_dir_;
  int recorded_frames_ = 0;

  OrbitCamera camera_;
  Viewport viewport_;

  Gesture gesture_ = Gesture::kNone;
  MouseButton gesture_button_ = MouseButton::kLeft;
  int gesture_pin_ = -1;
  Vec2 press_pixel_{0.0}, last_pixel_{0.0};
  Vec3 drag_plane_point_{0.0}, drag_plane_normal_{0.0}, drag_offset_{0.0};
  int hovered_link_ = -1;
  int hovered_pin_ = -1;
};

// Writes the session as fields of an open JSON object: mode, model (file stem), model_name,
// model_file, q, pins (link, body_point, target, reached), camera (yaw, pitch, distance, target,
// fov_y), viewport [w, h], damping, ik_steps_per_frame, animation_time, residual; the animator's
// state: clip (path, modified, keys [{time, q}]), playhead, playing, selected_key, key_step,
// undo_depth, redo_depth, balance, walking, solver, rest_pull, recording, status, info; skin.
void write_session_state(JsonWriter& json, const PosingSession& session);

}  // namespace marionette
