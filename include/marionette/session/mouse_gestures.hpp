// MouseGestures: the posing session's mouse, as gestures on what a GestureTarget lends it.
//
// What a press does, first match wins:
//   - middle button, or Shift: pan;
//   - on a pin's marker (within markers::kPinGrabRadius of its target or body point: the drawn
//     ring plus 4 px), whenever pins are shown: never an orbit. Left selects the pin and a drag
//     moves its target in the drag plane (for a planar mechanism its plane of motion through
//     the pin's point, so the target stays where the mechanism can reach; otherwise the plane
//     through the target facing the camera); right and released within kClickSlop
//     removes it; while pins cannot be edited (walking, playing) it does nothing;
//   - on a joint's ring (markers::kJointGrabRadius), on the selected joint's limit arc, or on a
//     link with Ctrl held: selects that joint, and a drag poses it by hand (joint_drag.hpp) as one
//     edit; left button only, not while walking or playing;
//   - left on the body while pins can be edited: adds a pin at the picked point (its target starts
//     there) and drags it;
//   - otherwise: orbit (the eye kept above the floor unless Ctrl or Alt is held); a left click on
//     empty space clears the selection.
// A new pin and its drag, a pin's drag and a joint's drag are each one edit (begin_edit ...
// end_edit). The wheel zooms. It owns the gesture under way, its drag plane and what the cursor
// hovers.
#pragma once

#include <memory>
#include <vector>

#include "marionette/kinematics/constraints.hpp"
#include "marionette/kinematics/pose.hpp"
#include "marionette/session/modes.hpp"
#include "marionette/view/camera.hpp"
#include "marionette/view/markers.hpp"
#include "marionette/view/picking.hpp"

namespace marionette {

class JointDrag;

// The modifier keys held at a press.
struct Modifiers {
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
};

// What the gestures act on (the posing session implements it): the view, the pins, the joints,
// picking and the undo history's edits.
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
  virtual void select_pin(int pin) = 0;  // -1: none
  // --- the joints
  // Whether joints may be selected and posed by hand (not walking or playing).
  virtual bool joints_posable() const = 0;
  // The joint whose ring is under `pixel`, or -1.
  virtual int joint_at(const Vec2& pixel) const = 0;
  // The selected joint's limit arc under `pixel` (an index of its joint_limit_marks), or -1.
  virtual int selected_arc_at(const Vec2& pixel) const = 0;
  virtual const Skeleton& skeleton() const = 0;
  virtual const Pose& pose() const = 0;
  virtual int selected_joint() const = 0;
  virtual void select_joint(int joint) = 0;  // -1: none
  // A joint posed by hand: begun at the drag's start, new values for the whole q while it moves,
  // ended at the release.
  virtual void begin_joint_pose() = 0;
  virtual void set_joint_values(const std::vector<double>& q) = 0;
  virtual void end_joint_pose() = 0;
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
  static constexpr double kPinGrabRadius = markers::kPinGrabRadius;
  // Pixels from a joint's centre within which the cursor grabs its ring.
  static constexpr double kJointGrabRadius = markers::kJointGrabRadius;
  // A planar mechanism is dragged in its plane of motion unless the view ray meets that plane
  // more obliquely than this (|cos| between the ray and the plane's normal below it): then in the
  // plane facing the camera.
  static constexpr double kMinPlaneCosine = 0.1;
  // Zoom limits as multiples of the character's size, so every model stays reachable.
  static constexpr double kMinZoomDistance = 0.05;  // x characteristic length
  static constexpr double kMaxZoomDistance = 40.0;  // x characteristic length

  MouseGestures();
  ~MouseGestures();
  MouseGestures(MouseGestures&&) noexcept;
  MouseGestures& operator=(MouseGestures&&) noexcept;

  // Pixels from the viewport's top-left corner.
  void mouse_down(GestureTarget& target, MouseButton button, const Vec2& pixel,
                  const Modifiers& modifiers);
  void mouse_move(GestureTarget& target, const Vec2& pixel);
  void mouse_up(GestureTarget& target, MouseButton button, const Vec2& pixel);
  void mouse_leave() { clear_hover(); }                    // nothing is hovered
  void scroll(GestureTarget& target, double wheel_steps);  // positive: toward the target

  int hovered_link() const { return hovered_link_; }  // under the cursor, or -1
  int hovered_pin() const { return hovered_pin_; }
  int hovered_joint() const { return hovered_joint_; }
  int dragged_pin() const { return gesture_ == Gesture::kDragPin ? gesture_pin_ : -1; }
  bool dragging_pin() const { return gesture_ == Gesture::kDragPin; }
  // The joint being posed by hand, or -1.
  int posed_joint() const;
  // Whether a drag is changing the pose or the pins (undo waits for its release).
  bool editing() const { return dragging_pin() || posed_joint() >= 0; }

  // Drops the gesture under way (playback, walking or another mode took over).
  void cancel();
  void clear_hover() { hovered_link_ = hovered_pin_ = hovered_joint_ = -1; }
  // For a new character: no gesture, no hover, no drag edit open (its undo history is new).
  void reset();
  // Pin `index` was removed: a gesture on it ends, later pins' indices shift down.
  void pin_removed(int index);
  // Every pin was removed.
  void pins_cleared();
  void forget_hovered_pin() { hovered_pin_ = -1; }

 private:
  enum class Gesture {
    kNone,
    kPendingPin,        // left press on a pin: a drag moves it
    kPendingPinRemove,  // right press on a pin: a click removes it
    kHold,              // a press on a pin that cannot be edited: nothing
    kDragPin,
    kPendingJoint,  // press on a joint's ring, its arc, or Ctrl on a link: a drag poses it
    kDragJoint,
    kOrbit,
    kPan,
  };

  void start_drag(GestureTarget& target, int pin, const Vec2& grab_pixel);
  void start_joint_drag(GestureTarget& target);
  // The plane a pin is dragged in (see the header comment), through `point` with `normal`.
  static void drag_plane(GestureTarget& target, int pin, const Ray& grab, Vec3& point,
                         Vec3& normal);
  void open_drag_edit(GestureTarget& target);
  void close_drag_edit(GestureTarget& target);
  void update_hover(const GestureTarget& target, const Vec2& pixel);
  void orbit_by(GestureTarget& target, const Vec2& delta);

  Gesture gesture_ = Gesture::kNone;
  MouseButton gesture_button_ = MouseButton::kLeft;
  Modifiers modifiers_;
  int gesture_pin_ = -1;
  int gesture_joint_ = -1, gesture_arc_ = -1;
  std::unique_ptr<JointDrag> joint_drag_;
  Vec2 press_pixel_{0.0}, last_pixel_{0.0};
  Vec3 drag_plane_point_{0.0}, drag_plane_normal_{0.0}, drag_offset_{0.0};
  bool drag_edit_open_ = false;  // begin_edit() done for the drag, end_edit() not yet
  int hovered_link_ = -1;
  int hovered_pin_ = -1;
  int hovered_joint_ = -1;
};

// The plane a dragged pin's target moves in: through `target`, square to the view direction.
struct DragPlane {
  Vec3 point{0.0}, normal{0.0, 1.0, 0.0};
};
DragPlane drag_plane(const OrbitCamera& camera, const Vec3& target);

// The joint a Ctrl+press on `link` selects: the link's own, or its nearest ancestor with a ring;
// -1 if none moves.
int joint_for_link(const Skeleton& skeleton, int link);

}  // namespace marionette
