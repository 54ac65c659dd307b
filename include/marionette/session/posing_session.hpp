// PosingSession: everything the posing window does, without a window.
//
// It takes input as plain events (keys as calls, mouse positions in pixels, see camera.hpp). The
// GLFW window feeds it events and draws it; `marionette render` builds one from the command line
// and draws it the same way; tests drive it directly. It is a façade over parts with one job
// each, which it owns and joins (the parts know only what each call lends them):
//   Character         (character.hpp)  the model, pose, DLS solver (holding the pins) and the
//                     other solver, mode, forward-kinematics clock, IK settings, residual, skin;
//                     one frame's forward kinematics or IK steps
//   MouseGestures     (mouse_gestures.hpp)  press/move/release/scroll, hover, orbit/pan/zoom, the
//                     drag plane, joints posed by hand (joint_drag.hpp); it acts on the session
//                     through GestureTarget
//   pins              (pins.hpp)  removing and moving pins, the points they reach, the pin under
//                     a pixel, pins holding a pose
//   Animator          (animator.hpp)  the clip, playhead, key step, selected key, playback and
//                     the undo/redo snapshots
//   ClipFiles         (clip_files.hpp)  the clip file's path, save and load, autosave, recovery
//   BalanceControl    (balance_control.hpp)  the balance mode on the COM constraint
//   WalkControl       (walk_control.hpp)  the walking controller and the pose it drives
//   RecordingControl  (recording_control.hpp)  V's folder and frame count
//   StatusLine        (status_line.hpp)  the one line of feedback, status() or info()
//   write_session_state (session_state.hpp)  the state JSON
//   mirror (kinematics/mirror.hpp)  the left/right pairs, M and Shift+M
// The session itself owns the camera and its framing in the part of the viewport the window's
// panel leaves free, the viewport, the selection (a joint or a pin), the number keys' list and the
// UI, help and COM toggles, and the rules between parts (what a drag, a scrub or an undo means for
// the mode, the pins and the residual).
//
// Mouse (mouse_gestures.hpp), in both modes: right-drag (or left-drag on empty space) orbits,
// middle-drag or any drag with Shift pans, the wheel zooms. A press on a joint's ring (or Ctrl on
// a link) selects the joint and a drag poses it by hand. In inverse-kinematics mode a left press
// on the body adds a pin at the picked point and drags its target in the view plane; a press on a
// pin's marker selects and drags it, a right-click on it removes it (as Delete does the selected
// pin).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/formats/model.hpp"
#include "marionette/formats/model_list.hpp"
#include "marionette/kinematics/balance.hpp"
#include "marionette/kinematics/dls.hpp"
#include "marionette/kinematics/mirror.hpp"
#include "marionette/kinematics/pin_diagnosis.hpp"
#include "marionette/motion/clip.hpp"
#include "marionette/numerics/result.hpp"
#include "marionette/session/animator.hpp"
#include "marionette/session/balance_control.hpp"
#include "marionette/session/character.hpp"
#include "marionette/session/clip_files.hpp"
#include "marionette/session/modes.hpp"
#include "marionette/session/mouse_gestures.hpp"
#include "marionette/session/pin_kinds.hpp"
#include "marionette/session/recording_control.hpp"
#include "marionette/session/session_state.hpp"
#include "marionette/session/status_line.hpp"
#include "marionette/session/walk_control.hpp"
#include "marionette/view/camera.hpp"
#include "marionette/view/picking.hpp"

namespace marionette {

struct SkinMesh;

class PosingSession {
 public:
  // Pixels the cursor may move between press and release for the press to count as a click.
  static constexpr double kClickSlop = MouseGestures::kClickSlop;
  // Pixels from a pin's marker centre within which the cursor grabs that pin.
  static constexpr double kPinGrabRadius = MouseGestures::kPinGrabRadius;
  // Pixels from a joint's centre within which the cursor grabs its ring.
  static constexpr double kJointGrabRadius = MouseGestures::kJointGrabRadius;
  // IK steps per frame: the default and the range the window's slider allows.
  static constexpr int kDefaultIkSteps = Character::kDefaultIkSteps;
  static constexpr int kMinIkSteps = Character::kMinIkSteps;
  static constexpr int kMaxIkSteps = Character::kMaxIkSteps;
  // Range of the damping delta the window's slider allows, length^2.
  static constexpr double kMinDamping = Character::kMinDamping;
  static constexpr double kMaxDamping = Character::kMaxDamping;
  // Longest time step update() accepts, seconds (a stalled frame does not jump the animation).
  static constexpr double kMaxTimeStep = 0.1;

