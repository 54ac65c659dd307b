// URDF import against independently computed forward kinematics, and its error messages.
#include "marionette/formats/urdf_import.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "marionette/formats/model_file.hpp"
#include "marionette/kinematics/pose.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// Expected values below carry 12 decimals; the importer's arithmetic is a few rotations deep.
constexpr double kTolerance = 1e-10;
constexpr double kPi2 = kPi / 2;

void expect_vec_near(const Vec3& a, const Vec3& b, const std::string& what,
                     double tol = kTolerance) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

// rows[r][c] = row r, column c (as the expected values are written)
void expect_rotation_near(const Mat3& m, const double (&rows)[3][3], const std::string& what) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c][r], rows[r][c], kTolerance) << what;
}

Model load_every_tag() {
  Result<Model> m = load_urdf_file(test::test_data_dir() + "/urdf/every_tag.urdf");
  if (!m) ADD_FAILURE() << m.error();
  return std::move(m).value();
}

// The error of parsing `text` as "bad.urdf".
std::string error_of(const std::string& text) {
  const Result<Model> m = parse_urdf(text, "bad.urdf");
  if (m) return "(loaded)";
  return m.error();
}

TEST(UrdfImport, TreeJointsAndLimits) {
  const Model m = load_every_tag();
  const Skeleton& s = m.skeleton;
  EXPECT_EQ(s.name(), "every_tag");
  // depth first from the root link, children in file order; the root link gets a fixed joint
  const char* const joints[] = {"base",       "yaw",         "lift",      "spin",
                                "tool_mount", "camera_tilt", "lens_mount"};
  const char* const links[] = {"base", "turret", "slider", "wheel", "tool", "camera", "lens"};
  const JointType types[] = {JointType::kFixed,    JointType::kRevolute, JointType::kPrismatic,
                             JointType::kRevolute, JointType::kFixed,    JointType::kRevolute,
                             JointType::kFixed};
  const int parents[] = {-1, 0, 1, 2, 3, 0, 5};
  ASSERT_EQ(s.joint_count(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(s.joint_name(i), joints[i]);
    EXPECT_EQ(s.link(i).name, links[i]);
    EXPECT_EQ(s.joint_type(i), types[i]) << joints[i];
    EXPECT_EQ(s.parent(i), parents[i]) << joints[i];
  }
  ASSERT_EQ(s.dof_count(), 4);
  const double inf = std::numeric_limits<double>::infinity();
  const double lower[] = {-1.5, 0.0, -inf, -0.5}, upper[] = {2.0, 0.5, inf, 0.5};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(s.lower(k), lower[k]) << s.dof_name(k);
    EXPECT_EQ(s.upper(k), upper[k]) << s.dof_name(k);
  }
}

// Expected values in these tests come from an independent pure-Python URDF forward kinematics
// (no Marionette code, no numpy): 4x4 matrices composed in URDF's own rotating frames,
//   T_child(q) = T_parent(q) * Trans(xyz) * Rz(yaw) Ry(pitch) Rx(roll) * Joint(q),
// Joint = Rodrigues rotation by q about the normalised axis (revolute, continuous) or translation
// by q along it (prismatic), T_visual = T_link * Trans(xyz) * Rpy. The q = 0 values were also
// checked by hand: e.g. the wheel frame is Trans(0, 0.2, 0.2) * Rz(90deg) * Rx(90deg), whose
// rotation maps (x, y, z) to (z, x, y), so the tool origin is (0, 0.2, 0.2) + (0.03, 0.1, 0.02).
TEST(UrdfImport, RestFramesInWorldCoordinates) {
  const Model m = load_every_tag();
  const Skeleton& s = m.skeleton;
  const Vec3 centers[] = {{0, 0, 0},         {0, 0, 0.1},     {0, 0.2, 0.1},   {0, 0.2, 0.2},
                          {0.03, 0.3, 0.22}, {-0.15, 0, 0.1}, {-0.15, 0, 0.15}};
  for (int i = 0; i < 7; ++i) expect_vec_near(s.center(i), centers[i], s.joint_name(i));
  // axes in world: yaw z (Rz(90) z); lift z (normalised from 0 0 2); spin: Rz(90) Rx(90) z = x;
  // camera_tilt: the default x
  expect_vec_near(s.axis(s.find_joint("yaw")), {0, 0, 1}, "yaw axis");
  expect_vec_near(s.axis(s.find_joint("lift")), {0, 0, 1}, "lift axis");
  expect_vec_near(s.axis(s.find_joint("spin")), {1, 0, 0}, "spin axis");
  expect_vec_near(s.axis(s.find_joint("camera_tilt")), {1, 0, 0}, "camera axis");
}

