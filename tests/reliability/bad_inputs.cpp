#include "bad_inputs.hpp"

#include <ostream>

namespace marionette::test {
namespace {

// 10^6 joints, links or DOF names: each loader stops at its limit (100000) with one line.
constexpr int kMillion = 1000000;

// A valid start of a model: joint 'a' on lines 1 to 3.
const std::string kModel = "joint a revolute\n  center 0 0 0\n  axis 0 0 1\n";
// A valid start of a URDF (lines 1 to 3); the robot element is closed by kUrdfEnd.
const std::string kUrdf = "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"base\"/>\n";
const std::string kUrdfEnd = "</robot>\n";
// A joint from 'base' to link CHILD with EXTRA inside, as one line.
std::string urdf_joint(const std::string& name, const std::string& type, const std::string& parent,
                       const std::string& child, const std::string& extra = "") {
  return "  <joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/>" + extra + "</joint>\n";
}
// A BVH hierarchy of a ROOT and one JOINT with an End Site (lines 1 to 15), MOTION on line 16.
std::string bvh(const std::string& frames, const std::string& root_offset = "0 100 0",
                const std::string& channels = "3 Zrotation Xrotation Yrotation") {
  return "HIERARCHY\nROOT Hips\n{\n\tOFFSET " + root_offset +
         "\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         "\tJOINT Chest\n\t{\n\t\tOFFSET 0 20 0\n\t\tCHANNELS " +
         channels + "\n\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 30 0\n\t\t}\n\t}\n}\nMOTION\n" + frames;
}
// The start of a clip for models/arm2.model (DOF shoulder, elbow), lines 1 to 3.
const std::string kClip = "marionette-clip 1\nmodel Two-link planar arm\ndofs shoulder elbow\n";

// Bytes of a PNG header and a little binary after it.
const std::string kGarbage =
    std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\x03\x20", 20) + "\n\x01\x02\xfe";

std::string million_joint_model() {
  std::string s = "marionette-model 1\njoint j0 fixed\n  center 0 0 0\n";
  s.reserve(48u * kMillion);
  for (int i = 1; i < kMillion; ++i)
    s += "joint j" + std::to_string(i) + " fixed\n  parent j" + std::to_string(i - 1) +
         "\n  center 0 0 0\n";
  return s;
}

std::string million_link_urdf() {
  std::string s = "<robot name=\"big\">\n";
  s.reserve(24u * kMillion);
  for (int i = 0; i < kMillion; ++i) s += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  return s + "</robot>\n";
}

std::string million_joint_bvh() {
  std::string s = "HIERARCHY\n";
  s.reserve(50u * kMillion);
  for (int i = 0; i < kMillion; ++i)
    s += (i ? "JOINT j" : "ROOT j") + std::to_string(i) +
         "\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n";
  for (int i = 0; i < kMillion; ++i) s += "}\n";
  return s + "MOTION\nFrames: 0\nFrame Time: 0.1\n";
}

std::string million_dof_clip() {
  std::string s = "marionette-clip 1\nmodel Two-link planar arm\ndofs";
  s.reserve(10u * kMillion);
  for (int i = 0; i < kMillion; ++i) s += " d" + std::to_string(i);
  return s + "\n";
}

std::vector<BadInput> make_cases() {
  return {
      // ---- .model
      {"model_empty", "model", "",
       "1: no joints (a model needs at least one 'joint NAME TYPE' block)"},
      {"model_only_comments", "model", "# nothing\n\n   # here\n",
       "3: no joints (a model needs at least one 'joint NAME TYPE' block)"},
      {"model_truncated_block", "model", "joint a revolute\n  center 0 0 0\n",
       "1: joint 'a' has no 'axis' line"},
      {"model_truncated_line", "model", "joint a revolute\n  center 0 0",
       "2: expected 3 numbers x y z after 'center', got 2 values"},
      {"model_binary_garbage", "model", kGarbage,
       "1: unknown keyword '\\x89PNG' (expected one of: marionette-model, name, density, damping, "
       "joint, animate; inside a joint: parent, center, axis, limit, weight, link, color, mass, "
       "com, box, sphere, ellipsoid, cylinder, capsule)"},
      {"model_out_of_range_number", "model", "joint a revolute\n  center 0 0 1e999\n",
       "2: expected a coordinate in metres, got '1e999'"},
      {"model_huge_number", "model", "joint a revolute\n  center 0 0 1e300\n  axis 0 0 1\n",
       "2: expected a coordinate in metres, got '1e300' (numbers in model files are within "
       "+-1e9)"},
      {"model_nan", "model", "joint a revolute\n  center 0 nan 0\n",
       "2: expected a coordinate in metres, got 'nan'"},
      {"model_inf", "model", kModel + "  limit inf 1\n",
       "4: expected an angle (radians, or degrees as 30deg), got 'inf'"},
      {"model_negative_size", "model", kModel + "  box center 0 0 0 size 0.1 -0.2 0.1\n",
       "4: box size must be positive"},
      {"model_negative_radius", "model", kModel + "  sphere center 0 0 0 radius -1\n",
       "4: sphere radius must be positive"},
      {"model_negative_mass", "model", kModel + "  mass -2\n",
       "4: mass must not be negative, got '-2'"},
      {"model_negative_density", "model", "density -5\n" + kModel,
       "1: 'density' must be positive, got '-5'"},
      {"model_zero_period", "model", kModel + "animate a sine amplitude 1 period 0\n",
       "4: period must be positive, got '0'"},
      {"model_duplicate_joint", "model", kModel + "joint a fixed\n", "4: duplicate joint name 'a'"},
      {"model_duplicate_link", "model",
       kModel + "  link arm\njoint b fixed\n  parent a\n  center 0 0 1\n  link arm\n",
       "8: duplicate link name 'arm'"},
      {"model_unknown_parent", "model", kModel + "joint b fixed\n  parent nobody\n",
       "5: parent 'nobody' is not a joint defined above 'b' (joints must come after their "
       "parent)"},
      {"model_cycle", "model", kModel + "joint b fixed\n  parent c\njoint c fixed\n  parent b\n",
       "5: parent 'c' is not a joint defined above 'b' (joints must come after their parent)"},
      {"model_own_parent", "model", kModel + "joint b fixed\n  parent b\n",
       "5: joint 'b' cannot be its own parent"},
      {"model_second_root", "model", kModel + "joint b fixed\n  parent none\n",
       "5: only the first joint can be the root (it is 'a')"},
      {"model_zero_axis", "model", "joint a revolute\n  center 0 0 0\n  axis 0 0 0\n",
       "3: axis has zero length"},
      {"model_tiny_axis", "model", "joint a prismatic\n  center 0 0 0\n  axis 1e-12 0 0\n",
       "3: axis has zero length"},
      {"model_wrong_limit_count", "model", "joint a spherical\n  center 0 0 0\n  limit -1 1 -1 1\n",
       "3: expected 6 numbers (lower upper per DOF) after 'limit', got 4 values"},
      {"model_wrong_weight_count", "model", "joint a spherical\n  center 0 0 0\n  weight 1 2\n",
       "3: expected 3 numbers after 'weight', got 2 values"},
      {"model_limits_reversed", "model", kModel + "  limit 1 -1\n",
       "4: lower limit '1' is above upper limit '-1'"},
      {"model_colour_out_of_range", "model", kModel + "  color 0.5 1.5 0\n",
       "4: colour components must be in [0, 1]"},
      {"model_non_utf8_joint_name", "model", "joint arm\xff revolute\n",
       "1: joint name is not valid UTF-8"},
      {"model_overlong_utf8_name", "model", "joint a\xc0\xaf revolute\n",
       "1: joint name is not valid UTF-8"},
      {"model_non_utf8_model_name", "model", "name caf\xe9\n" + kModel,
       "1: model name is not valid UTF-8"},
      {"model_unsupported_version", "model", "marionette-model 7\n" + kModel,
       "1: unsupported format version '7', expected 1"},
      {"model_unknown_keyword", "model", kModel + "  colour 1 0 0\n",
       "4: unknown keyword 'colour' (expected one of: marionette-model, name, density, damping, "
       "joint, animate; inside a joint: parent, center, axis, limit, weight, link, color, mass, "
       "com, box, sphere, ellipsoid, cylinder, capsule)"},
      {"model_animate_unknown_dof", "model", kModel + "animate b sine amplitude 1 period 1\n",
       "4: animate: 'b' is not a DOF of a joint defined above"},
      {"model_cr_line_endings", "model", "marionette-model 1\rjoint a revolute\r",
       "1: expected the format version after 'marionette-model', got 4 values"},
      {"model_million_joints", "model", "", "300001: too many joints (at most 100000)",
       million_joint_model},
      // names a line break, tab or escape would corrupt when written back (issue 17, item 5)
      {"model_escape_in_joint_name", "model", "joint a\x1b[31m revolute\n",
       "1: joint name 'a\\x1b[31m' has a control character (names are printable words)"},
      {"model_nul_in_joint_name", "model", std::string("joint a\0b revolute\n", 19),
       "1: joint name 'a\\x00b' has a control character (names are printable words)"},
      {"model_delete_in_link_name", "model", kModel + "  link arm\x7f\n",
       "4: link name 'arm\\x7f' has a control character (names are printable words)"},
      {"model_tab_in_model_name", "model", "name my\tarm\n" + kModel,
       "1: model name 'my\\tarm' has a control character (a tab, an escape, ...)"},
      {"model_dof_names_clash", "model",
       "joint hip spherical\n  center 0 0 0\njoint hip.x revolute\n  parent hip\n  center 0 0 1\n"
       "  axis 1 0 0\n",
       "3: DOF name 'hip.x' of joint 'hip.x' is also a DOF of spherical joint 'hip' (line 1): "
       "clips name DOFs, so no two may share a name"},
      {"model_second_name", "model", "name One\nname Two\n" + kModel,
       "2: a second 'name' line (the first is line 1)"},
      {"model_second_damping", "model", "damping 0.01\nname Arm\ndamping 0.02\n" + kModel,
       "3: a second 'damping' line (the first is line 1)"},
      {"model_denormal_radius", "model", kModel + "  sphere center 0 0 0 radius 1e-320\n",
       "4: sphere radius must be at least 1e-6 m, got '1e-320'"},
      {"model_tiny_box", "model", kModel + "  box center 0 0 0 size 0.1 1e-7 0.1\n",
       "4: box size must be at least 1e-6 m, got '1e-7'"},
      {"model_tiny_capsule", "model", kModel + "  capsule from 0 0 0 to 0 0 1 radius 5e-7\n",
       "4: capsule radius must be at least 1e-6 m, got '5e-7'"},

      // ---- .urdf
      {"urdf_empty", "urdf", "", "1: empty file (expected a <robot> element)"},
      {"urdf_truncated", "urdf", kUrdf + "  <link name=\"arm\">\n    <visual>\n",
       "5: malformed XML: an element is not closed (expected its closing tag)"},
      {"urdf_binary_garbage", "urdf", kGarbage, "1: malformed XML*"},
      {"urdf_wrong_root", "urdf", "<model name=\"m\"/>\n",
       "1: expected a <robot> root element, got <model>"},
      {"urdf_no_links", "urdf", "<robot name=\"r\">\n</robot>\n",
       "1: expected at least one <link>"},
      {"urdf_unknown_joint_type", "urdf",
       kUrdf + "  <link name=\"arm\"/>\n" + urdf_joint("j", "hinge", "base", "arm") + kUrdfEnd,
       "5: unknown joint type 'hinge' (expected revolute, continuous, prismatic or fixed)"},
      {"urdf_unknown_parent", "urdf",
       kUrdf + "  <link name=\"arm\"/>\n" + urdf_joint("j", "fixed", "bsae", "arm") + kUrdfEnd,
       "5: parent link 'bsae' of joint 'j' is not a <link> in this file"},
      {"urdf_cycle", "urdf",
       kUrdf + "  <link name=\"a\"/>\n  <link name=\"b\"/>\n" +
           urdf_joint("ab", "continuous", "a", "b") + urdf_joint("ba", "continuous", "b", "a") +
           kUrdfEnd,
       "6: joints 'ab', 'ba' form a cycle (link 'a' is its own ancestor)"},
      {"urdf_two_parents", "urdf",
       kUrdf + "  <link name=\"arm\"/>\n" + urdf_joint("j1", "fixed", "base", "arm") +
           urdf_joint("j2", "fixed", "base", "arm") + kUrdfEnd,
       "6: link 'arm' has two parents: joint 'j1' (line 5) and joint 'j2' both name it as their "
       "child"},
      {"urdf_two_roots", "urdf", kUrdf + "  <link name=\"other\"/>\n" + kUrdfEnd,
       "4: two root links, 'base' (line 3) and 'other': expected every link but one to be a "
       "joint's child"},
      {"urdf_duplicate_link", "urdf", kUrdf + "  <link name=\"base\"/>\n" + kUrdfEnd,
       "4: duplicate link name 'base'"},
      {"urdf_zero_axis", "urdf",
       kUrdf + "  <link name=\"arm\"/>\n" +
           urdf_joint("j", "continuous", "base", "arm", "<axis xyz=\"0 0 0\"/>") + kUrdfEnd,
       "5: <axis xyz> of joint 'j' has zero length"},
      {"urdf_nan", "urdf",
       kUrdf + "  <link name=\"arm\"/>\n" +
           urdf_joint("j", "fixed", "base", "arm", "<origin xyz=\"0 nan 0\"/>") + kUrdfEnd,
       "5: expected 3 numbers in <origin xyz>, got 'nan' (numbers must be finite)"},
      {"urdf_out_of_range_number", "urdf",
       kUrdf + "  <link name=\"arm\"/>\n" +
           urdf_joint("j", "fixed", "base", "arm", "<origin xyz=\"0 0 -1e999\"/>") + kUrdfEnd,
       "5: expected 3 numbers in <origin xyz>, got '-1e999' (numbers must be finite)"},
      {"urdf_huge_number", "urdf",
       kUrdf + "  <link name=\"arm\"/>\n" +
           urdf_joint("j", "fixed", "base", "arm", "<origin xyz=\"0 0 -1e300\"/>") + kUrdfEnd,
       "5: expected 3 numbers in <origin xyz>, got '-1e300' (numbers in URDF files are within "
       "+-1e9)"},
      {"urdf_negative_size", "urdf",
       kUrdf +
           "  <link name=\"arm\">\n    <visual><geometry><box size=\"1 -1 1\"/></geometry>"
           "</visual>\n  </link>\n" +
           kUrdfEnd,
       "5: <box size> must be positive, got '1 -1 1'"},
      {"urdf_negative_mass", "urdf",
       kUrdf + "  <link name=\"arm\">\n    <inertial><mass value=\"-3\"/></inertial>\n  </link>\n" +
           kUrdfEnd,
       "5: <mass value> must not be negative, got '-3'"},
      {"urdf_limits_reversed", "urdf",
       kUrdf + "  <link name=\"arm\"/>\n" +
           urdf_joint("j", "revolute", "base", "arm", "<limit lower=\"1\" upper=\"-1\"/>") +
           kUrdfEnd,
       "5: <limit lower> is above <limit upper> for joint 'j'"},
      {"urdf_missing_limit", "urdf",
       kUrdf + "  <link name=\"arm\"/>\n" + urdf_joint("j", "revolute", "base", "arm") + kUrdfEnd,
       "5: revolute joint 'j' needs a <limit lower=... upper=...> (use type continuous for an "
       "unlimited revolute joint)"},
      {"urdf_wrong_count", "urdf",
       kUrdf + "  <link name=\"arm\"/>\n" +
           urdf_joint("j", "fixed", "base", "arm", "<origin xyz=\"0 0\"/>") + kUrdfEnd,
       "5: expected 3 numbers in <origin xyz>, got '0 0'"},
      {"urdf_line_break_in_attribute", "urdf",
       kUrdf + "  <link name=\"arm\"/>\n" +
           urdf_joint("j", "fixed", "base", "arm", "<origin xyz=\"0\n0\"/>") + kUrdfEnd,
       "5: expected 3 numbers in <origin xyz>, got '0\\n0'"},
      {"urdf_non_utf8_name", "urdf", kUrdf + "  <link name=\"arm\xff\"/>\n" + kUrdfEnd,
       "4: link name is not valid UTF-8"},
      {"urdf_million_links", "urdf", "", "100002: too many links (at most 100000)",
       million_link_urdf},
      // unexpanded xacro would load as a robot without its macros (issue 17, item 5)
      {"urdf_xacro_macro", "urdf",
       kUrdf +
           "  <xacro:macro name=\"arm\" params=\"side\">\n    <link name=\"${side}_arm\"/>\n"
           "  </xacro:macro>\n" +
           kUrdfEnd,
       "4: xacro is not URDF; run xacro first (found <xacro:macro>)"},
      {"urdf_xacro_nested", "urdf",
       kUrdf +
           "  <link name=\"arm\">\n    <visual>\n      <xacro:insert_block name=\"shape\"/>\n"
           "    </visual>\n  </link>\n" +
           kUrdfEnd,
       "6: xacro is not URDF; run xacro first (found <xacro:insert_block>)"},

      // ---- .bvh
      {"bvh_empty", "bvh", "", "1: expected 'HIERARCHY' as the first line, the file is empty"},
      {"bvh_binary_garbage", "bvh", kGarbage,
       "1: expected 'HIERARCHY' as the first line, got '\\x89PNG'"},
      {"bvh_truncated_hierarchy", "bvh", "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n",
       "4: the file ends inside ROOT 'Hips' (opened at line 2): expected '}' (missing braces)"},
      {"bvh_truncated_motion", "bvh", bvh("Frames: 9\nFrame Time: 0.1\n0 0 0 0 0 0 0 0 0\n"),
       "19: the MOTION section ends after 1 frame, but 'Frames: 9' (line 17) declares 9 "
       "(truncated MOTION)"},
      {"bvh_channel_count", "bvh", bvh("Frames: 0\nFrame Time: 0.1\n", "0 100 0", "3 Zrotation"),
       "9: 'CHANNELS 3' lists 1 channel name (bad channel count)"},
      {"bvh_too_many_channels", "bvh",
       bvh("Frames: 0\nFrame Time: 0.1\n", "0 100 0", "7 Zrotation Zrotation"),
       "9: 'CHANNELS 7': a joint has at most 6 channels (3 positions, 3 rotations)"},
      {"bvh_unknown_channel", "bvh",
       bvh("Frames: 0\nFrame Time: 0.1\n", "0 100 0", "3 Zrotation Xrotation Wrotation"),
       "9: unknown channel 'Wrotation' (expected Xposition, Yposition, Zposition, Xrotation, "
       "Yrotation or Zrotation)"},
      {"bvh_duplicate_joint", "bvh", "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tJOINT Hips\n",
       "5: joint name 'Hips' already used at line 2"},
      {"bvh_nan", "bvh", bvh("Frames: 1\nFrame Time: 0.1\n0 0 0 0 0 0 0 nan 0\n"),
       "19: frame 1, value 8 (Xrotation of 'Chest'): expected a number, got 'nan'"},
      {"bvh_out_of_range_number", "bvh", bvh("Frames: 0\nFrame Time: 0.1\n", "0 1e999 0"),
       "4: expected 3 numbers after 'OFFSET', got '1e999'"},
      {"bvh_huge_number", "bvh", bvh("Frames: 0\nFrame Time: 0.1\n", "0 1e300 0"),
       "4: expected 3 numbers after 'OFFSET', got '1e300' (numbers in BVH files are within "
       "+-1e9)"},
      {"bvh_negative_frames", "bvh", bvh("Frames: -3\nFrame Time: 0.1\n"),
       "17: expected 'Frames: N' after 'MOTION', got 'Frames: -3'"},
      {"bvh_zero_frame_time", "bvh", bvh("Frames: 2\nFrame Time: 0\n"),
       "18: 'Frame Time' must be positive for a motion of 2 frames"},
      {"bvh_wrong_value_count", "bvh", bvh("Frames: 1\nFrame Time: 0.1\n0 0 0 0 0 0 0 0\n"),
       "19: frame 1 has 8 values, expected 9 (one per channel in HIERARCHY)"},
      {"bvh_too_many_frames", "bvh",
       bvh("Frames: 1\nFrame Time: 0.1\n0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 "
           "0\n0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n"),
       "25: more frame lines than 'Frames: 1' (line 17) declares, by more than 5 (frame count "
       "mismatch)"},
      {"bvh_non_utf8_name", "bvh", "HIERARCHY\nROOT Hips\xfe\n",
       "2: joint name is not valid UTF-8"},
      {"bvh_million_joints", "bvh", "", "400002: more than 100000 joints", million_joint_bvh},

      // ---- .clip, for models/arm2.model
      {"clip_empty", "clip", "", "1: expected 'marionette-clip 1' as the first line, got nothing"},
      {"clip_binary_garbage", "clip", kGarbage,
       "1: expected 'marionette-clip 1' as the first line, got '\\x89PNG'"},
      {"clip_unsupported_version", "clip", "marionette-clip 2\n",
       "1: unsupported clip format version '2', expected 1"},
      {"clip_truncated_key", "clip", kClip + "key 0 0 0\nkey 0.5 1",
       "5: expected 3 numbers after 'key' (the time, then 2 values, one per DOF), got 2"},
      {"clip_times_out_of_order", "clip", kClip + "key 1 0 0\nkey 0.5 0 0\n",
       "5: key time '0.5' is not after the previous key's 1 (times must increase)"},
      {"clip_nan", "clip", kClip + "key 0 nan 0\n",
       "4: expected a number for DOF 'shoulder', got 'nan'"},
      {"clip_out_of_range_number", "clip", kClip + "key 1e999 0 0\n",
       "4: expected a number for the key's time, got '1e999'"},
      {"clip_huge_number", "clip", kClip + "key 0 1e300 0\n",
       "4: expected a number for DOF 'shoulder', got '1e300' (numbers in clip files are within "
       "+-1e9)"},
      {"clip_duplicate_dof", "clip", "marionette-clip 1\nmodel m\ndofs shoulder shoulder\n",
       "3: DOF name 'shoulder' appears twice"},
      {"clip_wrong_dofs", "clip", "marionette-clip 1\nmodel m\ndofs shoulder elbow.x\n",
       "3: DOF 1 is 'elbow.x' in the clip but 'elbow' in the model 'Two-link planar arm'"},
      {"clip_key_before_dofs", "clip", "marionette-clip 1\nmodel m\nkey 0 0 0\n",
       "3: expected a 'dofs' line (the DOF names) before the first key"},
      {"clip_non_utf8_model_name", "clip", "marionette-clip 1\nmodel caf\xe9\n",
       "2: model name is not valid UTF-8"},
      {"clip_million_dofs", "clip", "",
       "3: the clip has 1000000 DOF but the model 'Two-link planar arm' has 2", million_dof_clip},
  };
}

}  // namespace

const std::vector<BadInput>& bad_inputs() {
  static const std::vector<BadInput> cases = make_cases();
  return cases;
}

void PrintTo(const BadInput& input, std::ostream* out) {
  *out << input.name;
}

bool matches(const BadInput& input, const std::string& path, const std::string& error) {
  const std::string expected = path + ":" + input.message;
  if (!expected.empty() && expected.back() == '*')
    return error.compare(0, expected.size() - 1, expected, 0, expected.size() - 1) == 0 &&
           error.find('\n') == std::string::npos;
  return error == expected;
}

}  // namespace marionette::test
