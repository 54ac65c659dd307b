// Mirroring a pose: the names that pair up, the sagittal plane, and the independent check that
// after mirroring every right link sits where the reflection of its left partner sits (and the
// other way), for the humanoid and the bug with random poses of one side.
#include "marionette/kinematics/mirror.hpp"

#include <gtest/gtest.h>

#include <random>

#include "marionette/kinematics/pose.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

TEST(Mirror, NamesPairUpInTheCommonForms) {
  bool left = false;
  EXPECT_EQ(mirror_name("left_knee", &left), "right_knee");
  EXPECT_TRUE(left);
  EXPECT_EQ(mirror_name("right_front_swing", &left), "left_front_swing");
  EXPECT_FALSE(left);
  EXPECT_EQ(mirror_name("LeftUpLeg"), "RightUpLeg");
  EXPECT_EQ(mirror_name("RIGHT_ARM"), "LEFT_ARM");
  EXPECT_EQ(mirror_name("l_hip", &left), "r_hip");
  EXPECT_TRUE(left);
  EXPECT_EQ(mirror_name("hand.R", &left), "hand.L");
  EXPECT_FALSE(left);
  EXPECT_EQ(mirror_name("thumb_l"), "thumb_r");
  EXPECT_EQ(mirror_name("LHipJoint"), "RHipJoint");
  EXPECT_EQ(mirror_name("spine"), "");
  EXPECT_EQ(mirror_name("Lumbar"), "");  // a capital L before a small letter is a word
}

TEST(Mirror, TheHumanoidAndTheBugPairTheirLimbsAcrossX) {
  const Model humanoid = test::load_bundled("humanoid.model");
  Result<MirrorMap> h = make_mirror_map(humanoid.skeleton);
  ASSERT_TRUE(h.ok()) << h.error();
  EXPECT_EQ(h->pairs.size(), 6u);  // shoulder, elbow, wrist, hip, knee, ankle
  EXPECT_TRUE(h->skipped.empty());
  EXPECT_NEAR(h->normal.x, 1.0, 1e-9);  // its left is +x
  const Model bug = test::load_bundled("bug.model");
  Result<MirrorMap> b = make_mirror_map(bug.skeleton);
  ASSERT_TRUE(b.ok()) << b.error();
  EXPECT_EQ(b->pairs.size(), 9u);  // three legs of three joints
  const Model arm = test::load_bundled("arm2.model");
  Result<MirrorMap> a = make_mirror_map(arm.skeleton);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().find("no left/right joint names"), std::string::npos) << a.error();
}

// Every link of `to`'s side sits at the reflection of its partner on the other side: its origin
// and the reflection of any body point.
void expect_mirrored(const Skeleton& s, const MirrorMap& map, const Pose& pose) {
  const Vec3 n = map.normal;
  auto reflect = [&](const Vec3& v) { return v - 2.0 * dot(n, v) * n; };
  // the plane through the rest pose's midline: reflect about the pairs' mean midpoint
  double offset = 0.0;
  for (const MirrorMap::Pair& p : map.pairs)
    offset += dot(n, 0.5 * (s.center(p.left) + s.center(p.right)));
  offset /= static_cast<double>(map.pairs.size());
  auto mirror_point = [&](const Vec3& p) { return reflect(p - offset * n) + offset * n; };
  const Vec3 body_points[3] = {{0.03, 0.0, 0.0}, {0.0, 0.04, 0.01}, {0.01, -0.02, 0.05}};
  for (const MirrorMap::Pair& p : map.pairs) {
    for (const Vec3& b : body_points) {
      const Vec3 left = point_world(pose, p.left, b);
      const Vec3 right = point_world(pose, p.right, reflect(b));
      EXPECT_LT(norm(mirror_point(left) - right), 1e-9)
          << s.joint_name(p.left) << " / " << s.joint_name(p.right);
    }
  }
}

// Random poses of one side, mirrored onto the other; poses whose mirror a limit clamps (the
// sides' limits need not be mirror images) are left out, and most are kept.
void check_random_mirrors(const char* file, MirrorDirection direction) {
  const Model model = test::load_bundled(file);
  const Skeleton& s = model.skeleton;
  Result<MirrorMap> map = make_mirror_map(s);
  ASSERT_TRUE(map.ok()) << map.error();
  std::mt19937 rng(11);
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const std::vector<double> random = test::random_q(s, rng, 1.0, 0.8);
    Pose pose(s);  // the midline at rest
    for (const MirrorMap::Pair& p : map->pairs) {
      const int from = direction == MirrorDirection::kLeftToRight ? p.left : p.right;
      for (int k = s.dof_offset(from); k < s.dof_offset(from + 1); ++k) pose.q[k] = random[k];
    }
    std::vector<double> q = pose.q;
    mirror_pose(s, *map, direction, q);
    // unclamped, the mirror keeps every value's size (up to sign) and a rotation vector's length
    bool clamped = false;
    for (const MirrorMap::Pair& p : map->pairs) {
      const int from = direction == MirrorDirection::kLeftToRight ? p.left : p.right;
      const int to = direction == MirrorDirection::kLeftToRight ? p.right : p.left;
      double a = 0.0, b = 0.0;
      for (int c = 0; c < s.dof_count(from); ++c) {
        a += q[s.dof_offset(from) + c] * q[s.dof_offset(from) + c];
        b += q[s.dof_offset(to) + c] * q[s.dof_offset(to) + c];
      }
      clamped = clamped || std::abs(std::sqrt(a) - std::sqrt(b)) > 1e-12;
    }
    if (clamped) continue;
    pose.q = q;
    forward_kinematics(s, pose);
    expect_mirrored(s, *map, pose);
    ++checked;
  }
  EXPECT_GE(checked, 20) << file << ": too few poses left unclamped to check";
}

TEST(Mirror, MirroredPosesAreReflectionsOfEachOther) {
  for (const char* file : {"humanoid.model", "bug.model"}) {
    SCOPED_TRACE(file);
    check_random_mirrors(file, MirrorDirection::kLeftToRight);
    check_random_mirrors(file, MirrorDirection::kRightToLeft);
  }
}

}  // namespace
}  // namespace marionette
