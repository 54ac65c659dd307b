// The mouse gestures alone, on a fake target that records what they do: a press on the body adds
// a pin and drags it in the view plane as one edit; a press near a pin (7 pixels off its centre,
// inside its ring) grabs it and never orbits; a left click selects it and a right-click removes
// it; a press on a joint's ring selects the joint and a drag poses it as one edit; presses that
// cannot pin orbit (the eye above the floor unless Ctrl is held) or pan; the wheel zooms within
// the character's limits.
#include "marionette/session/mouse_gestures.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "test_models.hpp"

namespace marionette {
namespace {

// A target with a body under every pixel left of x = 400 and pins whose markers are their
// targets; it counts the edit calls.
class FakeTarget final : public GestureTarget {
 public:
  OrbitCamera cam;
  Viewport view{800, 600};
  bool editable = true;
  std::vector<Pin> pins;
  int begins = 0, ends = 0, checkpoints = 0;
  std::vector<int> removed;
  int selected_pin_index = -1, selected_joint_index = -1;
  // the joints: arm2, with one ring at `joint_pixel` for joint 1
  Model arm = test::load_bundled("arm2.model");
  Pose arm_pose{arm.skeleton};
  Vec2 joint_pixel{600, 100};
  int joint_poses_begun = 0, joint_poses_ended = 0;

