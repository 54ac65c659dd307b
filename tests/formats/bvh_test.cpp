#include "marionette/formats/bvh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "marionette/formats/clip_file.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/kinematics/pose.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

constexpr double kDeg = kPi / 180.0;
// The round trip promise: every rotation within this of the original (radians).
constexpr double kRoundTripRadians = 1e-6;

std::string mixed_orders_path() {
  return test::test_data_dir() + "/bvh/mixed_orders.bvh";
}

Model load_mixed_orders() {
  Result<Model> m = load_bvh_file(mixed_orders_path());
  if (!m) ADD_FAILURE() << m.error();
  return std::move(m).value();
}

double rotation_distance(const Mat3& a, const Mat3& b) {
  return norm(log_so3(glm::transpose(a) * b));
}

// World positions of every joint at key `frame` of the model's clip.
Pose pose_at_key(const Model& m, std::size_t frame) {
  Pose pose(m.skeleton);
  pose.q = m.clip->keys.at(frame).q;
  forward_kinematics(m.skeleton, pose);
  return pose;
}

Vec3 joint_world(const Model& m, const Pose& pose, const char* name) {
  const int i = m.skeleton.find_joint(name);
  EXPECT_GE(i, 0) << name;
  return i < 0 ? Vec3(0.0) : pose.world_from_body[i].translation;
}

void expect_near(const Vec3& a, const Vec3& b, double tol, const std::string& what) {
  EXPECT_LT(norm(a - b), tol) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs ("
                              << b.x << ", " << b.y << ", " << b.z << ")";
}

TEST(Bvh, MixedOrdersBecomeTheRightSkeleton) {
  const Model m = load_mixed_orders();
  const Skeleton& s = m.skeleton;
  EXPECT_EQ(s.name(), "mixed_orders");
  ASSERT_EQ(s.joint_count(), 6);  // 4 joints and 2 End Sites, in file order
  const char* names[] = {"Hips", "Spine", "Head", "Head_end", "Leg", "Leg_end"};
  const JointType types[] = {JointType::kFree,  JointType::kSpherical, JointType::kSpherical,
                             JointType::kFixed, JointType::kRevolute,  JointType::kFixed};
  const int parents[] = {-1, 0, 1, 2, 0, 4};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(s.joint_name(i), names[i]);
    EXPECT_EQ(s.link(i).name, names[i]);
    EXPECT_EQ(s.joint_type(i), types[i]) << names[i];
    EXPECT_EQ(s.parent(i), parents[i]) << names[i];
  }
  EXPECT_EQ(s.dof_count(), 13);
  // the leg's single Xrotation: the file's x is ours too
  expect_near(s.axis(4), {1, 0, 0}, 1e-15, "leg axis");
  // rest height 160 - 40 = 120 units: centimetres; file (x, y, z) -> (x, -z, y) / 100
  expect_near(s.center(0), {0, 0, 1.0}, 1e-15, "hips");
  expect_near(s.center(3), {0, 0, 1.6}, 1e-15, "head end");
  expect_near(s.center(5), {0.1, 0, 0.4}, 1e-15, "leg end");
  // bones: the hips' link has a capsule to the spine and one to the leg
  EXPECT_EQ(s.link(0).shapes.size(), 2u);
  EXPECT_GT(s.total_mass(), 0.0);
  ASSERT_TRUE(m.clip.has_value());
  EXPECT_EQ(m.clip->keys.size(), 3u);
  EXPECT_EQ(m.clip->keys[2].time, 1.0);
  EXPECT_EQ(m.clip->end, ClipEnd::kLoop);
  EXPECT_TRUE(check_clip(*m.clip, s).ok());
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_NE(m.notes[0].find("1 file unit = 0.01 m (detected; rest height 120 units)"),
            std::string::npos)
      << m.notes[0];
}

