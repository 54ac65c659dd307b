#include "marionette/formats/model_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "marionette/formats/file_io.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// Every field of two skeletons, exactly (a round trip must not lose a bit).
void expect_same_skeleton(const Skeleton& a, const Skeleton& b) {
  ASSERT_EQ(a.joint_count(), b.joint_count());
  ASSERT_EQ(a.dof_count(), b.dof_count());
  EXPECT_EQ(a.name(), b.name());
  EXPECT_EQ(a.density(), b.density());
  for (int i = 0; i < a.joint_count(); ++i) {
    SCOPED_TRACE(a.joint_name(i));
    EXPECT_EQ(a.joint_name(i), b.joint_name(i));
    EXPECT_EQ(a.joint_type(i), b.joint_type(i));
    EXPECT_EQ(a.parent(i), b.parent(i));
    EXPECT_EQ(a.center(i), b.center(i));
    EXPECT_EQ(a.axis(i), b.axis(i));
    const Link &la = a.link(i), &lb = b.link(i);
    EXPECT_EQ(la.name, lb.name);
    EXPECT_EQ(la.mass, lb.mass);
    EXPECT_EQ(la.com_body, lb.com_body);
    ASSERT_EQ(la.shapes.size(), lb.shapes.size());
    for (std::size_t k = 0; k < la.shapes.size(); ++k) {
      const Shape &sa = la.shapes[k], &sb = lb.shapes[k];
      EXPECT_EQ(sa.type, sb.type);
      EXPECT_EQ(sa.center, sb.center);
      EXPECT_EQ(sa.rpy, sb.rpy);
      EXPECT_EQ(sa.from, sb.from);
      EXPECT_EQ(sa.to, sb.to);
      EXPECT_EQ(sa.size, sb.size);
      EXPECT_EQ(sa.color, sb.color);
    }
  }
  for (int k = 0; k < a.dof_count(); ++k) {
    EXPECT_EQ(a.lower(k), b.lower(k));
    EXPECT_EQ(a.upper(k), b.upper(k));
    EXPECT_EQ(a.weight(k), b.weight(k));
  }
}

// One of everything the format has.
const char* const kEverything = R"(# a model with every feature
marionette-model 1
name Every feature   # a comment after the name
density 950
damping 0.02

joint root free
  center 0 0 1
  limit -1 1 -1 1 0 2 -inf inf -30deg 30deg -1 1
  link pelvis
  color 0.2 0.4 0.6
  box center 0 0 0 size 0.3 0.2 0.1 rotate 0 0 10deg
  ellipsoid center 0 0 0.1 radii 0.1 0.12 0.08 color 1 0 0

joint hip spherical
  parent root
  center 0.1 0 0.9
  limit -90deg 90deg -45deg 45deg -1 1
  weight 2 3 4
  capsule from 0 0 0 to 0 0 -0.4 radius 0.05

joint knee revolute
  parent hip
  center 0.1 0 0.5
  axis 1 0 0
  limit 0 150deg
  mass 3.5
  com 0 0 -0.2
  cylinder from 0 0 0 to 0 0 -0.4 radius 0.04

joint slider prismatic
  parent root
  center -0.1 0 1
  axis 0 0 1
  limit 0 0.25
  sphere center 0 0 0 radius 0.05

joint mount fixed
  parent slider
  center -0.1 0 1.2
  sphere center 0 0 0.02 radius 0.02

animate knee sine amplitude 30deg period 2 offset 40deg
animate hip.y sine amplitude 0.2 period 1.5 phase 90deg
animate root.tz sine amplitude 0.01 period 1
)";