TEST(UrdfImport, ShapesMaterialsAndMass) {
  const Model m = load_every_tag();
  const Skeleton& s = m.skeleton;
  // base: a red box, mass and centre of mass from <inertial>
  const Link& base = s.link(s.find_link("base"));
  ASSERT_EQ(base.shapes.size(), 1u);  // <collision> is ignored
  EXPECT_EQ(base.shapes[0].type, ShapeType::kBox);
  expect_vec_near(base.shapes[0].center, {0, 0, 0.05}, "base box");
  expect_vec_near(base.shapes[0].size, {0.4, 0.3, 0.1}, "base box size");
  expect_vec_near(base.shapes[0].rpy, {0, 0, 0}, "base box rpy");
  expect_vec_near(base.shapes[0].color, {1, 0, 0}, "red");
  EXPECT_TRUE(s.mass_given(0));
  EXPECT_EQ(base.mass, 4.0);
  expect_vec_near(base.com_body, {0, 0, 0.05}, "base com");

  // turret: the cylinder along the turret's x, the world's y: from its joint 0.2 m along +y
  const Link& turret = s.link(s.find_link("turret"));
  ASSERT_EQ(turret.shapes.size(), 1u);
  EXPECT_EQ(turret.shapes[0].type, ShapeType::kCylinder);
  expect_vec_near(turret.shapes[0].from, {0, 0, 0}, "turret cylinder from");
  expect_vec_near(turret.shapes[0].to, {0, 0.2, 0}, "turret cylinder to");
  EXPECT_DOUBLE_EQ(turret.shapes[0].size.x, 0.05);
  expect_vec_near(turret.shapes[0].color, {0, 1, 0}, "inline green");
  EXPECT_FALSE(s.mass_given(1));  // no <inertial>: from the geometry's volume
  EXPECT_NEAR(turret.mass, Skeleton::kDefaultDensity * kPi * 0.05 * 0.05 * 0.2, 1e-9);

  // slider: a sphere in the material defined inside the turret's visual
  const Link& slider = s.link(s.find_link("slider"));
  ASSERT_EQ(slider.shapes.size(), 1u);
  EXPECT_EQ(slider.shapes[0].type, ShapeType::kSphere);
  EXPECT_DOUBLE_EQ(slider.shapes[0].size.x, 0.04);
  expect_vec_near(slider.shapes[0].color, {0, 1, 0}, "green by name");

  // wheel: a thin cylinder along the wheel's z, the world's x; a textured material is grey
  const Link& wheel = s.link(s.find_link("wheel"));
  ASSERT_EQ(wheel.shapes.size(), 1u);
  expect_vec_near(wheel.shapes[0].from, {-0.01, 0, 0}, "wheel from");
  expect_vec_near(wheel.shapes[0].to, {0.01, 0, 0}, "wheel to");
  expect_vec_near(wheel.shapes[0].color, {0.7, 0.7, 0.7}, "default grey");

  // camera: mesh only, so a bone to its child lens (0.05 m up), in the mesh's red. The bone
  // radius is 0.015 x the diagonal of the joint centres' box: x -0.15..0.03, y 0..0.3,
  // z 0..0.22, sqrt(0.18^2 + 0.3^2 + 0.22^2) = 0.41328...
  const Link& camera = s.link(s.find_link("camera"));
  ASSERT_EQ(camera.shapes.size(), 1u);
  EXPECT_EQ(camera.shapes[0].type, ShapeType::kCapsule);
  expect_vec_near(camera.shapes[0].from, {0, 0, 0}, "camera bone from");
  expect_vec_near(camera.shapes[0].to, {0, 0, 0.05}, "camera bone to");
  EXPECT_NEAR(camera.shapes[0].size.x, 0.015 * std::sqrt(0.18 * 0.18 + 0.09 + 0.22 * 0.22), 1e-12);
  expect_vec_near(camera.shapes[0].color, {1, 0, 0}, "camera in red");
  // lens: a frame without visuals stays without geometry
  EXPECT_TRUE(s.link(s.find_link("lens")).shapes.empty());
}

