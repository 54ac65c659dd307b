// MouseGestures: the posing session's mouse, as gestures on what a GestureTarget lends it.
//
// Mouse, in both modes: right-drag (or left-drag on empty space) orbits, middle-drag or any drag
// with Shift pans, the wheel zooms. While pins can be edited (inverse mode, not walking or
// playing) a left press on the body adds a pin at the picked point (its target starts at the
// point) and drags its target in a plane (drag_plane): for a planar mechanism its plane of
// motion through the pin's point, so the target stays where the mechanism can reach; for any
// other character the plane through the target perpendicular to the view direction. Releasing
// leaves the pin. A press on a pin's marker (its target or its body point)
// drags that pin's target, and a click on it (left or right, released within kClickSlop pixels)
// removes it. A new pin and its drag, or a pin's drag, is one edit (begin_edit ... end_edit).
// Otherwise clicks only move the view. It owns the gesture under way, its drag plane and what
// the cursor hovers.
#pragma once

#include "marionette/kinematics/constraints.hpp"
#include "marionette/session/modes.hpp"
#include "marionette/view/camera.hpp"
#include "marionette/view/picking.hpp"

namespace marionette {

// What the gestures act on (the posing session implements it): the view, the pins, picking and
// the undo history's edits.
class GestureTarget {
 public:
  virtual ~GestureTarget() = default;
  virtual OrbitCamera& camera() = 0;
  virtual const Viewport& viewport() const = 0;
  // The character's size, metres (the zoom's limits are multiples of it).
  virtual double character_size() const = 0;
  // Whether the pins are shown and hovered (inverse mode).
  virtual bool pins_shown() const = 0;
  // Whether a press may add, drag or remove pins (also not walking or playing).
  virtual bool pins_editable() const = 0;
  // The pin whose marker is under `pixel`, or -1.
  virtual int pin_at(const Vec2& pixel) const = 0;
  // The character under `pixel`.
  virtual PickHit pick_at(const Vec2& pixel) const = 0;
  virtual int pin_count() const = 0;
  virtual Vec3 pin_target(int pin) const = 0;
  virtual void add_pin(const Pin& pin) = 0;
  virtual void move_pin_target(int pin, const Vec3& target) = 0;
  virtual void remove_pin(int pin) = 0;
  // Where the pin's body point is now (its target by default).
  virtual Vec3 pin_point(int pin) const { return pin_target(pin); }
  // A pin's drag starts and ends (the dragged pin is pulled meanwhile: pin_kinds.hpp).
  virtual void drag_started(int /*pin*/) {}
  virtual void drag_ended(int /*pin*/) {}
  // For a planar mechanism, the normal of its plane of motion (every joint axis); false if the
  // character is not one.
  virtual bool motion_plane(Vec3& /*normal*/) const { return false; }
  // The undo history: group edits, and record the state before a change.
  virtual void begin_edit() = 0;
  virtual void checkpoint() = 0;
  virtual void end_edit() = 0;
};

class MouseGestures {
 public:
  // Pixels the cursor may move between press and release for the press to count as a click.
  static constexpr double kClickSlop = 4.0;
  // Pixels from a pin's marker centre within which the cursor grabs that pin.
  static constexpr double kPinGrabRadius = 9.0;
  // A planar mechanism is dragged in its plane of motion unless the view ray meets that plane
  // more obliquely than this (|cos| between the ray and the plane's normal below it): then in the
  // plane facing the camera.
  static constexpr double kMinPlaneCosine = 0.1;
  // Zoom limits as multiples of the character's size, so every model stays reachable.
  static constexpr double kMinZoomDistance = 0.05;  // x characteristic length
  static constexpr double kMaxZoomDistance = 40.0;  // x characteristic length

  // Pixels from the viewport's top-left corner.
  void mouse_down(GestureTarget& target, MouseButton button, const Vec2& pixel, bool shift);
  void mouse_move(GestureTarget& target, const Vec2& pixel);
  void mouse_up(GestureTarget& target, MouseButton button, const Vec2& pixel);
  void mouse_leave() { clear_hover(); }                    // nothing is hovered
  void scroll(GestureTarget& target, double wheel_steps);  // positive: toward the target

  int hovered_link() const { return hovered_link_; }  // under the cursor, or -1
  int hovered_pin() const { return hovered_pin_; }
  int dragged_pin() const { return gesture_ == Gesture::kDragPin ? gesture_pin_ : -1; }
  bool dragging_pin() const { return gesture_ == Gesture::kDragPin; }

  // Drops the gesture under way (playback, walking or another mode took over).
  void cancel() { gesture_ = Gesture::kNone; }
  void clear_hover() { hovered_link_ = hovered_pin_ = -1; }
  // For a new character: no gesture, no hover, no drag edit open (its undo history is new).
  void reset();
  // Pin `index` was removed: a gesture on it ends, later pins' indices shift down.
  void pin_removed(int index);
  // Every pin was removed.
  void pins_cleared();
  void forget_hovered_pin() { hovered_pin_ = -1; }

 private:
  enum class Gesture { kNone, kPendingPinClick, kDragPin, kOrbit, kPan };

  void start_drag(GestureTarget& target, int pin, const Vec2& grab_pixel);
  // The plane a pin is dragged in (see the header comment), through `point` with `normal`.
  static void drag_plane(GestureTarget& target, int pin, const Ray& grab, Vec3& point,
                         Vec3& normal);
  void open_drag_edit(GestureTarget& target);
  void close_drag_edit(GestureTarget& target);
  void update_hover(const GestureTarget& target, const Vec2& pixel);

  Gesture gesture_ = Gesture::kNone;
  MouseButton gesture_button_ = MouseButton::kLeft;
  int gesture_pin_ = -1;
  Vec2 press_pixel_{0.0}, last_pixel_{0.0};
  Vec3 drag_plane_point_{0.0}, drag_plane_normal_{0.0}, drag_offset_{0.0};
  bool drag_edit_open_ = false;  // begin_edit() done for the drag, end_edit() not yet
  int hovered_link_ = -1;
  int hovered_pin_ = -1;
};

}  // namespace marionette
