// The session's pin helpers alone: the marker under a pixel, pins holding a pose, removal and
// moved targets by index.
#include "marionette/session/pins.hpp"

#include <gtest/gtest.h>

#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{800, 600};

// A camera looking along +y at the origin from 3 m.
OrbitCamera front_camera() {
  OrbitCamera camera;
  camera.pitch = 0.0;
  camera.distance = 3.0;
  return camera;
}

TEST(Pins, TheNearestMarkerWithinTheRadiusIsUnderThePixel) {
  const Skeleton skeleton = test::make_chain(JointType::kRevolute, 2);
  Pose pose(skeleton);
  const OrbitCamera camera = front_camera();
  // pin 0's target at the origin; pin 1's target 0.1 m to the right (about 24 px at 3 m)
  std::vector<Pin> pins = {{0, Vec3(0.0), Vec3(0.0)}, {1, Vec3(0.0), Vec3(0.1, 0.0, 0.0)}};
  const Vec2 origin = world_to_pixel(camera, kViewport, Vec3(0.0)).pixel;
  const Vec2 right = world_to_pixel(camera, kViewport, Vec3(0.1, 0.0, 0.0)).pixel;
  ASSERT_GT(right.x - origin.x, 20.0);
  EXPECT_EQ(pin_near_pixel(pins, pose, camera, kViewport, origin + Vec2(3, 0), 9.0), 0);
  EXPECT_EQ(pin_near_pixel(pins, pose, camera, kViewport, right - Vec2(3, 0), 9.0), 1);
  // a pin's reached point is a marker too: a pin whose target is far off is found there
  const std::vector<Pin> far = {{1, Vec3(0.0), Vec3(1.0, 0.0, 0.0)}};
  const Vec2 reached = world_to_pixel(camera, kViewport, pin_reached(pose, far[0])).pixel;
  ASSERT_GT(glm::length(world_to_pixel(camera, kViewport, far[0].target).pixel - reached), 100.0);
  EXPECT_EQ(pin_near_pixel(far, pose, camera, kViewport, reached + Vec2(0, 2), 9.0), 0);
  // nothing within the radius, and markers behind the eye never count
  EXPECT_EQ(pin_near_pixel(pins, pose, camera, kViewport, origin + Vec2(0, 100), 9.0), -1);
  // a target behind the eye has a meaningless pixel: a press there does not grab it (its
  // reached point is far off screen)
  std::vector<Pin> behind = {{0, Vec3(0.0, 0.0, 100.0), camera.eye() - 2.0 * camera.forward()}};
  const Projection back = world_to_pixel(camera, kViewport, behind[0].target);
  ASSERT_FALSE(back.in_front);
  EXPECT_EQ(pin_near_pixel(behind, pose, camera, kViewport, back.pixel, 9.0), -1);
}

TEST(Pins, HoldingThePoseMovesEveryTargetToItsReachedPoint) {
  const Skeleton skeleton = test::make_chain(JointType::kRevolute, 3);
  Pose pose(skeleton);
  pose.q.assign(pose.q.size(), 0.4);
  forward_kinematics(skeleton, pose);
  std::vector<Pin> pins = {{1, Vec3(0.01, 0.0, 0.02), Vec3(5.0)}, {2, Vec3(0.0), Vec3(-5.0)}};
  hold_pins_at_pose(pins, pose);
  for (const Pin& pin : pins)
    EXPECT_LT(norm(pin.target - point_world(pose, pin.link, pin.p_body)), 1e-12);
}

TEST(Pins, RemovingAndMovingNeedAPinOfThatIndex) {
  std::vector<Pin> pins = {{0, Vec3(0.0), Vec3(1.0)}, {1, Vec3(0.0), Vec3(2.0)}};
  EXPECT_FALSE(erase_pin(pins, 2));
  EXPECT_FALSE(erase_pin(pins, -1));
  EXPECT_FALSE(move_pin_target(pins, 2, Vec3(0.0)));
  ASSERT_TRUE(move_pin_target(pins, 1, Vec3(7.0)));
  ASSERT_TRUE(erase_pin(pins, 0));
  ASSERT_EQ(pins.size(), 1u);
  EXPECT_EQ(pins[0].target, Vec3(7.0));
}

}  // namespace
}  // namespace marionette