TEST(ModelFile, ParsesEveryFeature) {
  Result<Model> m = parse_model(kEverything, "every.model");
  ASSERT_TRUE(m.ok()) << m.error();
  const Skeleton& s = m->skeleton;
  EXPECT_EQ(s.name(), "Every feature");
  EXPECT_EQ(s.joint_count(), 5);
  EXPECT_EQ(s.dof_count(), 6 + 3 + 1 + 1);
  EXPECT_EQ(m->damping, 0.02);
  EXPECT_EQ(s.link(0).name, "pelvis");
  EXPECT_EQ(s.link(1).name, "hip");  // defaults to the joint's name
  EXPECT_EQ(s.link(0).shapes[1].color, Vec3(1, 0, 0));
  EXPECT_EQ(s.link(0).shapes[0].color, Vec3(0.2, 0.4, 0.6));
  EXPECT_EQ(s.upper(3), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(s.upper(9), 150 * kPi / 180, 1e-15);  // knee is DOF 9
  EXPECT_EQ(s.weight(7), 3.0);
  EXPECT_EQ(s.link(2).mass, 3.5);
  EXPECT_TRUE(s.mass_given(2));
  EXPECT_FALSE(s.mass_given(1));
  EXPECT_NEAR(s.link(1).mass,
              950 * (kPi * 0.05 * 0.05 * 0.4 + 4.0 / 3.0 * kPi * 0.05 * 0.05 * 0.05), 1e-12);
  ASSERT_EQ(m->animation.size(), 3u);
  EXPECT_EQ(m->animation[0].dof, 9);
  EXPECT_EQ(m->animation[1].dof, 7);
  EXPECT_EQ(m->animation[2].dof, 2);
}

TEST(ModelFile, RoundTripIsExact) {
  Result<Model> first = parse_model(kEverything, "every.model");
  ASSERT_TRUE(first.ok()) << first.error();
  const std::string text = format_model(*first);
  Result<Model> second = parse_model(text, "written.model");
  ASSERT_TRUE(second.ok()) << second.error() << "\n" << text;
  expect_same_skeleton(first->skeleton, second->skeleton);
  EXPECT_EQ(format_model(*second), text);
  ASSERT_EQ(second->animation.size(), first->animation.size());
  for (std::size_t i = 0; i < first->animation.size(); ++i) {
    EXPECT_EQ(second->animation[i].dof, first->animation[i].dof);
    EXPECT_EQ(second->animation[i].amplitude, first->animation[i].amplitude);
    EXPECT_EQ(second->animation[i].phase, first->animation[i].phase);
    EXPECT_EQ(second->animation[i].offset, first->animation[i].offset);
  }
}

TEST(ModelFile, BundledModelsRoundTripThroughFiles) {
  const std::string dir = test::make_temp_dir("roundtrip");
  for (const std::string& path : test::bundled_model_paths()) {
    SCOPED_TRACE(path);
    Result<Model> a = load_model(path);  // .model or .urdf, written back as .model text
    ASSERT_TRUE(a.ok()) << a.error();
    const std::string out = dir + "/" + std::filesystem::path(path).filename().string();
    ASSERT_TRUE(save_model_file(*a, out).ok());
    Result<Model> b = load_model_file(out);
    ASSERT_TRUE(b.ok()) << b.error();
    expect_same_skeleton(a->skeleton, b->skeleton);
  }
  std::filesystem::remove_all(dir);
}

// The error for `text`, or "(loaded)".
std::string error_of(const std::string& text) {
  Result<Model> m = parse_model(text, "bad.model");
  return m ? "(loaded)" : m.error();
}

const std::string kHead = "marionette-model 1\njoint a revolute\n  center 0 0 0\n  axis 0 0 1\n";

TEST(ModelFile, ErrorsNameFileLineAndWhatWasExpected) {
  EXPECT_EQ(error_of(""),
            "bad.model:1: no joints (a model needs at least one 'joint NAME TYPE' block)");
  EXPECT_EQ(error_of("marionette-model 2\n"),
            "bad.model:1: unsupported format version '2', expected 1");
  EXPECT_EQ(
      error_of("jiont a revolute\n"),
      "bad.model:1: unknown keyword 'jiont' (expected one of: marionette-model, name, density, "
      "damping, joint, animate; inside a joint: parent, center, axis, limit, weight, link, "
      "color, mass, com, box, sphere, ellipsoid, cylinder, capsule)");
  EXPECT_EQ(error_of("joint a hinge\n"),
            "bad.model:1: unknown joint type 'hinge' (expected revolute, prismatic, spherical, "
            "free or fixed)");
  EXPECT_EQ(error_of("center 0 0 0\n"),
            "bad.model:1: 'center' outside a joint (start one with 'joint NAME TYPE')");
  EXPECT_EQ(error_of(kHead + "  limit -1 x\n"),
            "bad.model:5: expected an angle (radians, or degrees as 30deg), got 'x'");
  EXPECT_EQ(error_of(kHead + "  limit 1 -1\n"),
            "bad.model:5: lower limit '1' is above upper limit '-1'");
  EXPECT_EQ(error_of(kHead + "  limit 1\n"),
            "bad.model:5: expected 2 numbers (lower upper) after 'limit', got 1 value");
  EXPECT_EQ(error_of("joint a revolute\n  center 0 0\n"),
            "bad.model:2: expected 3 numbers x y z after 'center', got 2 values");
  EXPECT_EQ(error_of("joint a revolute\n  center 0 0 nan\n"),
            "bad.model:2: expected a coordinate in metres, got 'nan'");
  EXPECT_EQ(error_of("joint a revolute\n  center 0 0 1e999\n"),
            "bad.model:2: expected a coordinate in metres, got '1e999'");
  EXPECT_EQ(error_of("joint a revolute\n  center 0 0 0\n  axis 0 0 0\n"),
            "bad.model:3: axis has zero length");
  EXPECT_EQ(error_of("joint a revolute\n  center 0 0 0\n"),
            "bad.model:1: joint 'a' has no 'axis' line");
  EXPECT_EQ(error_of("joint a revolute\n  axis 0 0 1\n"),
            "bad.model:1: joint 'a' has no 'center' line");
  EXPECT_EQ(error_of(kHead + "joint b revolute\n  parent c\n"),
            "bad.model:6: parent 'c' is not a joint defined above 'b' (joints must come after "
            "their parent)");
  EXPECT_EQ(error_of(kHead + "joint b revolute\n  parent b\n"),
            "bad.model:6: joint 'b' cannot be its own parent");
  EXPECT_EQ(error_of(kHead + "joint a revolute\n"), "bad.model:5: duplicate joint name 'a'");
  EXPECT_EQ(error_of(kHead + "joint b revolute\n  center 0 0 1\n  axis 1 0 0\n"),
            "bad.model:5: joint 'b' has no 'parent' line");
  EXPECT_EQ(error_of(kHead + "  center 1 1 1\n"), "bad.model:5: duplicate 'center' for joint 'a'");
  EXPECT_EQ(error_of(kHead + "  box center 0 0 0\n"),
            "bad.model:5: box needs 'center X Y Z size X Y Z'");
  EXPECT_EQ(error_of(kHead + "  box center 0 0 0 size 1 -1 1\n"),
            "bad.model:5: box size must be positive");
  EXPECT_EQ(error_of(kHead + "  sphere center 0 0 0 radius 1 rotate 0 0 0\n"),
            "bad.model:5: unexpected 'rotate' in sphere (expected center, radius, color)");
  EXPECT_EQ(error_of(kHead + "  capsule from 0 0 0 radius 0.1\n"),
            "bad.model:5: capsule needs 'from X Y Z to X Y Z radius R'");
  EXPECT_EQ(error_of(kHead + "  cylinder from 0 0 0 to 0 0 0 radius 0.1\n"),
            "bad.model:5: cylinder needs two different end points");
  EXPECT_EQ(error_of(kHead + "  color 2 0 0\n"),
            "bad.model:5: colour components must be in [0, 1]");
  EXPECT_EQ(error_of(kHead + "  mass -1\n"), "bad.model:5: mass must not be negative, got '-1'");
  EXPECT_EQ(error_of(kHead + "animate a sine period 1\n"),
            "bad.model:5: animate needs 'amplitude A period P'");
  EXPECT_EQ(error_of(kHead + "animate z sine amplitude 1 period 1\n"),
            "bad.model:5: animate: 'z' is not a DOF of a joint defined above");
  EXPECT_EQ(error_of(kHead + "animate a sine amplitude 1 period 0\n"),
            "bad.model:5: period must be positive, got '0'");
  EXPECT_EQ(error_of(kHead + "density 3\n"),
            "bad.model:5: 'density' must come before the first joint");
  EXPECT_EQ(error_of("joint \xff revolute\n"), "bad.model:1: joint name is not valid UTF-8");
  EXPECT_EQ(error_of("joint a fixed\n  center 0 0 0\n  axis 0 0 1\n"),
            "bad.model:3: a fixed joint has no axis");
}

TEST(ModelFile, LoadErrorsForFiles) {
  EXPECT_EQ(load_model("/nonexistent/x.model").error(),
            "/nonexistent/x.model: cannot open (No such file or directory)");
  EXPECT_EQ(load_model("robot.stl").error(),
            "robot.stl: unknown model file type '.stl' (expected .model, .urdf, .bvh, .gltf, "
            ".glb, .fbx, .dae or .x)");
}

TEST(ModelFile, CrLfLineEndingsAreFine) {
  std::string text = kHead;
  for (std::size_t i = text.find('\n'); i != std::string::npos; i = text.find('\n', i + 2))
    text.insert(i, "\r");
  EXPECT_EQ(error_of(text), "(loaded)");
}

TEST(ModelFile, AnimationSamplesSines) {
  Result<Model> m = parse_model(kEverything, "every.model");
  ASSERT_TRUE(m.ok());
  std::vector<double> q;
  sample_animation(*m, 0.5, q);  // knee: 40deg + 30deg sin(2 pi 0.5 / 2) = 70deg
  EXPECT_NEAR(q[9], 70 * kPi / 180, 1e-12);
  sample_animation(*m, 0.0, q);  // hip.y: 0.2 sin(90deg) = 0.2
  EXPECT_NEAR(q[7], 0.2, 1e-12);
}

TEST(ModelFile, TheReadmeExampleLoads) {
  // models/README.md promises its complete example is a working model
  Result<std::string> readme = read_file(test::models_dir() + "/README.md");
  ASSERT_TRUE(readme.ok()) << readme.error();
  const std::size_t start = readme->find("marionette-model 1\nname Desk lamp");
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = readme->find("```", start);
  Result<Model> m = parse_model(readme->substr(start, end - start), "README example");
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->skeleton.dof_count(), 6);
  EXPECT_EQ(m->animation.size(), 3u);
}

}  // namespace
}  // namespace marionette
