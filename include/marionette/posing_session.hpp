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

#include "marionette/camera.hpp"
#include "marionette/dls.hpp"
#include "marionette/json_writer.hpp"
#include "marionette/model.hpp"
#include "marionette/model_list.hpp"
#include "marionette/result.hpp"

namespace marionette {

enum class PoseMode { kForward, kInverse };

// "fk" / "ik".
const char* pose_mode_name(PoseMode mode);
// Parses "fk" / "ik"; false if neither.
bool parse_pose_mode(std::string_view text, PoseMode& out);

enum class MouseButton { kLeft, kRight, kMiddle };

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
  bool show_com() const { return show_com_; }
  void set_show_com(bool show) { show_com_ = show; }

  // --- state set directly (command line, tests)
  // Sets q (one value per DOF, clamped into the limits) and runs forward kinematics.
  Result<void> set_q(std::vector<double> q);
  // The forward-kinematics clock, seconds; setting it in forward mode poses the model.
  double animation_time() const { return animation_time_; }
  void set_animation_time(double seconds);
  void add_pin(const Pin& pin);
  bool remove_pin(int index);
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

 private:
  enum class Gesture { kNone, kPendingPinClick, kDragPin, kOrbit, kPan };

  void pose_for_mode();
  void update_hover(const Vec2& pixel);
  void start_drag(int pin, const Vec2& grab_pixel);
  void refresh_residual();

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
  std::string status_;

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
// fov_y), viewport [w, h], damping, ik_steps_per_frame, animation_time.
void write_session_state(JsonWriter& json, const PosingSession& session);

}  // namespace marionette