  OrbitCamera& camera() override { return cam; }
  const Viewport& viewport() const override { return view; }
  double character_size() const override { return 2.0; }
  bool pins_shown() const override { return true; }
  bool pins_editable() const override { return editable; }
  int pin_at(const Vec2& pixel) const override {
    for (int i = 0; i < static_cast<int>(pins.size()); ++i)
      if (glm::length(world_to_pixel(cam, view, pins[i].target).pixel - pixel) <=
          MouseGestures::kPinGrabRadius)
        return i;
    return -1;
  }
  PickHit pick_at(const Vec2& pixel) const override {
    PickHit hit;
    if (pixel.x >= 400.0) return hit;
    const Ray ray = pixel_ray(cam, view, pixel);
    hit.link = 2;  // arm2's forearm
    hit.p_world = ray.at(cam.distance);
    hit.p_body = Vec3(0.1, 0.2, 0.3);
    return hit;
  }
  int pin_count() const override { return static_cast<int>(pins.size()); }
  Vec3 pin_target(int pin) const override { return pins[pin].target; }
  void add_pin(const Pin& pin) override { pins.push_back(pin); }
  void move_pin_target(int pin, const Vec3& target) override { pins[pin].target = target; }
  void remove_pin(int pin) override {
    removed.push_back(pin);
    pins.erase(pins.begin() + pin);
  }
  void select_pin(int pin) override { selected_pin_index = pin; }
  bool joints_posable() const override { return editable; }
  int joint_at(const Vec2& pixel) const override {
    return glm::length(pixel - joint_pixel) <= MouseGestures::kJointGrabRadius ? 1 : -1;
  }
  int selected_arc_at(const Vec2&) const override { return -1; }
  const Skeleton& skeleton() const override { return arm.skeleton; }
  const Pose& pose() const override { return arm_pose; }
  int selected_joint() const override { return selected_joint_index; }
  void select_joint(int joint) override { selected_joint_index = joint; }
  void begin_joint_pose() override { ++joint_poses_begun; }
  void set_joint_values(const std::vector<double>& q) override {
    arm_pose.q = q;
    forward_kinematics(arm.skeleton, arm_pose);
  }
  void end_joint_pose() override { ++joint_poses_ended; }
  void begin_edit() override { ++begins; }
  void checkpoint() override { ++checkpoints; }
  void end_edit() override { ++ends; }
};

TEST(MouseGestures, APressOnTheBodyAddsAPinAndDragsItInTheViewPlaneAsOneEdit) {
  FakeTarget t;
  MouseGestures g;
  const Vec2 press(300, 300);
  g.mouse_down(t, MouseButton::kLeft, press, {});
  ASSERT_EQ(t.pins.size(), 1u);
  EXPECT_EQ(t.pins[0].link, 2);
  EXPECT_EQ(g.dragged_pin(), 0);
  EXPECT_EQ(t.begins, 1);
  EXPECT_EQ(t.checkpoints, 1);
  const Vec3 start = t.pins[0].target;
  g.mouse_move(t, press + Vec2(50, -20));
  g.mouse_up(t, MouseButton::kLeft, press + Vec2(50, -20));
  EXPECT_EQ(g.dragged_pin(), -1);
  EXPECT_EQ(t.ends, 1);
  // in the plane through the start perpendicular to the view, under the cursor
  const Vec3 moved = t.pins[0].target - start;
  EXPECT_NEAR(dot(moved, t.cam.forward()), 0.0, 1e-12);
  const Vec2 at = world_to_pixel(t.cam, t.view, t.pins[0].target).pixel;
  EXPECT_NEAR(at.x, 350.0, 1e-6);
  EXPECT_NEAR(at.y, 280.0, 1e-6);
}

TEST(MouseGestures, ALeftClickSelectsAPinARightClickRemovesItAndNeitherOrbits) {
  FakeTarget t;
  MouseGestures g;
  t.pins = {{0, Vec3(0.0), Vec3(0.0)}, {1, Vec3(0.0), Vec3(0.2, 0.0, 0.0)}};
  const Vec2 marker = world_to_pixel(t.cam, t.view, t.pins[1].target).pixel;
  // a left click selects it and removes nothing
  g.mouse_down(t, MouseButton::kLeft, marker, {});
  g.mouse_up(t, MouseButton::kLeft, marker + Vec2(MouseGestures::kClickSlop - 1, 0));
  EXPECT_TRUE(t.removed.empty());
  EXPECT_EQ(t.selected_pin_index, 1);
  EXPECT_EQ(t.checkpoints, 0);
  // a right click removes it: one checkpoint, no edit group
  g.mouse_down(t, MouseButton::kRight, marker, {});
  g.mouse_up(t, MouseButton::kRight, marker + Vec2(MouseGestures::kClickSlop - 1, 0));
  EXPECT_EQ(t.removed, std::vector<int>{1});
  EXPECT_EQ(t.checkpoints, 1);
  EXPECT_EQ(t.begins, 0);
  // a left drag from a pin moves it (one edit), and it is not removed
  const Vec2 first = world_to_pixel(t.cam, t.view, t.pins[0].target).pixel;
  g.mouse_down(t, MouseButton::kLeft, first, {});
  g.mouse_move(t, first + Vec2(30, 0));
  EXPECT_EQ(g.dragged_pin(), 0);
  g.mouse_up(t, MouseButton::kLeft, first + Vec2(30, 0));
  ASSERT_EQ(t.pins.size(), 1u);
  EXPECT_NEAR(world_to_pixel(t.cam, t.view, t.pins[0].target).pixel.x, first.x + 30, 1e-6);
  EXPECT_EQ(t.begins, 1);
  EXPECT_EQ(t.ends, 1);
  // a right drag from a pin neither orbits nor removes it
  const Vec2 now = world_to_pixel(t.cam, t.view, t.pins[0].target).pixel;
  const OrbitCamera before = t.cam;
  g.mouse_down(t, MouseButton::kRight, now, {});
  g.mouse_move(t, now + Vec2(40, 0));
  g.mouse_up(t, MouseButton::kRight, now + Vec2(40, 0));
  EXPECT_EQ(t.cam.yaw, before.yaw);
  EXPECT_EQ(t.pins.size(), 1u);
}

TEST(MouseGestures, APressSevenPixelsOffAPinInsideItsRingGrabsItAndDoesNotOrbit) {
  FakeTarget t;
  MouseGestures g;
  t.pins = {{0, Vec3(0.0), Vec3(0.0)}};
  const Vec2 marker = world_to_pixel(t.cam, t.view, t.pins[0].target).pixel;
  const Vec2 press = marker + Vec2(7, 0);
  const OrbitCamera before = t.cam;
  g.mouse_down(t, MouseButton::kLeft, press, {});
  g.mouse_move(t, press + Vec2(-25, 30));
  EXPECT_EQ(g.dragged_pin(), 0);
  g.mouse_up(t, MouseButton::kLeft, press + Vec2(-25, 30));
  EXPECT_EQ(t.cam.yaw, before.yaw);
  EXPECT_EQ(t.cam.pitch, before.pitch);
  // the target moved with the cursor, keeping its 7-pixel offset from it
  const Vec2 at = world_to_pixel(t.cam, t.view, t.pins[0].target).pixel;
  EXPECT_NEAR(at.x, marker.x - 25, 1e-6);
  EXPECT_NEAR(at.y, marker.y + 30, 1e-6);
  // the grab zone reaches 4 pixels past the drawn ring
  EXPECT_GE(MouseGestures::kPinGrabRadius, markers::kPinDrawnEdge + 4.0);
  // while pins cannot be edited (walking, playing), a press on one still does not orbit
  t.editable = false;
  g.mouse_down(t, MouseButton::kLeft, at + Vec2(0, 7), {});
  g.mouse_move(t, at + Vec2(60, 7));
  g.mouse_up(t, MouseButton::kLeft, at + Vec2(60, 7));
  EXPECT_EQ(t.cam.yaw, before.yaw);
}

TEST(MouseGestures, AJointsRingSelectsItAndADragPosesItAsOneEdit) {
  FakeTarget t;
  MouseGestures g;
  // a click selects it
  g.mouse_down(t, MouseButton::kLeft, t.joint_pixel + Vec2(4, 0), {});
  g.mouse_up(t, MouseButton::kLeft, t.joint_pixel + Vec2(4, 0));
  EXPECT_EQ(t.selected_joint_index, 1);
  EXPECT_EQ(t.begins, 0);
  EXPECT_EQ(t.joint_poses_begun, 0);
  // a drag poses it: one edit, begun and ended, values changed, no pin, no orbit
  const OrbitCamera before = t.cam;
  g.mouse_down(t, MouseButton::kLeft, t.joint_pixel, {});
  g.mouse_move(t, t.joint_pixel + Vec2(0, -20));
  EXPECT_EQ(g.posed_joint(), 1);
  EXPECT_TRUE(g.editing());
  g.mouse_move(t, t.joint_pixel + Vec2(0, -40));
  g.mouse_up(t, MouseButton::kLeft, t.joint_pixel + Vec2(0, -40));
  EXPECT_EQ(g.posed_joint(), -1);
  EXPECT_EQ(t.joint_poses_begun, 1);
  EXPECT_EQ(t.joint_poses_ended, 1);
  EXPECT_EQ(t.begins, 1);
  EXPECT_EQ(t.ends, 1);
  EXPECT_NE(t.arm_pose.q[0], 0.0);
  EXPECT_TRUE(t.pins.empty());
  EXPECT_EQ(t.cam.yaw, before.yaw);
  // Ctrl on a link selects its joint instead of pinning it
  g.mouse_down(t, MouseButton::kLeft, {300, 300}, {false, true, false});
  g.mouse_up(t, MouseButton::kLeft, {300, 300});
  EXPECT_EQ(t.selected_joint_index, 2);  // the forearm's elbow
  EXPECT_TRUE(t.pins.empty());
  // a click on empty space clears the selection
  g.mouse_down(t, MouseButton::kLeft, {500, 500}, {});
  g.mouse_up(t, MouseButton::kLeft, {500, 500});
  EXPECT_EQ(t.selected_joint_index, -1);
}

TEST(MouseGestures, OrbitKeepsTheEyeAboveTheFloorUnlessCtrlIsHeld) {
  FakeTarget t;
  MouseGestures g;
  t.cam.target = {0, 0, 0.3};
  t.cam.distance = 2.0;
  g.mouse_down(t, MouseButton::kRight, {500, 300}, {});
  g.mouse_move(t, {500, -3000});  // far up: the eye would go under the floor
  g.mouse_up(t, MouseButton::kRight, {500, -3000});
  EXPECT_GT(t.cam.eye().z, 0.0);
  EXPECT_NEAR(t.cam.pitch, floor_pitch(t.cam), 1e-12);
  g.mouse_down(t, MouseButton::kRight, {500, 300}, {false, true, false});
  g.mouse_move(t, {500, 200});
  g.mouse_up(t, MouseButton::kRight, {500, 200});
  EXPECT_LT(t.cam.eye().z, 0.0);
}

TEST(MouseGestures, PressesThatCannotPinOrbitAndShiftOrMiddlePans) {
  FakeTarget t;
  MouseGestures g;
  t.editable = false;
  const double yaw = t.cam.yaw;
  g.mouse_down(t, MouseButton::kLeft, {300, 300}, {});
  g.mouse_move(t, {340, 300});
  g.mouse_up(t, MouseButton::kLeft, {340, 300});
  EXPECT_TRUE(t.pins.empty());
  EXPECT_NE(t.cam.yaw, yaw);
  t.editable = true;
  for (const bool shift : {true, false}) {
    const Vec3 target = t.cam.target;
    const double yaw_now = t.cam.yaw;
    const MouseButton button = shift ? MouseButton::kLeft : MouseButton::kMiddle;
    g.mouse_down(t, button, {300, 300}, Modifiers{shift, false, false});
    g.mouse_move(t, {320, 310});
    g.mouse_up(t, button, {320, 310});
    EXPECT_GT(norm(t.cam.target - target), 0.0);
    EXPECT_EQ(t.cam.yaw, yaw_now);
    EXPECT_TRUE(t.pins.empty());
  }
}

TEST(MouseGestures, ADragCutShortClosesItsEditAtTheNextPress) {
  FakeTarget t;
  MouseGestures g;
  g.mouse_down(t, MouseButton::kLeft, {300, 300}, {});
  ASSERT_EQ(t.begins, 1);
  g.cancel();  // playback took over before the release
  EXPECT_EQ(g.dragged_pin(), -1);
  EXPECT_EQ(t.ends, 0);
  g.mouse_down(t, MouseButton::kLeft, {500, 300}, {});  // empty space: orbits
  EXPECT_EQ(t.ends, 1);
  g.mouse_up(t, MouseButton::kLeft, {500, 300});
  EXPECT_EQ(t.ends, 1);
}

TEST(MouseGestures, RemovingAnEarlierPinKeepsThePressOnTheSamePin) {
  FakeTarget t;
  MouseGestures g;
  t.pins = {{0, Vec3(0.0), Vec3(-0.3, 0.0, 0.0)}, {1, Vec3(0.0), Vec3(0.3, 0.0, 0.0)}};
  const Vec2 marker = world_to_pixel(t.cam, t.view, t.pins[1].target).pixel;
  g.mouse_down(t, MouseButton::kRight, marker, {});
  t.pins.erase(t.pins.begin());  // removed elsewhere (the panel) while pressed
  g.pin_removed(0);
  g.mouse_up(t, MouseButton::kRight, marker);
  EXPECT_EQ(t.removed, std::vector<int>{0});  // the pressed pin, now at index 0
  EXPECT_TRUE(t.pins.empty());
}

TEST(MouseGestures, TheWheelZoomsWithinMultiplesOfTheCharactersSize) {
  FakeTarget t;
  MouseGestures g;
  for (int i = 0; i < 200; ++i) g.scroll(t, 1.0);
  EXPECT_NEAR(t.cam.distance, MouseGestures::kMinZoomDistance * t.character_size(), 1e-12);
  for (int i = 0; i < 400; ++i) g.scroll(t, -1.0);
  EXPECT_NEAR(t.cam.distance, MouseGestures::kMaxZoomDistance * t.character_size(), 1e-12);
}

}  // namespace
}  // namespace marionette
