// A joint posed by hand: the ring's drag turns a revolute joint by half a degree per pixel along
// its bone's screen direction, the arc turns it as a dial by the angle swept, a slide follows the
// cursor along its axis, a spherical joint turns about the screen axis square to the drag, and
// every value stays within its limits.
#include "marionette/session/joint_drag.hpp"

#include <gtest/gtest.h>

#include "marionette/view/joint_gizmo.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{800, 600};

// Looking along +y from the front, level: the arm's and crane's axes (+-y) face the camera.
OrbitCamera front_camera(const Skeleton& s, const Pose& pose) {
  OrbitCamera c;
  c.pitch = 0.0;
  frame_bounds(c, kViewport, posed_bounds(s, pose));
  return c;
}

Vec2 pixel_of(const OrbitCamera& c, const Vec3& p) {
  return world_to_pixel(c, kViewport, p).pixel;
}

// Drags joint `joint` of `pose` from `from` to `to` in `steps` moves; returns the new q.
std::vector<double> drag(const Skeleton& s, Pose& pose, const OrbitCamera& c, int joint,
                         const Vec2& from, const Vec2& to, int arc = -1, int steps = 10) {
  JointDrag d(s, pose, c, kViewport, joint, from, arc);
  std::vector<double> q = pose.q;
  for (int i = 1; i <= steps; ++i) {
    d.drag_to(s, pose, c, kViewport, from + (to - from) * (double(i) / steps), q);
    pose.q = q;
    forward_kinematics(s, pose);
  }
  return q;
}

TEST(JointDrag, TheRingTurnsARevoluteJointHalfADegreePerPixelTheWayItsBoneGoes) {
  const Model arm = test::load_bundled("arm2.model");
  const Skeleton& s = arm.skeleton;
  Pose pose(s);
  const OrbitCamera c = front_camera(s, pose);
  const int shoulder = s.find_joint("shoulder");
  const Vec2 ring = pixel_of(c, pose.world_from_body[shoulder].translation);
  // the upper arm points right (+x); a growing angle about -y lifts it: up the screen
  const std::vector<double> q = drag(s, pose, c, shoulder, ring, ring + Vec2(0, -60));
  EXPECT_NEAR(q[0], 60 * JointDrag::kRadiansPerPixel, 1e-9);  // 30 degrees
  EXPECT_EQ(q[1], 0.0);
  // motion across the bone's direction of travel does nothing
  Pose again(s);
  const std::vector<double> q2 = drag(s, again, c, shoulder, ring, ring + Vec2(50, 0));
  EXPECT_NEAR(q2[0], 0.0, 1e-9);
}

TEST(JointDrag, TheArcTurnsTheJointByTheAngleSweptAboutIt) {
  const Model arm = test::load_bundled("arm2.model");
  const Skeleton& s = arm.skeleton;
  Pose pose(s);
  pose.q = {0.3, 0.2};
  forward_kinematics(s, pose);
  const OrbitCamera c = front_camera(s, pose);
  const int elbow = s.find_joint("elbow");
  const JointLimitMark m = joint_limit_marks(s, pose, c, kViewport, elbow)[0];
  // from the needle's tip along the circle to 0.9 rad further, past the far side
  JointDrag d(s, pose, c, kViewport, elbow, pixel_of(c, m.arc_point(m.value)), 0);
  std::vector<double> q = pose.q;
  for (int i = 1; i <= 30; ++i)
    d.drag_to(s, pose, c, kViewport, pixel_of(c, m.arc_point(m.value + 0.03 * i)), q);
  EXPECT_NEAR(q[1], 0.2 + 0.9, 1e-9);
  EXPECT_EQ(q[0], 0.3);
  // beyond the limit it stops there
  for (int i = 1; i <= 100; ++i)
    d.drag_to(s, pose, c, kViewport, pixel_of(c, m.arc_point(m.value + 0.9 + 0.05 * i)), q);
  EXPECT_DOUBLE_EQ(q[1], s.upper(1));
}

TEST(JointDrag, ASlideFollowsTheCursorAlongItsAxis) {
  const Model crane = test::load_bundled("telescope.model");
  const Skeleton& s = crane.skeleton;
  Pose pose(s);
  const OrbitCamera c = front_camera(s, pose);
  const int extend = s.find_joint("extend2");
  const Vec3 start = pose.world_from_body[extend].translation;
  const Vec2 ring = pixel_of(c, start);
  const std::vector<double> q = drag(s, pose, c, extend, ring, ring + Vec2(40, 0));
  // the axis is +x, across the screen: the joint moved 40 pixels right
  EXPECT_NEAR(pixel_of(c, pose.world_from_body[extend].translation).x, ring.x + 40, 1e-6);
  EXPECT_GT(q[s.dof_offset(extend)], 0.0);
  // and not past its limit
  Pose far(s);
  const std::vector<double> q2 = drag(s, far, c, extend, ring, ring + Vec2(700, 0));
  EXPECT_DOUBLE_EQ(q2[s.dof_offset(extend)], 0.6);
}

TEST(JointDrag, ASphericalJointTurnsAboutTheScreenAxisSquareToTheDrag) {
  const Model crane = test::load_bundled("telescope.model");
  const Skeleton& s = crane.skeleton;
  Pose pose(s);
  const OrbitCamera c = front_camera(s, pose);
  const int hook = s.find_joint("hook");
  const Mat3 before = pose.world_from_body[hook].rotation;
  const Vec2 ring = pixel_of(c, pose.world_from_body[hook].translation);
  drag(s, pose, c, hook, ring, ring + Vec2(30, 0));  // 15 degrees, within the limits
  // a drag to the right turns the front toward the right: about the camera's up
  const Mat3 expected = rotation_about_axis(c.up(), 30 * JointDrag::kRadiansPerPixel) * before;
  const Mat3 after = pose.world_from_body[hook].rotation;
  for (int col = 0; col < 3; ++col) EXPECT_LT(norm(after[col] - expected[col]), 1e-9);
}

}  // namespace
}  // namespace marionette