TEST(Bvh, MixedOrdersAgainstHandWorkedPositions) {
  // Frame 2 of tests/data/bvh/mixed_orders.bvh, worked out by hand in the file's own y-up
  // centimetres with R = product of the channels in the order listed, Rx(90) = (y -> z, z -> -y),
  // Ry(90) = (z -> x, x -> -z), Rz(90) = (x -> y, y -> -x):
  //   Hips   position channels (10, 90, 5), R_h = Rz(90) Rx(90)               (ZXY)
  //   Spine  = Hips + R_h (0, 20, 0) = Hips + Rz(90) (0, 0, 20) = (10, 90, 25)
  //   Head   R_s = Rx(90) Ry(90) (XYZ): R_s (0, 30, 0) = (0, 0, 30);
  //          R_h (0, 0, 30) = Rz(90) (0, -30, 0) = (30, 0, 0)          -> Head = (40, 90, 25)
  //   Head_end  R_d = Ry(90) Rx(90) (YXZ): R_d (0, 10, 0) = Ry(90) (0, 0, 10) = (10, 0, 0);
  //          R_s (10, 0, 0) = Rx(90) (0, 0, -10) = (0, 10, 0); R_h (0, 10, 0) = (0, 0, 10)
  //                                                                      -> (40, 90, 35)
  //   Leg    = Hips + R_h (10, -10, 0) = Hips + Rz(90) (10, 0, -10) = Hips + (0, 10, -10)
  //                                                                      = (10, 100, -5)
  //   Leg_end  Rx(90) (0, -50, 0) = (0, 0, -50); R_h (0, 0, -50) = Rz(90) (0, 50, 0) = (-50, 0, 0)
  //                                                                      -> (-40, 100, -5)
  // Had any order been read backwards, Head would be at (10, 120, 25) (spine as YX) and Head_end
  // at (40, 100, 25) (head as XY). In Marionette's frame each (x, y, z) is (x, -z, y) / 100.
  const Model m = load_mixed_orders();
  const Pose pose = pose_at_key(m, 1);
  expect_near(joint_world(m, pose, "Hips"), {0.10, -0.05, 0.90}, 1e-12, "Hips");
  expect_near(joint_world(m, pose, "Spine"), {0.10, -0.25, 0.90}, 1e-12, "Spine");
  expect_near(joint_world(m, pose, "Head"), {0.40, -0.25, 0.90}, 1e-12, "Head");
  expect_near(joint_world(m, pose, "Head_end"), {0.40, -0.35, 0.90}, 1e-12, "Head_end");
  expect_near(joint_world(m, pose, "Leg"), {0.10, 0.05, 1.00}, 1e-12, "Leg");
  expect_near(joint_world(m, pose, "Leg_end"), {-0.40, 0.05, 1.00}, 1e-12, "Leg_end");
  // frame 1 is the rest pose: the root's position channels (0, 100, 0) put it at its OFFSET
  const Pose rest = pose_at_key(m, 0);
  expect_near(joint_world(m, rest, "Hips"), {0, 0, 1.0}, 1e-12, "Hips at rest");
  expect_near(joint_world(m, rest, "Leg_end"), {0.1, 0, 0.4}, 1e-12, "Leg_end at rest");
  // the leg's revolute angle is the channel value itself
  EXPECT_NEAR(pose.q[m.skeleton.dof_offset(4)], kPi / 2, 1e-15);
}

// 4x4 rigid transform in the file's frame for rotation about file axis `axis` by `degrees`.
Rigid file_rotation(int axis, double degrees) {
  Vec3 e(0.0);
  e[axis] = 1.0;
  return {rotation_about_axis(e, degrees * kDeg), Vec3(0.0)};
}