TEST(UrdfImport, NotesDampingAndAnimation) {
  const Model m = load_every_tag();
  ASSERT_EQ(m.notes.size(), 2u);
  // the camera's mesh is in a package nobody has: named, and its capsules kept
  EXPECT_NE(m.notes[0].find("every_tag.urdf:116: mesh 'package://cameras/meshes/camera.dae' not "
                            "drawn: package 'cameras' not found"),
            std::string::npos)
      << m.notes[0];
  EXPECT_NE(m.notes[0].find("link 'camera' is drawn as capsules"), std::string::npos) << m.notes[0];
  EXPECT_EQ(m.mesh, nullptr);
  EXPECT_NE(m.notes[1].find("<mimic> ignored"), std::string::npos) << m.notes[1];
  EXPECT_NE(m.notes[1].find("'camera_tilt'"), std::string::npos) << m.notes[1];
  EXPECT_EQ(m.damping, 0.002);
  ASSERT_EQ(m.animation.size(), 2u);
  EXPECT_EQ(m.animation[0].dof, 0);  // yaw
  EXPECT_EQ(m.animation[0].amplitude, 0.5);
  EXPECT_EQ(m.animation[0].period, 4.0);
  EXPECT_EQ(m.animation[0].phase, 0.25);
  EXPECT_EQ(m.animation[0].offset, 0.1);
  EXPECT_EQ(m.animation[1].dof, 1);  // lift
  EXPECT_EQ(m.animation[1].phase, 0.0);
  EXPECT_NE(m.source.find("every_tag.urdf"), std::string::npos);
}

TEST(UrdfImport, ForwardKinematicsMatchesUrdfSemantics) {
  // q = (yaw 0.5, lift 0.3, spin 0.7, camera_tilt 0.2); values from the Python calculation above
  const Model m = load_every_tag();
  const Skeleton& s = m.skeleton;
  Pose pose(s);
  pose.q = {0.5, 0.3, 0.7, 0.2};
  forward_kinematics(s, pose);
  const auto at = [&](const char* link) { return pose.world_from_body[s.find_link(link)]; };
  expect_vec_near(at("turret").translation, {0, 0, 0.1}, "turret");
  expect_vec_near(at("slider").translation, {-0.095885107721, 0.175516512378, 0.4}, "slider");
  expect_vec_near(at("wheel").translation, {-0.095885107721, 0.175516512378, 0.5}, "wheel");
  expect_vec_near(at("tool").translation, {-0.100049030389, 0.245713410984, 0.579718612469},
                  "tool");
  expect_vec_near(at("lens").translation, {-0.15, -0.009933466540, 0.149003328892}, "lens");

  // the tool's box: world pose of the shape frame = T_tool(q) * T_visual
  const Shape& box = s.link(s.find_link("tool")).shapes.at(0);
  const Rigid box_world = at("tool") * box.body_from_shape;
  expect_vec_near(box_world.translation, {-0.099844626200, 0.266058770593, 0.625391630339},
                  "tool box centre");
  const double box_rows[3][3] = {{0.060479049737, 0.730714012331, 0.679999497593},
                                 {0.064264150364, -0.682683622521, 0.727882676342},
                                 {0.996098591265, -0.000322062624, -0.088246771922}};
  expect_rotation_near(box_world.rotation, box_rows, "tool box rotation");

  // cylinders are symmetric about their axis: compare the world axis (the frame's third column)
  const Shape& turret = s.link(s.find_link("turret")).shapes.at(0);
  const Rigid turret_world = at("turret") * turret.body_from_shape;
  expect_vec_near(turret_world.translation, {-0.047942553860, 0.087758256189, 0.1},
                  "turret cylinder centre");
  expect_vec_near(turret_world.rotation[2], {-0.479425538604, 0.877582561890, 0.0},
                  "turret cylinder axis");
  const Shape& wheel = s.link(s.find_link("wheel")).shapes.at(0);
  const Rigid wheel_world = at("wheel") * wheel.body_from_shape;
  expect_vec_near(wheel_world.rotation[2], {0.877582561890, 0.479425538604, 0.0}, "wheel axis");
}

