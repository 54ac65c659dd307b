#include <gtest/gtest.h>

#include "marionette/kinematics/pose.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

constexpr double kTolerance = 1e-12;

void expect_vec_near(const Vec3& a, const Vec3& b, double tol = kTolerance) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(ForwardKinematics, RestPoseFramesSitAtJointCentres) {
  const Skeleton s = test::make_mixed_tree();
  const Pose pose(s);
  for (int i = 0; i < s.joint_count(); ++i) {
    expect_vec_near(pose.world_from_body[i].translation, s.center(i));
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        EXPECT_NEAR(pose.world_from_body[i].rotation[c][r], c == r ? 1.0 : 0.0, kTolerance);
  }
}

TEST(ForwardKinematics, Arm2ByHand) {
  // shoulder at (0,0,1), upper arm 0.8 m along x, axes -y (counter-clockwise seen from the front).
  // q = (90deg, -90deg): the upper arm points up, the forearm back along +x:
  // elbow at (0, 0, 1.8), forearm tip (0.7 m out) at (0.7, 0, 1.8).
  const Model m = test::load_bundled("arm2.model");
  Pose pose(m.skeleton);
  pose.q = {kPi / 2, -kPi / 2};
  forward_kinematics(m.skeleton, pose);
  const int elbow = m.skeleton.find_joint("elbow");
  expect_vec_near(pose.world_from_body[elbow].translation, {0, 0, 1.8});
  expect_vec_near(point_world(pose, elbow, {0.7, 0, 0}), {0.7, 0, 1.8});
}

TEST(ForwardKinematics, PrismaticSlidesAlongItsAxis) {
  const Skeleton s = test::make_chain(JointType::kPrismatic, 2);
  Pose pose(s);
  pose.q = {0.3, -0.2};
  forward_kinematics(s, pose);
  // joint 0's axis (1, 0, 0.3) normalised; joint 1 adds its own axis (0, 1, 0)
  const Vec3 a0 = glm::normalize(Vec3(1, 0, 0.3));
  expect_vec_near(pose.world_from_body[0].translation, s.center(0) + 0.3 * a0);
  expect_vec_near(pose.world_from_body[1].translation,
                  s.center(1) + 0.3 * a0 - 0.2 * Vec3(0, 1, 0));
}

TEST(ForwardKinematics, SphericalMatchesExponentialMap) {
  const Skeleton s = test::make_chain(JointType::kSpherical, 2);
  Pose pose(s);
  pose.q = {0.1, 0.2, -0.3, 0, 0, 0};
  forward_kinematics(s, pose);
  const Mat3 r = exp_so3({0.1, 0.2, -0.3});
  const Vec3 expected = s.center(0) + r * (s.center(1) - s.center(0));
  expect_vec_near(pose.world_from_body[1].translation, expected);
}

TEST(ForwardKinematics, ZeroAlignedAndGeneralOffsets) {
  // forward kinematics takes shortcuts for zero and axis-aligned offsets: each joint must still
  // sit at its parent frame applied to its offset, at any angles (reduced or not by sin_cos)
  const auto joint = [](const std::string& name, int parent, Vec3 center, Vec3 axis) {
    JointDesc d;
    d.name = name;
    d.parent = parent;
    d.center = center;
    d.axis = axis;
    return d;
  };
  const std::vector<JointDesc> j = {
      joint("a", -1, {0, 0, 0.3}, {0, 0, 1}),     joint("b", 0, {0, 0, 0.3}, {0, 1, 0}),
      joint("c", 1, {0, 0, 0.7}, {1, 0, 0}),      joint("d", 2, {0.2, 0.1, 0.9}, {0, 0, -1}),
      joint("e", 3, {0.2, -0.3, 0.9}, {1, 1, 0}), joint("f", 1, {-0.4, 0, 0.3}, {0, -1, 0})};
  const Skeleton s = std::move(Skeleton::create("offsets", j)).value();
  Pose pose(s);
  for (double angle : {0.0, 0.3, -0.78, 0.8, 2.0, -3.5, 40.0}) {
    for (int k = 0; k < s.dof_count(); ++k) pose.q[k] = angle * (1.0 + 0.1 * k);
    forward_kinematics(s, pose);
    for (int i = 1; i < s.joint_count(); ++i) {
      const Rigid& parent = pose.world_from_body[s.parent(i)];
      expect_vec_near(pose.world_from_body[i].translation, parent.apply(s.offset_in_parent(i)),
                      1e-15);
      const Mat3 motion = rotation_about_axis(s.axis(i), pose.q[s.dof_offset(i)]);
      const Mat3 expected = parent.rotation * motion;
      for (int c = 0; c < 3; ++c)
        expect_vec_near(pose.world_from_body[i].rotation[c], expected[c], 1e-15);
    }
  }
}

TEST(ForwardKinematics, ClampAndCentreOfMass) {
  const Model m = test::load_bundled("arm2.model");
  std::vector<double> q = {10.0, 10.0};
  EXPECT_TRUE(clamp_to_limits(m.skeleton, q));
  EXPECT_EQ(q[0], 10.0);  // the shoulder is unlimited
  EXPECT_NEAR(q[1], 150.0 * kPi / 180.0, kTolerance);
  // the COM is the mass-weighted mean of the link COMs
  const Pose pose(m.skeleton);
  Vec3 sum(0.0);
  for (int i = 0; i < m.skeleton.link_count(); ++i)
    sum += m.skeleton.link(i).mass * link_com_world(m.skeleton, pose, i);
  expect_vec_near(center_of_mass(m.skeleton, pose), sum / m.skeleton.total_mass());
}

}  // namespace
}  // namespace marionette