TEST(Bvh, GeneralAnglesAgainstCompositionInTheFilesFrame) {
  // Frame 3 has unremarkable angles. Compose the chain here as the BVH format defines it, in the
  // file's y-up frame with 4x4 transforms (T(offset or position) R1 R2 R3 per joint, channels in
  // file order), and map only the final points to Marionette's frame: an independent path from
  // the importer, which builds rotation vectors about mapped axes.
  const Model m = load_mixed_orders();
  const Pose pose = pose_at_key(m, 2);
  constexpr int X = 0, Y = 1, Z = 2;
  const Rigid hips = Rigid{Mat3(1.0), {-3.5, 101.25, 7}} * file_rotation(Z, 30) *
                     file_rotation(X, -20) * file_rotation(Y, 45);
  const Rigid spine = hips * Rigid{Mat3(1.0), {0, 20, 0}} * file_rotation(X, 10) *
                      file_rotation(Y, -60) * file_rotation(Z, 25);
  const Rigid head = spine * Rigid{Mat3(1.0), {0, 30, 0}} * file_rotation(Y, -35) *
                     file_rotation(X, 15) * file_rotation(Z, 80);
  const Rigid leg = hips * Rigid{Mat3(1.0), {10, -10, 0}} * file_rotation(X, -45);
  const auto ours = [](const Vec3& p) { return Vec3(p.x, -p.z, p.y) * 0.01; };
  expect_near(joint_world(m, pose, "Spine"), ours(spine.translation), 1e-12, "Spine");
  expect_near(joint_world(m, pose, "Head"), ours(head.translation), 1e-12, "Head");
  expect_near(joint_world(m, pose, "Head_end"), ours(head.apply({0, 10, 0})), 1e-12, "Head_end");
  expect_near(joint_world(m, pose, "Leg_end"), ours(leg.apply({0, -50, 0})), 1e-12, "Leg_end");
}