  PosingSession(Model model, const Viewport& viewport);
  ~PosingSession();
  PosingSession(PosingSession&&) noexcept;
  PosingSession& operator=(PosingSession&&) noexcept;

  // --- the character
  const Model& model() const { return character_.model(); }
  const Skeleton& skeleton() const { return character_.skeleton(); }
  const Pose& pose() const { return character_.pose(); }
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
  PoseMode mode() const { return character_.mode(); }
  // Entering inverse mode freezes the pose where the animation had it.
  void set_mode(PoseMode mode);
  void toggle_mode();  // Space
  // R: in forward mode restarts the animation, in inverse mode returns to the rest pose (the
  // pins stay and pull it back toward their targets).
  void reset_pose();
  void clear_pins();  // C
  // Every pin removed without an undo step, as if none had been made: for a pose or pins given on
  // the command line, which replace the feet a standing character plants on entering IK mode.
  void start_without_pins();
  bool help_visible() const { return help_visible_; }
  void set_help_visible(bool visible) { help_visible_ = visible; }
  void toggle_help() { help_visible_ = !help_visible_; }  // H
  // Tab: the window's panel (all of its UI) shown or hidden; the camera frames the character in
  // what the panel leaves free (set_panel).
  bool ui_visible() const { return ui_visible_; }
  void toggle_ui();
  // The COM marker: the checkbox or --com, and always while balance is on.
  bool show_com() const { return show_com_ || balance() != BalanceMode::kOff; }
  void set_show_com(bool show) { show_com_ = show; }
  // The skin (S): when visible, the skinned mesh (skin.hpp) is drawn and picked instead of the
  // rigid links, so a press on the skin pins the link that owns it most. Showing it makes the
  // current character's skin the first time; if it cannot have one, that fails (status() says
  // why) and the links stay. A new character gets its own skin while the skin is visible.
  bool skin_visible() const { return character_.skin_visible(); }
  Result<void> set_skin_visible(bool visible);
  void toggle_skin();  // S
  // The current character's skin, nullptr if not made (yet).
  const SkinMesh* skin() const { return character_.skin(); }

  // --- state set directly (command line, tests)
  // Sets q (one value per DOF, clamped into the limits) and runs forward kinematics.
  Result<void> set_q(std::vector<double> q) { return character_.set_q(std::move(q)); }
  // The forward-kinematics clock, seconds; setting it in forward mode poses the model.
  double animation_time() const { return character_.animation_time(); }
  void set_animation_time(double seconds) { character_.set_animation_time(seconds); }
  // Adds the pin as it is (held or pulled); refuses one on no link or with a non-finite point or
  // target (false, status() says why).
  bool add_pin(const Pin& pin);
  bool remove_pin(int index);
  // Moves pin `index`'s target (as a drag would); false if there is no such pin or the target is
  // not finite.
  bool set_pin_target(int index, const Vec3& target);
  const std::vector<Pin>& pins() const { return character_.constraints().pins; }
  // The world point where pin i's body point is now.
  Vec3 reached(int pin) const;

  // --- held and pulled pins, the feet (pin_kinds.hpp, grounding.hpp)
  // A pin made by a click is held; the one being dragged is pulled, and held again once its point
  // has settled within PinKinds::kSettled of its target. Standing characters (the humanoid, the
  // bug) enter inverse mode with their feet planted: held pins where they stand.
  static constexpr double kPinShownError = 1e-3;  // metres: pin errors the panel shows
  // T: pin `index` held <-> pulled (an undoable edit); false if there is no such pin.
  bool toggle_pin_kind(int index);
  // The pin T acts on: the one under the cursor, else the one being dragged, else the newest;
  // -1 if there is none.
  int pin_for_toggle() const;
  // Whether the character stands (a free root and legs), so that F plants its feet.
  bool standing() const { return standing_; }
  // F: held pins on the feet where they are now, replacing the pins the feet had (an undoable
  // edit; enters inverse mode). False for a character that does not stand (status() says so).
  bool plant_feet();
  // Why pin `index` misses its target by more than kPinShownError (pin_diagnosis.hpp); kNone
  // within it, in forward mode, or for no such pin.
  PinMiss pin_miss(int index) const;

