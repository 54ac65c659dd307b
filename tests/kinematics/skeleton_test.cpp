#include "marionette/kinematics/skeleton.hpp"

#include <gtest/gtest.h>

#include "test_models.hpp"

namespace marionette {
namespace {

JointDesc joint(const std::string& name, int parent, JointType type = JointType::kRevolute) {
  JointDesc d;
  d.name = name;
  d.parent = parent;
  d.type = type;
  d.center = Vec3(0, 0, parent + 1);
  return d;
}

TEST(Skeleton, TreeArraysAndDofLayout) {
  const Skeleton s = test::make_mixed_tree();
  EXPECT_EQ(s.joint_count(), 7);
  EXPECT_EQ(s.dof_count(), 6 + 3 + 1 + 1 + 3 + 0 + 1);
  EXPECT_EQ(s.parent(0), -1);
  for (int i = 1; i < s.joint_count(); ++i) EXPECT_LT(s.parent(i), i);
  // children are the inverse of parents
  const auto root_children = s.children(0);
  ASSERT_EQ(root_children.size(), 2u);
  EXPECT_EQ(s.joint_name(root_children[0]), "hip");
  EXPECT_EQ(s.joint_name(root_children[1]), "slide");
  EXPECT_EQ(s.dof_offset(s.find_joint("hip")), 6);
  EXPECT_EQ(s.dof_count(s.find_joint("tool")), 0);
  EXPECT_EQ(s.dof_name(7), "hip.y");
  EXPECT_EQ(s.dof_name(3), "root.rx");
  EXPECT_FALSE(s.dof_is_rotation(0));
  EXPECT_TRUE(s.dof_is_rotation(3));
  EXPECT_TRUE(s.is_ancestor(0, s.find_joint("finger")));
  EXPECT_FALSE(s.is_ancestor(s.find_joint("hip"), s.find_joint("finger")));
  EXPECT_EQ(s.find_link("knee_link"), s.find_joint("knee"));
  EXPECT_EQ(s.find_link("nope"), -1);
}

TEST(Skeleton, OffsetAxesAndSerialPrefix) {
  // a at the origin; b 1 m up z; c at b's centre; d off every axis from b; e on a's -y axis
  std::vector<JointDesc> j = {joint("a", -1), joint("b", 0), joint("c", 1), joint("d", 1),
                              joint("e", 0)};
  j[0].center = {0, 0, 0};
  j[1].center = {0, 0, 1};
  j[2].center = {0, 0, 1};
  j[3].center = {0.5, 0, 2};
  j[4].center = {0, -2, 0};
  const Skeleton s = std::move(Skeleton::create("m", j)).value();
  const int offset_axes[] = {0, 3, 0, -1, 2};
  const bool serial[] = {true, true, true, false, false};
  for (int i = 0; i < s.joint_count(); ++i) {
    EXPECT_EQ(s.offset_axis(i), offset_axes[i]) << s.joint_name(i);
    EXPECT_EQ(s.offset_axes()[i], offset_axes[i]) << s.joint_name(i);
    EXPECT_EQ(s.serial_up_to(i), serial[i]) << s.joint_name(i);
  }
}

TEST(Skeleton, MassFromGeometryAndDensity) {
  JointDesc d = joint("a", -1);
  Shape box;
  box.type = ShapeType::kBox;
  box.center = {0.5, 0, 0};
  box.size = {1.0, 0.1, 0.2};
  d.link.shapes.push_back(box);
  const Skeleton s = std::move(Skeleton::create("m", {d}, 500.0)).value();
  EXPECT_DOUBLE_EQ(s.link(0).mass, 500.0 * 1.0 * 0.1 * 0.2);
  EXPECT_DOUBLE_EQ(s.link(0).com_body.x, 0.5);
  EXPECT_DOUBLE_EQ(s.link(0).shapes[0].half_size.x, 0.5);
}

TEST(Skeleton, AxesAreNormalised) {
  JointDesc d = joint("a", -1);
  d.axis = {0, 3, 4};
  const Skeleton s = std::move(Skeleton::create("m", {d})).value();
  EXPECT_DOUBLE_EQ(s.axis(0).y, 0.6);
  EXPECT_DOUBLE_EQ(s.axis(0).z, 0.8);
}

TEST(Skeleton, RejectsBadDescriptions) {
  const auto error_of = [](std::vector<JointDesc> j) {
    int failed = -2;
    Result<Skeleton> r = Skeleton::create("m", std::move(j), Skeleton::kDefaultDensity, &failed);
    return r ? std::string("(no error)") : r.error() + " @" + std::to_string(failed);
  };
  EXPECT_EQ(error_of({}), "a skeleton needs at least one joint @-1");
  {
    JointDesc a = joint("a", -1);
    a.axis = Vec3(0.0);
    EXPECT_EQ(error_of({a}), "joint 'a': axis has zero length @0");
  }
  EXPECT_EQ(error_of({joint("a", -1), joint("a", 0)}), "joint 'a': duplicate joint name @1");
  EXPECT_EQ(error_of({joint("a", -1), joint("b", 1)}),
            "joint 'b': parent must come before its child @1");
  EXPECT_EQ(error_of({joint("a", -1), joint("b", -1)}),
            "joint 'b': only one root is allowed (first root is 'a') @1");
  {
    JointDesc a = joint("a", -1);
    a.lower = {1.0};
    a.upper = {-1.0};
    EXPECT_EQ(error_of({a}), "joint 'a': lower limit is above upper limit @0");
  }
  {
    JointDesc a = joint("a", -1, JointType::kSpherical);
    a.lower = {-1.0};
    a.upper = {1.0};
    EXPECT_EQ(error_of({a}), "joint 'a': expected 3 limit pair(s) for a spherical joint @0");
  }
  {
    JointDesc a = joint("a", -1);
    a.weights = {0.0};
    EXPECT_EQ(error_of({a}), "joint 'a': weights must be positive @0");
  }
  {
    JointDesc a = joint("a", -1);
    Shape s;
    s.type = ShapeType::kCylinder;
    s.size = Vec3(0.1);
    a.link.shapes.push_back(s);  // from == to
    EXPECT_EQ(error_of({a}), "joint 'a': cylinder needs two different end points @0");
  }
}

}  // namespace
}  // namespace marionette