TEST(Bvh, EulerAnglesRoundTripInEveryOrder) {
  const std::array<int, 3> orders[] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                       {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> outer(-kPi, kPi), middle(-kPi / 2, kPi / 2);
  for (const auto& order : orders) {
    for (int trial = 0; trial < 200; ++trial) {
      const Vec3 angles(outer(rng), middle(rng), outer(rng));
      const Mat3 r = rotation_from_euler(order, angles);
      const Vec3 back = euler_from_rotation(r, order);
      EXPECT_LT(norm(back - angles), 1e-9) << order[0] << order[1] << order[2];
      EXPECT_LT(rotation_distance(rotation_from_euler(order, back), r), 1e-12);
    }
    // gimbal lock: the middle angle at +-90deg; the rotation still comes back
    for (double b : {kPi / 2, -kPi / 2}) {
      const Mat3 r = rotation_from_euler(order, {0.3, b, -0.2});
      const Vec3 back = euler_from_rotation(r, order);
      EXPECT_NEAR(back.y, b, 1e-7);
      EXPECT_EQ(back.z, 0.0);
      EXPECT_LT(rotation_distance(rotation_from_euler(order, back), r), 1e-7);
    }
  }
  // the order matters, and the first angle is the outermost: ZXY (30, 0, 0) turns about z
  const Mat3 z30 = rotation_from_euler({2, 0, 1}, {30 * kDeg, 0, 0});
  EXPECT_LT(rotation_distance(z30, rotation_about_axis({0, 0, 1}, 30 * kDeg)), 1e-15);
}

// Joint i of `a` in `b`, a's export read back: the joint of the same name, or for a fixed leaf
// (written as an End Site, which has no name) its parent's PARENT_end tip.
int round_trip_joint(const Skeleton& a, int i, const Skeleton& b) {
  const int j = b.find_joint(a.joint_name(i));
  if (j >= 0 || a.joint_type(i) != JointType::kFixed || !a.children(i).empty() || i == 0) return j;
  // the k-th End Site of one parent is PARENT_end, PARENT_end2, ...
  int k = 0;
  for (int c : a.children(a.parent(i))) {
    if (c == i) break;
    if (a.joint_type(c) == JointType::kFixed && a.children(c).empty()) ++k;
  }
  const std::string base = a.joint_name(a.parent(i)) + "_end";
  return b.find_joint(k == 0 ? base : base + std::to_string(k + 1));
}

// Every rotation and position of `a`'s joints at `qa` against the joints of the same name in `b`
// at `qb` (see round_trip_joint): local (parent-from-body) rotations within kRoundTripRadians, and
// world transforms.
void expect_same_motion(const Skeleton& a, const std::vector<double>& qa, const Skeleton& b,
                        const std::vector<double>& qb, const std::string& what) {
  Pose pa(a), pb(b);
  pa.q = qa;
  pb.q = qb;
  forward_kinematics(a, pa);
  forward_kinematics(b, pb);
  for (int i = 0; i < a.joint_count(); ++i) {
    const int j = round_trip_joint(a, i, b);
    ASSERT_GE(j, 0) << what << ": no joint " << a.joint_name(i) << " after the round trip";
    const Rigid& wa = pa.world_from_body[i];
    const Rigid& wb = pb.world_from_body[j];
    EXPECT_LT(norm(wa.translation - wb.translation), 1e-9) << what << " " << a.joint_name(i);
    EXPECT_LT(rotation_distance(wa.rotation, wb.rotation), kRoundTripRadians)
        << what << " " << a.joint_name(i);
    if (a.parent(i) >= 0) {
      const Mat3 la = glm::transpose(pa.world_from_body[a.parent(i)].rotation) * wa.rotation;
      const Mat3 lb = glm::transpose(pb.world_from_body[b.parent(j)].rotation) * wb.rotation;
      EXPECT_LT(rotation_distance(la, lb), kRoundTripRadians) << what << " " << a.joint_name(i);
    }
  }
}

TEST(Bvh, ExportThenImportGivesTheSameJointAnglesForBvhSkeletons) {
  // a BVH skeleton with a 6-channel root and 3-channel joints comes back joint for joint, with the
  // same joint values (not only the same rotations), frame for frame
  const char* text =
      "HIERARCHY\nROOT pelvis\n{\n OFFSET 1 95 -2\n"
      " CHANNELS 6 Zposition Xposition Yposition Yrotation Xrotation Zrotation\n"
      " JOINT thigh\n {\n  OFFSET 9 -5 0\n  CHANNELS 3 Xrotation Zrotation Yrotation\n"
      "  JOINT shin\n  {\n   OFFSET 0 -42 1\n   CHANNELS 3 Yrotation Zrotation Xrotation\n"
      "   End Site\n   {\n    OFFSET 0 -40 0\n   }\n  }\n }\n"
      " JOINT chest\n {\n  OFFSET 0 25 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "  End Site\n  {\n   OFFSET 0 30 0\n  }\n }\n}\n"
      "MOTION\nFrames: 4\nFrame Time: 0.0333333\n"
      "0 0 95 0 0 0 0 0 0 0 0 0 0 0 0\n"
      "2.5 1 96 170 -30 20 45 -10 5 -60 80 -20 10 20 30\n"
      "5 1.5 97 -175 -35 25 50 -15 10 -65 85 -25 15 25 35\n"
      "7.5 2 98 179 89.9 0 -120 60 -150 -90 10 90 -179 -89 1\n";
  const Result<Model> first = parse_bvh(text, "walk.bvh");
  ASSERT_TRUE(first.ok()) << first.error();
  const Skeleton& s = first->skeleton;
  const Result<std::string> bvh = format_bvh(s, *first->clip);
  ASSERT_TRUE(bvh.ok()) << bvh.error();
  const Result<Model> second = parse_bvh(*bvh, "walk_again.bvh");
  ASSERT_TRUE(second.ok()) << second.error() << "\n" << *bvh;
  const Skeleton& t = second->skeleton;
  ASSERT_EQ(t.joint_count(), s.joint_count());
  for (int i = 0; i < s.joint_count(); ++i) {
    EXPECT_EQ(t.joint_name(i), s.joint_name(i));
    EXPECT_EQ(t.joint_type(i), s.joint_type(i));
    EXPECT_LT(norm(t.center(i) - s.center(i)), 1e-12) << s.joint_name(i);
  }
  ASSERT_EQ(second->clip->keys.size(), 4u);
  for (std::size_t f = 0; f < 4; ++f) {
    EXPECT_NEAR(second->clip->keys[f].time, first->clip->keys[f].time, 1e-12);
    const auto& qa = first->clip->keys[f].q;
    const auto& qb = second->clip->keys[f].q;
    for (int k = 0; k < s.dof_count(); ++k)
      EXPECT_NEAR(qb[k], qa[k], kRoundTripRadians) << "frame " << f << " " << s.dof_name(k);
    expect_same_motion(s, qa, t, qb, "frame " + std::to_string(f));
  }
}