  // --- the view
  OrbitCamera& camera() { return camera_; }
  const OrbitCamera& camera() const { return camera_; }
  const Viewport& viewport() const { return viewport_; }
  void set_viewport(const Viewport& viewport);
  // The default camera for this character, framing it in free_area() (framing.hpp). F and Home.
  void frame_model();
  // The window's panel as it was last drawn, viewport pixels (empty: not drawn). When the part of
  // the viewport it leaves free changes (a resize, a section opened or closed, Tab), the camera
  // frames the character there again if it still has the default framing; a camera the user moved
  // keeps its view and only its lens shift follows, so the character stays in the free part.
  void set_panel(const PixelRect& panel);
  const PixelRect& panel() const { return panel_; }
  // The part of the viewport the character is framed in (free_area in framing.hpp).
  const PixelRect& free_area() const { return free_area_; }
  // Whether the camera is the default framing (the user has not orbited, panned or zoomed since).
  bool camera_framed() const;
  // The character's projected bounds now (its posed bounds' corners), viewport pixels.
  PixelRect screen_box() const;

  // --- mouse (pixels from the viewport's top-left corner; mouse_gestures.hpp)
  void mouse_down(MouseButton button, const Vec2& pixel, const Modifiers& modifiers);
  void mouse_down(MouseButton button, const Vec2& pixel, bool shift) {
    mouse_down(button, pixel, Modifiers{shift, false, false});
  }
  void mouse_move(const Vec2& pixel);
  void mouse_up(MouseButton button, const Vec2& pixel);
  void mouse_leave() { gestures_.mouse_leave(); }  // the cursor left the window: nothing hovered
  void scroll(double wheel_steps);                 // positive: toward the target
  // The pin whose marker (target or body point) is nearest `pixel` within kPinGrabRadius, or -1.
  // Always -1 in forward mode, where pins are neither shown nor used.
  int pin_at(const Vec2& pixel) const;
  int hovered_link() const { return gestures_.hovered_link(); }  // inverse mode; or -1
  int hovered_pin() const { return gestures_.hovered_pin(); }
  int hovered_joint() const { return gestures_.hovered_joint(); }
  int dragged_pin() const { return gestures_.dragged_pin(); }
  // The joint whose ring is nearest `pixel` within kJointGrabRadius, or -1.
  int joint_at(const Vec2& pixel) const;

  // --- the selection: one joint or one pin (a press on it selects it; a click on empty space,
  // or another character, clears it)
  int selected_joint() const { return selected_joint_; }  // -1 for none
  void select_joint(int joint);
  int selected_pin() const { return selected_pin_; }  // -1 for none
  void select_pin(int pin);
  // Delete: removes the selected pin (undoable); false if none is selected.
  bool remove_selected_pin();

  // --- posing joints by hand (mouse_gestures.hpp, the panel's sliders)
  // Sets DOF k (clamped into its limits) as the selected joint's slider does: the character enters
  // inverse mode if it was animating, and the pins hold the new pose. Group a slider's drag with
  // begin_edit() / end_edit().
  void set_dof(int k, double value);
  // The joint being posed by a drag, or -1 (the IK steps wait while it is).
  int posed_joint() const { return gestures_.posed_joint(); }

  // --- mirror (M, Shift+M; kinematics/mirror.hpp)
  // Whether the character has left/right joints to mirror (else mirror_unavailable() says why).
  bool can_mirror() const { return mirror_ok_; }
  const std::string& mirror_unavailable() const { return mirror_why_; }
  // Copies one side's pose onto the other, mirrored across the sagittal plane (an undoable edit;
  // the character enters inverse mode and the pins hold the new pose). Fails, saying why, for a
  // character without left/right names, or while walking or playing.
  Result<void> mirror(MirrorDirection direction);

  // --- time
  // One frame of dt seconds (clamped to kMaxTimeStep): playback poses the character from the
  // clip; walking steps the walker; otherwise forward mode advances and samples the model's
  // motion (its clip if it has one, else its sine animation: sample_model_motion) and inverse
  // mode takes ik_steps_per_frame() solver steps toward the pins, if any. The autosave counts
  // the unclamped time.
  void update(double dt_seconds);

