// Bone capsules for skeletons without geometry.
#include "marionette/formats/bone_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "marionette/kinematics/pose.hpp"

namespace marionette {
namespace {

// A Y-shaped skeleton without shapes: root at the origin, a spine 1 m up, two arms 0.6 m out to
// each side of the spine's top, and a short 0.01 m tip on the left arm. Joint centres span
// x -0.61..0.6, z 0..1: the box diagonal is sqrt(1.21^2 + 1^2).
std::vector<JointDesc> y_skeleton(double scale = 1.0) {
  std::vector<JointDesc> j(5);
  const Vec3 centers[] = {{0, 0, 0}, {0, 0, 1}, {0.6, 0, 1}, {-0.6, 0, 1}, {-0.61, 0, 1}};
  const int parents[] = {-1, 0, 1, 1, 3};
  const char* const names[] = {"root", "spine", "right", "left", "tip"};
  for (int i = 0; i < 5; ++i) {
    j[i].name = names[i];
    j[i].type = i == 0 ? JointType::kFixed : JointType::kSpherical;
    j[i].parent = parents[i];
    j[i].center = scale * centers[i];
  }
  return j;
}

const double kDiagonal = std::sqrt(1.21 * 1.21 + 1.0);

TEST(BoneGeometry, RadiusScalesWithTheSkeleton) {
  const auto j = y_skeleton();
  EXPECT_NEAR(bone_radius(j), 0.015 * kDiagonal, 1e-15);
  // a BVH in centimetres is 100 times bigger and gets 100 times thicker bones
  EXPECT_NEAR(bone_radius(y_skeleton(100.0)), 100.0 * bone_radius(j), 1e-12);
  BoneStyle thick;
  thick.radius_fraction = 0.05;
  EXPECT_NEAR(bone_radius(j, thick), 0.05 * kDiagonal, 1e-15);
  // a single joint falls back to the minimum size
  EXPECT_NEAR(bone_radius(std::vector<JointDesc>(1)), 0.015 * BoneStyle::kMinSize, 1e-15);
}

TEST(BoneGeometry, CapsulesRunToEachChild) {
  auto j = y_skeleton();
  EXPECT_EQ(add_bone_geometry(j), 6);  // root 1, spine 2, left 1, right and tip: a ball each
  const double r = 0.015 * kDiagonal;
  // the root's bone runs up the spine, in the body frame (world-aligned, at the joint)
  ASSERT_EQ(j[0].link.shapes.size(), 1u);
  const Shape& root = j[0].link.shapes[0];
  EXPECT_EQ(root.type, ShapeType::kCapsule);
  EXPECT_EQ(root.from, Vec3(0.0));
  EXPECT_EQ(root.to, Vec3(0, 0, 1));
  EXPECT_DOUBLE_EQ(root.size.x, r);
  EXPECT_EQ(root.color, BoneStyle().color);
  // the spine forks into two arms
  ASSERT_EQ(j[1].link.shapes.size(), 2u);
  EXPECT_EQ(j[1].link.shapes[0].to, Vec3(0.6, 0, 0));
  EXPECT_EQ(j[1].link.shapes[1].to, Vec3(-0.6, 0, 0));
  // a leaf gets a ball as thick as the bone that reaches it
  ASSERT_EQ(j[2].link.shapes.size(), 1u);
  EXPECT_EQ(j[2].link.shapes[0].type, ShapeType::kSphere);
  EXPECT_DOUBLE_EQ(j[2].link.shapes[0].size.x, r);
  // the 0.01 m bone to the tip is thinner: 0.3 of its length
  ASSERT_EQ(j[3].link.shapes.size(), 1u);
  EXPECT_NEAR(j[3].link.shapes[0].size.x, 0.003, 1e-12);
  ASSERT_EQ(j[4].link.shapes.size(), 1u);
  EXPECT_NEAR(j[4].link.shapes[0].size.x, 0.003, 1e-12);

  // the result builds, with masses from the new volumes
  const Result<Skeleton> s = Skeleton::create("y", j);
  ASSERT_TRUE(s) << s.error();
  for (int i = 0; i < s->link_count(); ++i) EXPECT_GT(s->link(i).mass, 0.0) << i;
}

TEST(BoneGeometry, OnlyEmptyOrListedLinksGetBones) {
  auto j = y_skeleton();
  Shape own;
  own.type = ShapeType::kSphere;
  own.size = Vec3(0.2);
  j[1].link.shapes.push_back(own);
  add_bone_geometry(j);
  EXPECT_EQ(j[1].link.shapes.size(), 1u);  // the spine kept its own shape and got no bones
  EXPECT_EQ(j[0].link.shapes.size(), 1u);

  auto k = y_skeleton();
  BoneStyle red;
  red.color = Vec3(1, 0, 0);
  const int only[] = {3};
  EXPECT_EQ(add_bone_geometry(k, only, red), 1);
  EXPECT_TRUE(k[0].link.shapes.empty());
  ASSERT_EQ(k[3].link.shapes.size(), 1u);
  EXPECT_EQ(k[3].link.shapes[0].color, Vec3(1, 0, 0));
}

TEST(BoneGeometry, ChildAtTheSameCentreGetsNoBone) {
  // BVH roots often have a child joint at their own position
  auto j = y_skeleton();
  j[1].center = j[0].center;
  add_bone_geometry(j);
  EXPECT_TRUE(j[0].link.shapes.empty());
  const Result<Skeleton> s = Skeleton::create("y", j);
  EXPECT_TRUE(s) << s.error();
}

TEST(BoneGeometry, BonesFollowThePose) {
  // the capsule of the root ends at the spine's joint in any pose
  auto j = y_skeleton();
  add_bone_geometry(j);
  const Skeleton s = std::move(Skeleton::create("y", j)).value();
  Pose pose(s);
  pose.q = {0.3, -0.2, 0.5, 0.1, 0.2, 0.3, -0.4, 0.1, 0.0, 0.2, 0.2, 0.2};
  forward_kinematics(s, pose);
  const Shape& arm = s.link(1).shapes[1];
  const Vec3 end = point_world(pose, 1, arm.to);
  const Vec3 joint = pose.world_from_body[3].translation;
  EXPECT_NEAR(norm(end - joint), 0.0, 1e-12);
}

}  // namespace
}  // namespace marionette