TEST(Bvh, ExportThenImportKeepsEveryJointTypesMotion) {
  // free root, spherical, revolute, prismatic, a fixed joint with a child, revolute leaves: after
  // the round trip revolute and fixed joints are spherical and the prismatic one is free, so the
  // comparison is of rotations and positions, joint by joint, by name
  const Skeleton s = test::make_mixed_tree();
  std::mt19937 rng(17);
  Clip clip = make_clip(s);
  for (int i = 0; i < 6; ++i) set_key(clip, 0.04 * i, test::random_q(s, rng, 2.5));
  const Result<std::string> bvh = format_bvh(s, clip);
  ASSERT_TRUE(bvh.ok()) << bvh.error();
  const Result<Model> back = parse_bvh(*bvh, "mixed.bvh");
  ASSERT_TRUE(back.ok()) << back.error() << "\n" << *bvh;
  const Skeleton& t = back->skeleton;
  EXPECT_EQ(t.joint_type(t.find_joint("knee")), JointType::kSpherical);
  EXPECT_EQ(t.joint_type(t.find_joint("slide")), JointType::kFree);
  EXPECT_EQ(t.joint_type(t.find_joint("tool")), JointType::kSpherical);
  EXPECT_EQ(t.joint_type(t.find_joint("finger_end")), JointType::kFixed);  // its bone tip
  for (int i = 0; i < s.joint_count(); ++i)
    EXPECT_LT(norm(t.center(t.find_joint(s.joint_name(i))) - s.center(i)), 1e-12);
  ASSERT_EQ(back->clip->keys.size(), clip.keys.size());
  for (std::size_t f = 0; f < clip.keys.size(); ++f) {
    expect_same_motion(s, clip.keys[f].q, t, back->clip->keys[f].q, "key " + std::to_string(f));
    // a revolute angle comes back as the rotation vector angle * axis (|angle| < pi here)
    const auto& q = clip.keys[f].q;
    const int knee = s.find_joint("knee");
    const Vec3 expected = q[s.dof_offset(knee)] * s.axis(knee);
    const int k2 = t.dof_offset(t.find_joint("knee"));
    const auto& q2 = back->clip->keys[f].q;
    if (std::abs(q[s.dof_offset(knee)]) < kPi)
      expect_near({q2[k2], q2[k2 + 1], q2[k2 + 2]}, expected, kRoundTripRadians, "knee");
  }
}

TEST(Bvh, ExportOfEveryBundledModelRoundTrips) {
  for (const std::string& path : test::bundled_model_paths()) {
    SCOPED_TRACE(path);
    const Result<Model> m = load_model(path);
    ASSERT_TRUE(m.ok()) << m.error();
    // its forward-kinematics animation, keyed at 10 fps for two seconds
    Clip clip = make_clip(m->skeleton);
    for (int i = 0; i <= 20; ++i) {
      std::vector<double> q;
      sample_model_motion(*m, 0.1 * i, q);
      set_key(clip, 0.1 * i, q);
    }
    const Result<std::string> bvh = format_bvh(m->skeleton, clip);
    ASSERT_TRUE(bvh.ok()) << bvh.error();
    const Result<Model> back = parse_bvh(*bvh, "bundled.bvh");
    ASSERT_TRUE(back.ok()) << back.error();
    ASSERT_EQ(back->clip->keys.size(), clip.keys.size());
    for (std::size_t f = 0; f < clip.keys.size(); f += 5)
      expect_same_motion(m->skeleton, clip.keys[f].q, back->skeleton, back->clip->keys[f].q,
                         "key " + std::to_string(f));
  }
}

TEST(Bvh, ADeepChainExportsWithoutRecursionInLinearSize) {
  // 20000 joints in a chain: the writer recursed per joint with one tab per level (a 200 MB
  // hierarchy, a crash at 100000); now a stack, and the indentation stops at 32 tabs
  const int n = 20000;
  const Skeleton s = test::make_chain(JointType::kRevolute, n);
  Clip clip = make_clip(s);
  set_key(clip, 0.0, std::vector<double>(static_cast<std::size_t>(s.dof_count()), 0.1));
  const Result<std::string> text = format_bvh(s, clip);
  ASSERT_TRUE(text.ok()) << text.error();
  EXPECT_LT(text->size(), static_cast<std::size_t>(n) * 400);  // 312 bytes a joint; 10 KB deep
  std::size_t deepest = 0;
  for (std::size_t at = 0; at < text->size(); at = text->find('\n', at) + 1)
    deepest = std::max(deepest, text->find_first_not_of('\t', at) - at);
  EXPECT_EQ(deepest, 33u);  // 32, and one more for the lines inside the deepest joints
  const Result<Model> back = parse_bvh(*text, "deep.bvh");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_GE(back->skeleton.joint_count(), n);
}

