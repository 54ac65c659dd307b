// The joints' rings and limit marks: the ring under a pixel, the arc's needle along the bone at
// the current value and its range from the limits, joints at a limit, the arc a press grabs.
#include "marionette/view/joint_gizmo.hpp"

#include <gtest/gtest.h>

#include "marionette/view/markers.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{800, 600};

OrbitCamera front_camera(const Skeleton& s, const Pose& pose) {
  OrbitCamera c;
  c.pitch = 0.0;
  frame_bounds(c, kViewport, posed_bounds(s, pose));
  return c;
}

TEST(JointGizmo, TheRingUnderAPixelIsTheNearestWithinTheRadius) {
  const Model arm = test::load_bundled("arm2.model");
  const Skeleton& s = arm.skeleton;
  const Pose pose(s);
  const OrbitCamera c = front_camera(s, pose);
  const int elbow = s.find_joint("elbow");
  const Vec2 at = world_to_pixel(c, kViewport, pose.world_from_body[elbow].translation).pixel;
  EXPECT_EQ(joint_near_pixel(s, pose, c, kViewport, at + Vec2(5, 0), markers::kJointGrabRadius),
            elbow);
  EXPECT_EQ(joint_near_pixel(s, pose, c, kViewport, at + Vec2(markers::kJointGrabRadius + 1, 0),
                             markers::kJointGrabRadius),
            -1);
  // the base is fixed: no ring
  const Vec2 base = world_to_pixel(c, kViewport, pose.world_from_body[0].translation).pixel;
  EXPECT_EQ(joint_near_pixel(s, pose, c, kViewport, base, 1.0), -1);
  // a pin's grab zone is its drawn ring plus 4 pixels, a joint's its drawn ring
  EXPECT_GE(markers::kPinGrabRadius, markers::kPinDrawnEdge + 4.0);
  EXPECT_GE(markers::kJointGrabRadius, markers::kJointDrawnEdge);
}

TEST(JointGizmo, ARevoluteArcsNeedlePointsAlongTheBoneAndItsRangeIsTheLimits) {
  const Model arm = test::load_bundled("arm2.model");
  const Skeleton& s = arm.skeleton;
  Pose pose(s);
  const int elbow = s.find_joint("elbow");
  pose.q = {0.4, 0.7};
  forward_kinematics(s, pose);
  const OrbitCamera c = front_camera(s, pose);
  const std::vector<JointLimitMark> marks = joint_limit_marks(s, pose, c, kViewport, elbow);
  ASSERT_EQ(marks.size(), 1u);
  const JointLimitMark& m = marks[0];
  EXPECT_TRUE(m.rotation);
  EXPECT_TRUE(m.limited);
  EXPECT_DOUBLE_EQ(m.lower, s.lower(1));
  EXPECT_DOUBLE_EQ(m.upper, s.upper(1));
  EXPECT_DOUBLE_EQ(m.value, 0.7);
  // the needle at the value points along the forearm, whose tip is the link's x axis
  const Vec3 forearm = pose.world_from_body[elbow].rotation * Vec3(1, 0, 0);
  const Vec3 needle = (m.arc_point(m.value) - m.center) / m.radius;
  EXPECT_NEAR(norm(needle - forearm), 0.0, 1e-9);
  // the zero direction is the forearm at q = 0: along the upper arm
  const Vec3 upper_arm = pose.world_from_body[1].rotation * Vec3(1, 0, 0);
  EXPECT_NEAR(norm(m.zero - upper_arm), 0.0, 1e-9);
  // its radius is kLimitArcRadius pixels on screen
  const Projection centre = world_to_pixel(c, kViewport, m.center);
  const Projection tip = world_to_pixel(c, kViewport, m.arc_point(m.value));
  EXPECT_NEAR(glm::length(tip.pixel - centre.pixel), markers::kLimitArcRadius, 0.5);
  // an unlimited joint's arc is a full turn about the value
  const std::vector<JointLimitMark> shoulder = joint_limit_marks(s, pose, c, kViewport, 1);
  ASSERT_EQ(shoulder.size(), 1u);
  EXPECT_FALSE(shoulder[0].limited);
  EXPECT_NEAR(shoulder[0].upper - shoulder[0].lower, 2.0 * kPi, 1e-12);
}

TEST(JointGizmo, SlidesHaveASegmentAndSphericalJointsThreeArcs) {
  const Model telescope = test::load_bundled("telescope.model");
  const Skeleton& s = telescope.skeleton;
  const Pose pose(s);
  const OrbitCamera c = front_camera(s, pose);
  const int extend = s.find_joint("extend1");
  const std::vector<JointLimitMark> slide = joint_limit_marks(s, pose, c, kViewport, extend);
  ASSERT_EQ(slide.size(), 1u);
  EXPECT_FALSE(slide[0].rotation);
  EXPECT_DOUBLE_EQ(slide[0].upper, 0.6);
  const std::vector<JointLimitMark> hook =
      joint_limit_marks(s, pose, c, kViewport, s.find_joint("hook"));
  ASSERT_EQ(hook.size(), 3u);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(hook[a].dof, s.dof_offset(s.find_joint("hook")) + a);
}

TEST(JointGizmo, JointsAtALimitAreFound) {
  const Model arm = test::load_bundled("arm2.model");
  const Skeleton& s = arm.skeleton;
  std::vector<double> q = {0.0, 0.0};
  EXPECT_FALSE(joint_at_limit(s, q, 2));
  q[1] = s.upper(1);
  EXPECT_TRUE(joint_at_limit(s, q, 2));
  q[1] = s.lower(1) + 0.5 * kAtLimit;
  EXPECT_TRUE(joint_at_limit(s, q, 2));
  q[0] = 1e3;  // the shoulder has no limits
  EXPECT_FALSE(joint_at_limit(s, q, 1));
}

TEST(JointGizmo, APressOnTheArcGrabsItAndElsewhereNot) {
  const Model arm = test::load_bundled("arm2.model");
  const Skeleton& s = arm.skeleton;
  const Pose pose(s);
  const OrbitCamera c = front_camera(s, pose);  // the arm's axes face the camera
  const std::vector<JointLimitMark> marks = joint_limit_marks(s, pose, c, kViewport, 2);
  const Vec2 on = world_to_pixel(c, kViewport, marks[0].arc_point(1.0)).pixel;
  const Vec2 centre = world_to_pixel(c, kViewport, marks[0].center).pixel;
  EXPECT_EQ(arc_near_pixel(marks, c, kViewport, on), 0);
  EXPECT_EQ(arc_near_pixel(marks, c, kViewport, centre), -1);
  // seen edge-on, the arc is not grabbed
  OrbitCamera side = c;
  side.yaw = 0.5 * kPi;
  const std::vector<JointLimitMark> edge = joint_limit_marks(s, pose, side, kViewport, 2);
  const Vec2 edge_on = world_to_pixel(side, kViewport, edge[0].arc_point(1.0)).pixel;
  EXPECT_EQ(arc_near_pixel(edge, side, kViewport, edge_on), -1);
}

}  // namespace
}  // namespace marionette