TEST(UrdfImport, RestPoseBoxRotationsSurviveGimbalLock) {
  // a box rotated by rpy inside a link whose frame is itself rotated: the importer turns the
  // combined rotation back into rpy, which must hold at pitch = +-90 degrees too
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int trial = 0; trial < 40; ++trial) {
    const Vec3 frame_rpy(angle(rng), angle(rng) / 2, angle(rng));
    Vec3 box_rpy(angle(rng), angle(rng) / 2, angle(rng));
    if (trial % 4 == 0) box_rpy.y = kPi2;
    if (trial % 4 == 1) box_rpy.y = -kPi2;
    if (trial % 4 == 2) box_rpy.y = kPi2 - 1e-10;
    const auto num = [](const Vec3& v) {
      char b[128];
      std::snprintf(b, sizeof b, "%.17g %.17g %.17g", v.x, v.y, v.z);
      return std::string(b);
    };
    const std::string text =
        "<robot name='r'><link name='a'/><link name='b'><visual><origin rpy='" + num(box_rpy) +
        "'/><geometry><box size='1 2 3'/></geometry></visual></link>"
        "<joint name='j' type='fixed'><parent link='a'/><child link='b'/><origin rpy='" +
        num(frame_rpy) + "'/></joint></robot>";
    const Result<Model> m = parse_urdf(text, "gimbal.urdf");
    ASSERT_TRUE(m) << m.error();
    // in the world-aligned body frame the box is turned by R(frame) R(box)
    const Mat3 expected = rotation_from_rpy(frame_rpy) * rotation_from_rpy(box_rpy);
    const Mat3 got = m->skeleton.link(1).shapes.at(0).body_from_shape.rotation;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) ASSERT_NEAR(got[c][r], expected[c][r], 1e-9) << "trial " << trial;
  }
}

TEST(UrdfImport, LoadModelDispatchesByExtension) {
  const Result<Model> m = load_model(test::test_data_dir() + "/urdf/every_tag.urdf");
  ASSERT_TRUE(m) << m.error();
  EXPECT_EQ(m->skeleton.dof_count(), 4);
}

const char* const kHead = "<?xml version='1.0'?>\n<robot name='bad'>\n";  // lines 1-2

TEST(UrdfImport, MalformedXml) {
  EXPECT_EQ(error_of(std::string(kHead) + "  <link name='a'>\n</robot>\n"),
            "bad.urdf:3: malformed XML: expected the closing tag of <link>");
  EXPECT_EQ(error_of(std::string(kHead) + "  <link name=a/>\n</robot>\n"),
            "bad.urdf:3: malformed XML: expected attributes as name=\"value\" in <link>");
  EXPECT_EQ(error_of(std::string(kHead) + "  <link name='a'/>\n"),
            "bad.urdf:2: malformed XML: an element is not closed (expected its closing tag)");
  EXPECT_EQ(error_of(""), "bad.urdf:1: empty file (expected a <robot> element)");
  EXPECT_EQ(error_of("<model name='x'/>\n"),
            "bad.urdf:1: expected a <robot> root element, got <model>");
  EXPECT_EQ(error_of("<robot name='x'><link name='a'/></robot>\n<robot name='y'/>\n"),
            "bad.urdf:2: expected one <robot> element, got a second top-level <robot>");
  EXPECT_EQ(error_of("<robot name='x'/>"), "bad.urdf:1: expected at least one <link>");
}

TEST(UrdfImport, JointErrors) {
  const std::string links = std::string(kHead) + "  <link name='a'/>\n  <link name='b'/>\n";
  // lines 3 and 4 are the links; the joint starts on line 5
  const auto joint = [&](const std::string& attrs, const std::string& body) {
    return links + "  <joint " + attrs + ">\n" + body + "  </joint>\n</robot>\n";
  };
  const std::string tree = "    <parent link='a'/>\n    <child link='b'/>\n";
  EXPECT_EQ(error_of(joint("name='j' type='hinge'", tree)),
            "bad.urdf:5: unknown joint type 'hinge' (expected revolute, continuous, prismatic or "
            "fixed)");
  EXPECT_EQ(error_of(joint("name='j' type='floating'", tree)),
            "bad.urdf:5: joint type 'floating' is not supported (expected revolute, continuous, "
            "prismatic or fixed)");
  EXPECT_EQ(error_of(joint("type='fixed'", tree)), "bad.urdf:5: <joint> needs a 'name' attribute");
  EXPECT_EQ(error_of(joint("name='j' type='fixed'",
                           "    <parent link='nowhere'/>\n"
                           "    <child link='b'/>\n")),
            "bad.urdf:6: parent link 'nowhere' of joint 'j' is not a <link> in this file");
  EXPECT_EQ(error_of(joint("name='j' type='fixed'", "    <child link='b'/>\n")),
            "bad.urdf:5: joint 'j' needs a <parent link=\"...\"/>");
  EXPECT_EQ(error_of(joint("name='j' type='fixed'", "    <parent link='a'/>\n")),
            "bad.urdf:5: joint 'j' needs a <child link=\"...\"/>");
  EXPECT_EQ(error_of(joint("name='j' type='fixed'",
                           "    <parent link='a'/>\n"
                           "    <child link='a'/>\n")),
            "bad.urdf:5: joint 'j' has link 'a' as both parent and child");
  EXPECT_EQ(error_of(joint("name='j' type='revolute'", tree)),
            "bad.urdf:5: revolute joint 'j' needs a <limit lower=... upper=...> (use type "
            "continuous for an unlimited revolute joint)");
  EXPECT_EQ(
      error_of(joint("name='j' type='prismatic'", tree + "    <limit lower='1' upper='0'/>\n")),
      "bad.urdf:8: <limit lower> is above <limit upper> for joint 'j'");
  EXPECT_EQ(error_of(joint("name='j' type='continuous'", tree + "    <axis xyz='0 0 0'/>\n")),
            "bad.urdf:8: <axis xyz> of joint 'j' has zero length");
}