  // --- settings and status
  double damping() const { return character_.damping(); }
  void set_damping(double delta) { character_.set_damping(delta); }  // clamped into [kMin, kMax]
  int ik_steps_per_frame() const { return character_.ik_steps_per_frame(); }
  // Clamped into [kMinIkSteps, kMaxIkSteps].
  void set_ik_steps_per_frame(int steps) { character_.set_ik_steps_per_frame(steps); }
  // The largest pin error after the last update or pin change, metres (0 without pins).
  double residual() const { return character_.residual(); }
  // The last failure (a model that did not load, a missing number key) as one line, or "".
  const std::string& status() const { return status_.status(); }
  const DlsSolver& solver() const { return character_.solver(); }
  // The last success message (a saved clip, a restored autosave, a started walk), or "". A new
  // message replaces status() and the other way round, so the panel shows one line.
  const std::string& info() const { return status_.info(); }
  // A message from the window (a finished recording, a saved screenshot) for info().
  void set_info(std::string message) { status_.note(std::move(message)); }
  // How much of the message line shows (1 while fresh, fading to 0 a few seconds later:
  // status_line.hpp) and its age, seconds.
  double message_opacity() const { return status_.opacity(); }
  double message_age() const { return status_.age(); }

  // --- keyframes: K, P and the panel's timeline (animator.hpp)
  // The session's clip is for the current character (emptied when the character changes). Every
  // change to it, to the pins or to the pose by a drag is an edit that undo() reverses.
  static constexpr double kDefaultKeyStep = Animator::kDefaultKeyStep;  // seconds
  static constexpr double kMinKeyStep = Animator::kMinKeyStep;          // seconds
  static constexpr double kMaxKeyStep = Animator::kMaxKeyStep;          // seconds
  static constexpr double kMaxKeyTime = Animator::kMaxKeyTime;          // seconds
  static constexpr int kMaxUndo = Animator::kMaxUndo;                   // edits kept for undo
  const Clip& clip() const { return animator_.clip(); }
  // Where the next key goes and where playback is, seconds.
  double playhead() const { return animator_.playhead(); }
  // Scrubbing: moves the playhead (clamped into [0, kMaxKeyTime]) and, when the clip has keys,
  // poses the character as the clip has it there. Posing from the timeline enters inverse mode (so
  // the animation does not overwrite the pose) and moves the pins' targets to where their points
  // now are (so they hold the pose instead of pulling it back).
  void set_playhead(double seconds);
  double key_step() const { return animator_.key_step(); }
  // Clamped into [kMinKeyStep, kMaxKeyStep].
  void set_key_step(double seconds) { animator_.set_key_step(seconds); }
  int selected_key() const { return animator_.selected_key(); }  // -1 for none
  // K: stores the current pose as a key at the playhead (replacing a key at that very time),
  // selects it and advances the playhead by key_step(). Stops playback.
  void store_key() { animator_.store_key(animated(), status_); }
  // Selects key i, moves the playhead to it and poses the character with it (as set_playhead).
  // -1 selects none.
  void select_key(int index);
  // Moves key i to `seconds`; fails (status() says why) for a negative, non-finite or too late
  // time or one another key already has. The key stays selected.
  Result<void> move_key(int index, double seconds) {
    return animator_.move_key(animated(), index, seconds, status_);
  }
  void delete_key(int index) { animator_.delete_key(animated(), index); }
  // Overwrites key i's pose with the current pose.
  void repose_key(int index) { animator_.repose_key(animated(), index, status_); }
  bool playing() const { return animator_.playing(); }
  // P: plays the clip from the playhead (from its first key if the playhead is past the last),
  // looping, in either mode; pauses where it is. Needs a key (status() says so otherwise).
  void toggle_playback();

  // --- undo and redo (Ctrl+Z, Ctrl+Shift+Z)
  // An edit is the clip, q, the pins and the selection as they were before it. begin_edit() and
  // end_edit() group the changes between them into one edit (a finished drag is one edit; a
  // group without changes is none); the session does so itself for mouse drags.
  void begin_edit() { animator_.begin_edit(animated()); }
  void end_edit() { animator_.end_edit(); }
  bool can_undo() const { return animator_.can_undo(); }
  bool can_redo() const { return animator_.can_redo(); }
  int undo_depth() const { return animator_.undo_depth(); }
  int redo_depth() const { return animator_.redo_depth(); }
  bool undo();  // false if there is nothing to undo (or a drag is under way)
  bool redo();