TEST(Bvh, ExportUsesTheStandardLayout) {
  const Model arm = test::load_bundled("arm2.model");
  Clip clip = make_clip(arm.skeleton);
  set_key(clip, 0.0, {0.0, 0.0});
  set_key(clip, 0.5, {kPi / 2, -kPi / 2});
  const Result<std::string> bvh = format_bvh(arm.skeleton, clip);
  ASSERT_TRUE(bvh.ok()) << bvh.error();
  const std::string& text = *bvh;
  // line by line as Blender's importer expects: the name, '{', OFFSET, CHANNELS
  EXPECT_EQ(text.rfind("HIERARCHY\nROOT base\n{\n\tOFFSET ", 0), 0u) << text;
  EXPECT_NE(text.find("\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                      "\tJOINT shoulder\n\t{\n\t\tOFFSET "),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"), std::string::npos);
  EXPECT_NE(text.find("End Site\n\t\t\t{\n\t\t\t\tOFFSET "), std::string::npos) << text;
  EXPECT_NE(text.find("MOTION\nFrames: 2\nFrame Time: 0.5\n"), std::string::npos) << text;
  // y-up centimetres: the shoulder 1 m above the base is 100 up the file's y; the forearm's
  // End Site is the far end of its capsule, 0.7 m along x
  EXPECT_NE(text.find("\t\tOFFSET 0 100 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\t\t\t\tOFFSET 70 0 0\n"), std::string::npos) << text;
  // the shoulder turns about -y in Marionette, which is the file's +z (x -> x, y -> z, z -> -y
  // inverted): shoulder 90deg -> Zrotation 90, elbow -90deg -> Zrotation -90; the fixed base is
  // the ROOT at the origin, unrotated
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  EXPECT_EQ(last, "0 0 0 0 0 0 90 0 0 -90 0 0\n") << last;
}

TEST(Bvh, UnevenKeysAreSampledAtTheRequestedRate) {
  const Model arm = test::load_bundled("arm2.model");
  Clip clip = make_clip(arm.skeleton);
  set_key(clip, 0.0, {0.0, 0.0});
  set_key(clip, 0.1, {0.1, 0.0});
  set_key(clip, 1.0, {1.0, 0.5});
  const auto frames = [&](const BvhExportOptions& o) {
    const Result<std::string> bvh = format_bvh(arm.skeleton, clip, o);
    EXPECT_TRUE(bvh.ok());
    const Result<Model> back = parse_bvh(*bvh, "u.bvh");
    EXPECT_TRUE(back.ok());
    return *back->clip;
  };
  const Clip at30 = frames({});  // uneven keys: 30 fps, frames 0..30 over the 1 s
  ASSERT_EQ(at30.keys.size(), 31u);
  EXPECT_NEAR(at30.keys[1].time, 1.0 / 30, 1e-12);
  BvhExportOptions ten;
  ten.fps = 10;
  const Clip at10 = frames(ten);
  ASSERT_EQ(at10.keys.size(), 11u);
  // frame 5 is t = 0.5 s: the shoulder (revolute about -y) at 0.1 + (0.4 / 0.9) * 0.9 = 0.5 rad,
  // which re-imports as the rotation vector (0, -0.5, 0)
  const auto at = std::find(at10.dof_names.begin(), at10.dof_names.end(), "shoulder.y");
  ASSERT_NE(at, at10.dof_names.end());
  const std::size_t shoulder_y = static_cast<std::size_t>(at - at10.dof_names.begin());
  EXPECT_NEAR(at10.keys[5].q[shoulder_y], -0.5, 1e-9);
  // the last frame is the last key even for a looping clip (which is back at its first key there)
  clip.end = ClipEnd::kLoop;
  const Clip looped = frames(ten);
  EXPECT_NEAR(looped.keys[10].q[shoulder_y], -1.0, 1e-9);
}

TEST(Bvh, ScaleAndUpAxisOptions) {
  const std::string text = *read_file(mixed_orders_path());
  BvhImportOptions metres;
  metres.scale = 1.0;
  const Result<Model> m = parse_bvh(text, "m.bvh", metres);
  ASSERT_TRUE(m.ok()) << m.error();
  expect_near(m->skeleton.center(3), {0, 0, 160}, 1e-12, "head end in file units");
  BvhImportOptions z_up;
  z_up.z_up = true;
  const Result<Model> z = parse_bvh(text, "z.bvh", z_up);
  ASSERT_TRUE(z.ok()) << z.error();
  // a z-up file is taken as it is; its height along z is only 0, so it is read as metres
  expect_near(z->skeleton.center(3), {0, 160, 0}, 1e-12, "head end, z-up");
  EXPECT_EQ(detect_bvh_scale(1.8), 1.0);
  EXPECT_EQ(detect_bvh_scale(170), 0.01);
  EXPECT_EQ(detect_bvh_scale(1700), 0.001);
  BvhImportOptions negative;
  negative.scale = -1;
  EXPECT_EQ(parse_bvh(text, "n.bvh", negative).error(),
            "n.bvh: the BVH scale must be a positive number of metres per file unit (or 0 to "
            "detect it)");
}

TEST(Bvh, LoadModelReadsBvhWithItsClip) {
  const Result<Model> m = load_model(mixed_orders_path());
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_TRUE(m->clip.has_value());
  EXPECT_EQ(m->source, mixed_orders_path());
  // the model's motion is the clip: at t = 0.5 s, frame 2
  std::vector<double> q;
  sample_model_motion(*m, 0.5, q);
  EXPECT_EQ(q, m->clip->keys[1].q);
  // and its clip can be saved as a .clip file and read back for the same model
  const std::string dir = test::make_temp_dir("bvh");
  ASSERT_TRUE(save_clip_file(*m->clip, dir + "/motion.clip").ok());
  EXPECT_TRUE(load_clip_file(dir + "/motion.clip", &m->skeleton).ok());
  std::filesystem::remove_all(dir);
}

TEST(Bvh, ExportErrors) {
  const Model arm = test::load_bundled("arm2.model");
  const Skeleton other = test::make_mixed_tree();
  const Clip wrong = make_clip(other);
  EXPECT_EQ(format_bvh(arm.skeleton, wrong).error(),
            "the clip does not fit the model: the clip has 15 DOF but the model 'Two-link planar "
            "arm' has 2");
  BvhExportOptions bad;
  bad.units_per_metre = 0;
  EXPECT_EQ(format_bvh(arm.skeleton, make_clip(arm.skeleton), bad).error(),
            "BVH export: units per metre must be a positive number");
  const Result<void> r =
      save_bvh_file(arm.skeleton, make_clip(arm.skeleton), "/nonexistent/dir/a.bvh");
  EXPECT_EQ(r.error(), "/nonexistent/dir/a.bvh: cannot write (No such file or directory)");
}

TEST(Bvh, LenientWhereBlenderIs) {
  // lower-case keywords and channels, CRLF line ends, a name after 'End Site', a name with a
  // space (joined with '_'), '{' on the joint's line, a ROOT with rotations only
  const char* text =
      "hierarchy\r\nroot My Root {\r\n offset 0 0 0\r\n channels 3 zrotation xrotation "
      "yrotation\r\n end site tip\r\n {\r\n  offset 0 1 0\r\n }\r\n}\r\nmotion\r\nframes: 1\r\n"
      "frame time: 0\r\n0 90 0\r\n";
  const Result<Model> m = parse_bvh(text, "lenient.bvh");
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->skeleton.joint_name(0), "My_Root");
  EXPECT_EQ(m->skeleton.joint_type(0), JointType::kSpherical);
  EXPECT_EQ(m->skeleton.joint_name(1), "My_Root_end");
  // Xrotation 90 turns the tip (file +y, ours +z) towards file +z, ours -y
  const Pose pose = pose_at_key(*m, 0);
  expect_near(pose.world_from_body[1].translation, {0, -1, 0}, 1e-12, "tip");
}

}  // namespace
}  // namespace marionette