TEST(UrdfImport, TreeErrors) {
  // a link with two parents
  EXPECT_EQ(error_of(std::string(kHead) +
                     "  <link name='a'/><link name='b'/><link name='c'/>\n"
                     "  <joint name='j1' type='fixed'><parent link='a'/><child link='c'/></joint>\n"
                     "  <joint name='j2' type='fixed'><parent link='b'/><child link='c'/></joint>\n"
                     "</robot>\n"),
            "bad.urdf:5: link 'c' has two parents: joint 'j1' (line 4) and joint 'j2' both name "
            "it as their child");
  // a cycle beside the root: b -> c -> b
  EXPECT_EQ(error_of(std::string(kHead) +
                     "  <link name='r'/><link name='b'/><link name='c'/>\n"
                     "  <joint name='j1' type='fixed'><parent link='b'/><child link='c'/></joint>\n"
                     "  <joint name='j2' type='fixed'><parent link='c'/><child link='b'/></joint>\n"
                     "</robot>\n"),
            "bad.urdf:4: joints 'j1', 'j2' form a cycle (link 'b' is its own ancestor)");
  // a cycle with no root at all: a -> b -> a
  EXPECT_EQ(error_of(std::string(kHead) +
                     "  <link name='a'/><link name='b'/>\n"
                     "  <joint name='ab' type='fixed'><parent link='a'/><child link='b'/></joint>\n"
                     "  <joint name='ba' type='fixed'><parent link='b'/><child link='a'/></joint>\n"
                     "</robot>\n"),
            "bad.urdf:4: joints 'ab', 'ba' form a cycle (link 'a' is its own ancestor)");
  // two roots
  EXPECT_EQ(error_of(std::string(kHead) + "  <link name='a'/>\n  <link name='b'/>\n</robot>\n"),
            "bad.urdf:4: two root links, 'a' (line 3) and 'b': expected every link but one to be "
            "a joint's child");
  EXPECT_EQ(error_of(std::string(kHead) + "  <link name='a'/>\n  <link name='a'/>\n</robot>\n"),
            "bad.urdf:4: duplicate link name 'a'");
}