  // --- the clip file (Ctrl+S, Ctrl+O; clip_files.hpp)
  // Default: "<model file stem>.clip" in the working directory.
  const std::filesystem::path& clip_path() const { return clip_files_.clip_path(); }
  void set_clip_path(std::filesystem::path path) { clip_files_.set_clip_path(std::move(path)); }
  // Saves the clip atomically to clip_path(); on failure the file is untouched and status() has
  // the error. A successful save removes the autosave (the work is safe).
  Result<void> save_clip() { return clip_files_.save(animator_, status_); }
  // Loads clip_path() (it must fit this character); on failure nothing changes and status() has
  // the one-line error. Undoable.
  Result<void> load_clip() { return clip_files_.load(animator_, animated(), status_); }
  // Whether the clip has changes since it was last saved or loaded.
  bool clip_modified() const { return clip_files_.modified(animator_.revision()); }

  // --- glTF export (Ctrl+E; gltf_export.hpp)
  // clip_path() with the extension .glb.
  std::filesystem::path gltf_path() const;
  // Writes the character as drawn (the skin when it is shown, else the rigid shapes) and the
  // clip (this one if it has keys, else the model's own motion) as glTF 2.0 to gltf_path(),
  // atomically; info() says what was written, status() why not.
  Result<void> export_gltf();

  // --- autosave (the clip, every interval, atomically, to a recovery file per character)
  static constexpr double kDefaultAutosaveSeconds = ClipFiles::kDefaultAutosaveSeconds;
  // Autosave is off until a directory is set (the window sets one; tests use their own).
  void set_autosave(std::filesystem::path directory,
                    double interval_seconds = kDefaultAutosaveSeconds) {
    clip_files_.set_autosave(std::move(directory), interval_seconds);
  }
  // The recovery file for the current character, "" with autosave off.
  std::filesystem::path autosave_file() const { return clip_files_.autosave_file(); }
  // Writes the recovery file now if the clip changed since the last one (removes it if the clip
  // is now empty). The window calls it on exit; update() calls it every interval.
  void flush_autosave() { clip_files_.flush_autosave(animator_, status_); }
  // Looks for a recovery file for the current character: restores it when the clip is empty (an
  // undoable edit; info() says so), otherwise offers it (recovery_offered()). An unreadable one is
  // left alone and status() says why.
  void check_recovery() { clip_files_.check_recovery(animator_, animated(), status_); }
  bool recovery_offered() const { return clip_files_.recovery_offered(); }
  Result<void> restore_recovery() {
    return clip_files_.restore_recovery(animator_, animated(), status_);
  }
  void discard_recovery() { clip_files_.discard_recovery(status_); }  // deletes the file

  // --- balance (B; balance_control.hpp)
  BalanceMode balance() const { return balance_.mode(); }
  // Switching to kFixed holds the COM's floor projection where it is now. Any mode but kOff shows
  // the centre of mass. Refused while walking (status() says why).
  void set_balance(BalanceMode mode);
  // B: off <-> the last mode used (kFixed at first).
  void toggle_balance() { set_balance(balance_.toggled()); }
  // The support polygon (floor xy, counter-clockwise) of the pins on the floor: targets within
  // support_floor_height() of z = 0. Fewer than 3 points: no polygon.
  std::vector<Point2> support() const { return balance_.support(character_); }
  double support_floor_height() const { return BalanceControl::floor_height(skeleton()); }