TEST(UrdfImport, NumberAndGeometryErrors) {
  const auto visual = [](const std::string& inner) {
    return std::string(kHead) + "  <link name='a'>\n    <visual>\n" + inner +
           "    </visual>\n  </link>\n</robot>\n";
  };
  const std::string box = "      <geometry><box size='1 1 1'/></geometry>\n";
  EXPECT_EQ(error_of(visual("      <origin xyz='0 0'/>\n" + box)),
            "bad.urdf:5: expected 3 numbers in <origin xyz>, got '0 0'");
  EXPECT_EQ(error_of(visual("      <origin xyz='0 0 abc'/>\n" + box)),
            "bad.urdf:5: expected 3 numbers in <origin xyz>, got 'abc' (numbers must be finite)");
  EXPECT_EQ(error_of(visual("      <origin rpy='0 nan 0'/>\n" + box)),
            "bad.urdf:5: expected 3 numbers in <origin rpy>, got 'nan' (numbers must be finite)");
  EXPECT_EQ(error_of(visual("      <geometry><sphere radius='-1'/></geometry>\n")),
            "bad.urdf:5: <sphere radius> must be positive, got '-1'");
  EXPECT_EQ(error_of(visual("      <geometry><cylinder radius='0.1'/></geometry>\n")),
            "bad.urdf:5: <cylinder> needs a 'length' attribute");
  EXPECT_EQ(error_of(visual("      <geometry><capsule radius='0.1' length='1'/></geometry>\n")),
            "bad.urdf:5: unknown geometry <capsule> (expected box, cylinder, sphere or mesh)");
  EXPECT_EQ(error_of(visual("")), "bad.urdf:4: <visual> needs a <geometry>");
  EXPECT_EQ(error_of(visual(box + "      <material name='nope'/>\n")),
            "bad.urdf:6: material 'nope' is not defined (expected a top-level <material "
            "name=...> with a <color rgba=...>)");
  EXPECT_EQ(error_of(visual(box + "      <material name='m'><color rgba='1 0 0'/></material>\n")),
            "bad.urdf:6: expected 4 numbers in <color rgba>, got '1 0 0'");
  EXPECT_EQ(error_of(visual(box + "      <material name='m'><color rgba='2 0 0 1'/></material>\n")),
            "bad.urdf:6: expected <color rgba> components in [0, 1], got '2 0 0 1'");
  EXPECT_EQ(error_of(std::string(kHead) +
                     "  <link name='a'><inertial><mass value='-2'/></inertial></link>\n</robot>\n"),
            "bad.urdf:3: <mass value> must not be negative, got '-2'");
}

// Without <marionette damping> the recommendation scales with the robot's size squared (delta has
// units of length^2), so a robot twice as large gets four times the damping.
TEST(UrdfImport, DampingWithoutTheExtensionScalesWithSizeSquared) {
  auto robot_of_size = [](double s) {
    const std::string len = std::to_string(s), radius = std::to_string(0.1 * s);
    return parse_urdf(std::string(kHead) +
                          "  <link name='a'/>\n"
                          "  <link name='b'><visual><geometry><sphere radius='" +
                          radius +
                          "'/></geometry></visual></link>\n"
                          "  <joint name='j' type='continuous'><parent link='a'/><child link='b'/>"
                          "<origin xyz='0 0 " +
                          len + "'/></joint>\n</robot>\n",
                      "scaled.urdf");
  };
  const Result<Model> small = robot_of_size(1.0), large = robot_of_size(2.0);
  ASSERT_TRUE(small) << small.error();
  ASSERT_TRUE(large) << large.error();
  const double l = small->skeleton.characteristic_length();
  EXPECT_GT(l, 1.0);  // the joint offset plus the sphere
  EXPECT_NEAR(small->damping, 0.01 * l * l, 1e-12);
  EXPECT_NEAR(large->damping / small->damping, 4.0, 1e-9);
  EXPECT_NE(small->damping, Model::kDefaultDamping);
}

TEST(UrdfImport, ExtensionErrors) {
  const std::string robot = std::string(kHead) +
                            "  <link name='a'/><link name='b'/>\n"
                            "  <joint name='j' type='continuous'><parent link='a'/>"
                            "<child link='b'/></joint>\n";  // line 4
  EXPECT_EQ(error_of(robot + "  <marionette>\n    <animate joint='k' amplitude='1' period='1'/>\n"
                             "  </marionette>\n</robot>\n"),
            "bad.urdf:6: <animate joint> 'k' is not a moving <joint> in this file");
  EXPECT_EQ(error_of(robot + "  <marionette>\n    <animate joint='j' amplitude='1' period='0'/>\n"
                             "  </marionette>\n</robot>\n"),
            "bad.urdf:6: <animate period> must be positive, got '0'");
  EXPECT_EQ(error_of(robot + "  <marionette damping='x'/>\n</robot>\n"),
            "bad.urdf:5: expected a number in <marionette damping>, got 'x' (numbers must be "
            "finite)");
  EXPECT_EQ(error_of(robot + "  <marionette><wave/></marionette>\n</robot>\n"),
            "bad.urdf:5: unknown element <wave> in <marionette> (expected <animate>)");
}

TEST(UrdfImport, FileErrorsNameTheFile) {
  const std::string path = test::test_data_dir() + "/urdf/cycle.urdf";
  const Result<Model> m = load_model(path);
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error(),
            path + ":9: joints 'elbow', 'wrist' form a cycle (link 'forearm' is its own ancestor)");
  EXPECT_EQ(load_urdf_file("/nonexistent/robot.urdf").error(),
            "/nonexistent/robot.urdf: cannot open (No such file or directory)");
}

}  // namespace
}  // namespace marionette