  // --- walking (G, arrow keys; walk_control.hpp)
  static constexpr double kTurnStep = WalkControl::kTurnStep;        // rad/s per arrow key press
  static constexpr double kMaxTurnRate = WalkControl::kMaxTurnRate;  // rad/s
  static constexpr double kSpeedFactor = WalkControl::kSpeedFactor;  // per Up/Down press
  bool walking() const { return walk_.walking(); }
  // G: starts the walking controller (walk.hpp) from the rest pose in inverse mode, its pins
  // replacing the user's (an undoable edit), or stops it (its pins removed, the pose kept). Fails
  // for characters it cannot walk (status() says why: "walking is not available for ...").
  Result<void> toggle_walking();
  // Left/Right: turn rate +-kTurnStep (positive: left); Up/Down: speed x/÷ kSpeedFactor. Only
  // while walking.
  void steer(int steps) { walk_.steer(steps); }
  void change_speed(int steps) { walk_.change_speed(steps, skeleton().characteristic_length()); }
  double walk_speed() const { return walk_.speed(); }          // m/s, 0 when not walking
  double walk_turn_rate() const { return walk_.turn_rate(); }  // rad/s
  double walk_distance() const { return walk_.distance(); }    // metres covered since G

  // --- solver and its settings (the panel)
  // "dls" (the default) or any of solver_names(); on failure (fabrik on a tree) it stays and
  // status() says why.
  const std::string& solver_name() const { return character_.solver_name(); }
  Result<void> set_solver(std::string_view name);
  // What the chosen solver cannot honour of the current constraints or settings, or "".
  std::string solver_limitations() const { return character_.solver_limitations(walking()); }
  const std::vector<double>& joint_weights() const { return character_.joint_weights(); }
  // weight > 0, clamped into [kMinJointWeight, kMaxJointWeight]
  void set_joint_weight(int dof, double weight) { character_.set_joint_weight(dof, weight); }
  static constexpr double kMinJointWeight = Character::kMinJointWeight;
  static constexpr double kMaxJointWeight = Character::kMaxJointWeight;
  static constexpr double kRestPull = Character::kRestPull;  // the rest pull's gain when on
  bool rest_pull() const { return character_.rest_pull(); }
  void set_rest_pull(bool on) { character_.set_rest_pull(on); }

  // --- recording (V; recording_control.hpp): the window writes a PNG per frame while this is on
  bool recording() const { return recording_.recording(); }
  // Starting makes a new folder "<model>-rec-NNN" under recording_root() (default: the working
  // directory) and counts frames from 1; failure to make it leaves recording off (status()).
  void toggle_recording();
  void set_recording_root(std::filesystem::path root) { recording_.set_root(std::move(root)); }
  const std::filesystem::path& recording_dir() const { return recording_.dir(); }
  int recorded_frames() const { return recording_.frames(); }
  // The file for the next frame ("frame_000001.png", ...), counted.
  std::filesystem::path next_frame_path() { return recording_.next_frame_path(); }
  // Stops recording with the error a frame's write gave.
  void recording_failed(const std::string& error) { recording_.failed(error, status_); }

 private:
  class GestureBridge;

  // The character as the animator keys and restores it, for one call.
  AnimatedCharacter animated() {
    return {character_.skeleton(), character_.pose(), character_.constraints().pins};
  }
  void checkpoint() { animator_.checkpoint(animated()); }
  // After an undo or redo: restored pins are shown (inverse mode), the residual is current.
  void restored();
  // The clip posed the character: the pins (and a fixed COM) hold that pose.
  void pose_from_clip();
  void hold_pose_with_pins();
  // The free area after a change of the viewport, the panel or the UI's visibility.
  void refresh_free_area();
  // A pose set by hand (a joint's drag or slider, a mirror): animation stops, pins hold it.
  void posed_by_hand();
  // Ends the gesture under way (a drag's pin settles as on release).
  void cancel_gesture();
  // Entering inverse mode (or a new character in it) with no pins: a standing one's feet planted.
  void plant_feet_if_standing();

  Character character_;
  MouseGestures gestures_;
  PinKinds pin_kinds_;
  bool standing_ = false;
  Animator animator_;
  ClipFiles clip_files_;
  BalanceControl balance_;
  WalkControl walk_;
  RecordingControl recording_;
  StatusLine status_;
  ModelList model_list_;
  bool help_visible_ = false;
  bool show_com_ = false;
  bool ui_visible_ = true;
  OrbitCamera camera_;
  OrbitCamera framed_camera_;  // the default framing last set
  Viewport viewport_;
  PixelRect panel_, free_area_;
  int selected_joint_ = -1, selected_pin_ = -1;
  MirrorMap mirror_;
  bool mirror_ok_ = false;
  std::string mirror_why_;
};

}  // namespace marionette
