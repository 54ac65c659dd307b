// The bundled characters (models/): each loads, plays its animation within its limits and above
// the floor, solves a pin on every end link, and is built the way its description says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "marionette/formats/model_file.hpp"
#include "marionette/kinematics/dls.hpp"
#include "marionette/kinematics/pose.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// Reachable targets are met to this, metres.
constexpr double kReachTolerance = 1e-6;
// Reach trials per end link: targets from random poses within half the joint ranges.
constexpr int kReachTrials = 4;
// Restarts allowed after a stalled solve, and the fraction of solves that must converge from rest.
constexpr int kRestarts = 3;
constexpr double kFromRestFraction = 0.75;
// Animation samples: this many over this long (seconds; longer than every model's periods).
constexpr int kAnimationSamples = 97;
constexpr double kAnimationSeconds = 9.6;
// The animation must move some DOF by at least this much (radians or metres) to show anything.
constexpr double kVisibleMotion = 0.1;
// Geometry may dip this far below the floor (metres): rounding, not a foot through the floor.
constexpr double kFloorTolerance = 1e-3;
// A foot this close to the floor (metres) stands on it.
constexpr double kOnTheFloor = 1e-3;

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

bool all_finite(const std::vector<double>& q) {
  return std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); });
}

// Lowest and highest world z of a shape in a pose (exact for every primitive).
void shape_z_range(const Pose& pose, int link, const Shape& s, double& lo, double& hi) {
  const Rigid world = pose.world_from_body[link] * s.body_from_shape;
  const Vec3& h = s.half_size;
  double extent = 0.0;
  // row z of the rotation: how much each shape axis points up
  const Vec3 up(world.rotation[0][2], world.rotation[1][2], world.rotation[2][2]);
  switch (s.type) {
    case ShapeType::kBox:
      extent = std::abs(up.x) * h.x + std::abs(up.y) * h.y + std::abs(up.z) * h.z;
      break;
    case ShapeType::kSphere:
      extent = h.x;
      break;
    case ShapeType::kEllipsoid:
      extent =
          std::sqrt(up.x * up.x * h.x * h.x + up.y * up.y * h.y * h.y + up.z * up.z * h.z * h.z);
      break;
    case ShapeType::kCylinder:
      extent = std::abs(up.z) * h.z + h.x * std::sqrt(std::max(0.0, 1.0 - up.z * up.z));
      break;
    case ShapeType::kCapsule:
      extent = std::abs(up.z) * h.z + h.x;
      break;
  }
  lo = world.translation.z - extent;
  hi = world.translation.z + extent;
}

void model_z_range(const Skeleton& s, const Pose& pose, double& lo, double& hi) {
  lo = 1e300, hi = -1e300;
  for (int i = 0; i < s.link_count(); ++i)
    for (const Shape& sh : s.link(i).shapes) {
      double a, b;
      shape_z_range(pose, i, sh, a, b);
      lo = std::min(lo, a);
      hi = std::max(hi, b);
    }
}

double link_lowest_z(const Skeleton& s, const Pose& pose, int link) {
  double lo = 1e300;
  for (const Shape& sh : s.link(link).shapes) {
    double a, b;
    shape_z_range(pose, link, sh, a, b);
    lo = std::min(lo, a);
  }
  return lo;
}

// The point of a link farthest from its joint among its shapes' centres and segment ends: the tip
// a user would grab.
Vec3 link_tip(const Skeleton& s, int link) {
  Vec3 tip(0.0);
  for (const Shape& sh : s.link(link).shapes)
    for (const Vec3& p : {sh.body_from_shape.translation, sh.from, sh.to})
      if (norm(p) > norm(tip)) tip = p;
  return tip;
}

// Links that end a chain: no children, and some geometry to grab.
std::vector<int> end_links(const Skeleton& s) {
  std::vector<int> out;
  for (int i = 0; i < s.link_count(); ++i)
    if (s.children(i).empty() && !s.link(i).shapes.empty()) out.push_back(i);
  return out;
}

// key -> file from models/bundled.list
std::map<int, std::string> bundled_list() {
  std::ifstream in(test::models_dir() + "/bundled.list");
  std::map<int, std::string> keys;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    int key = 0;
    std::string file;
    if (words >> key >> file) keys[key] = file;
  }
  return keys;
}

TEST(Models, BundledListNamesEightCharactersThatLoad) {
  const auto keys = bundled_list();
  const std::vector<std::string> expected = {"arm2.model",      "chain10.model",  "hand.model",
                                             "bug.model",       "humanoid.model", "panda_like.urdf",
                                             "telescope.model", "meshed_arm.urdf"};
  // exactly these keys: one more or one fewer in the list fails too
  EXPECT_EQ(keys.size(), expected.size());
  for (int key = 1; key <= static_cast<int>(expected.size()); ++key) {
    ASSERT_TRUE(keys.count(key)) << "key " << key;
    EXPECT_EQ(keys.at(key), expected[key - 1]);
    const Result<Model> m = load_model(test::models_dir() + "/" + keys.at(key));
    EXPECT_TRUE(m) << m.error();
  }
}

TEST(Models, AnimationsMoveWithinLimitsAndAboveTheFloor) {
  for (const std::string& path : test::bundled_model_paths()) {
    SCOPED_TRACE(path);
    const Model m = test::load_bundled(file_name(path));
    const Skeleton& s = m.skeleton;
    EXPECT_FALSE(m.animation.empty());
    Pose pose(s);
    std::vector<double> q0;
    sample_animation(m, 0.0, q0);
    double moved = 0.0;
    for (int i = 0; i < kAnimationSamples; ++i) {
      const double t = kAnimationSeconds * i / (kAnimationSamples - 1);
      sample_animation(m, t, pose.q);
      ASSERT_TRUE(all_finite(pose.q)) << "t " << t;
      for (int k = 0; k < s.dof_count(); ++k) {
        ASSERT_GE(pose.q[k], s.lower(k)) << s.dof_name(k) << " t " << t;
        ASSERT_LE(pose.q[k], s.upper(k)) << s.dof_name(k) << " t " << t;
        moved = std::max(moved, std::abs(pose.q[k] - q0[k]));
      }
      forward_kinematics(s, pose);
      for (const Rigid& w : pose.world_from_body) ASSERT_TRUE(is_finite(w.translation));
      double lo, hi;
      model_z_range(s, pose, lo, hi);
      EXPECT_GE(lo, -kFloorTolerance) << "below the floor at t " << t;
    }
    EXPECT_GE(moved, kVisibleMotion);
  }
}

// The reach test: a pin on each end link, moved to where a random pose puts it, is met by
// the DLS solver with the model's own damping. DLS is local: from the rest pose it can stall where
// a joint rests on its limit (the Panda's elbow and wrist do), so a stalled solve restarts from a
// random pose within the joint ranges, as a user would pull the character elsewhere and retry.
TEST(Models, EveryEndLinkReachesReachableTargets) {
  unsigned seed = 40;
  for (const std::string& path : test::bundled_model_paths()) {
    SCOPED_TRACE(path);
    const Model m = test::load_bundled(file_name(path));
    const Skeleton& s = m.skeleton;
    std::mt19937 rng(seed++);
    const std::vector<int> ends = end_links(s);
    ASSERT_FALSE(ends.empty());
    int from_rest = 0, solves = 0;
    for (const int link : ends) {
      const Vec3 tip = link_tip(s, link);
      for (int trial = 0; trial < kReachTrials; ++trial) {
        Pose goal(s);
        goal.q = test::random_q(s, rng, 1.5, 0.5);
        forward_kinematics(s, goal);
        DlsSolver solver(s);
        solver.settings().damping = m.damping;
        solver.settings().tolerance = kReachTolerance;
        solver.constraints().pins.push_back({link, tip, point_world(goal, link, tip)});
        Pose pose(s);
        SolveResult r = solver.solve(pose);
        from_rest += r.converged ? 1 : 0;
        ++solves;
        for (int restart = 0; restart < kRestarts && !r.converged; ++restart) {
          pose.q = test::random_q(s, rng, 1.5, 0.8);
          forward_kinematics(s, pose);
          r = solver.solve(pose);
        }
        EXPECT_TRUE(r.converged) << s.link(link).name << " trial " << trial << " residual "
                                 << r.residual << " after " << r.iterations << " iterations";
        EXPECT_TRUE(all_finite(pose.q));
      }
    }
    // most targets need no restart
    EXPECT_GE(from_rest, kFromRestFraction * solves) << from_rest << " of " << solves;
  }
}

TEST(Models, HandHasTwentyDofAndFingersThatDoNotBendBackwards) {
  const Model m = test::load_bundled("hand.model");
  const Skeleton& s = m.skeleton;
  EXPECT_EQ(s.dof_count(), 20);
  for (const char* finger : {"index", "middle", "ring", "little"}) {
    SCOPED_TRACE(finger);
    const std::string f(finger);
    const char* const parts[] = {"_spread", "_base", "_middle", "_tip"};
    int joints[4];
    for (int i = 0; i < 4; ++i) {
      joints[i] = s.find_joint(f + parts[i]);
      ASSERT_GE(joints[i], 0);
      EXPECT_EQ(s.joint_type(joints[i]), JointType::kRevolute);
    }
    const int tip_link = joints[3];
    const Vec3 tip = link_tip(s, tip_link);
    // at the lower limits of its three flexion joints the finger is straight: its joints and tip
    // lie on one line, so it cannot bend any further back
    Pose pose(s);
    for (int i = 1; i < 4; ++i) pose.q[s.dof_offset(joints[i])] = s.lower(s.dof_offset(joints[i]));
    forward_kinematics(s, pose);
    const Vec3 a = pose.world_from_body[joints[1]].translation;
    const Vec3 b = pose.world_from_body[joints[2]].translation;
    const Vec3 c = pose.world_from_body[joints[3]].translation;
    const Vec3 d = point_world(pose, tip_link, tip);
    const Vec3 along = glm::normalize(d - a);
    for (const Vec3& p : {b, c}) EXPECT_LT(norm(cross(p - a, along)), 1e-4);
    EXPECT_LT(s.lower(s.dof_offset(joints[1])), 0.0);  // the rest pose is relaxed, a little bent
    // curling to the upper limits makes a fist: the tip comes round in front of the palm (-y),
    // below the knuckle
    Pose curled(s);
    for (int i = 1; i < 4; ++i)
      curled.q[s.dof_offset(joints[i])] = s.upper(s.dof_offset(joints[i]));
    forward_kinematics(s, curled);
    const Vec3 curled_tip = point_world(curled, tip_link, tip);
    EXPECT_LT(curled_tip.y, a.y - 0.005);
    EXPECT_LT(curled_tip.z, a.z - 0.01);
  }
  for (const char* joint : {"thumb_base", "thumb_middle", "thumb_tip"})
    EXPECT_GE(s.find_joint(joint), 0) << joint;
  EXPECT_EQ(end_links(s).size(), 5u);            // five fingertips
  EXPECT_LT(m.damping, Model::kDefaultDamping);  // a small character: less damping
}

TEST(Models, FingerWaveCurlsTheFingersInTurn) {
  // when the index finger is most curled the little finger is not, and the other way round
  const Model m = test::load_bundled("hand.model");
  const Skeleton& s = m.skeleton;
  const int index = s.dof_offset(s.find_joint("index_middle"));
  const int little = s.dof_offset(s.find_joint("little_middle"));
  std::vector<double> q;
  double best_index = -1, little_then = 0;
  for (int i = 0; i < kAnimationSamples; ++i) {
    sample_animation(m, kAnimationSeconds * i / (kAnimationSamples - 1), q);
    if (q[index] > best_index) best_index = q[index], little_then = q[little];
  }
  EXPECT_GT(best_index, 1.2);
  EXPECT_LT(little_then, 0.5 * best_index);
}

TEST(Models, BugStandsOnSixLegsAndKeepsATripodDown) {
  const Model m = test::load_bundled("bug.model");
  const Skeleton& s = m.skeleton;
  EXPECT_EQ(s.joint_type(0), JointType::kFree);  // the body, so the bug can walk
  EXPECT_EQ(s.dof_count(), 6 + 6 * 3);
  std::vector<int> feet;
  for (const char* side : {"left", "right"})
    for (const char* leg : {"front", "middle", "hind"}) {
      const std::string name = std::string(side) + "_" + leg;
      for (const char* part : {"_swing", "_lift", "_knee"})
        ASSERT_GE(s.find_joint(name + part), 0) << name << part;
      feet.push_back(s.find_link(name + "_tibia"));
    }
  // at rest every foot is on the floor and the body is off it
  const Pose rest(s);
  for (const int foot : feet) EXPECT_NEAR(link_lowest_z(s, rest, foot), 0.0, kOnTheFloor);
  EXPECT_GT(link_lowest_z(s, rest, 0), 0.03);
  // the gait: at every moment at least three feet stand; at some moment three are in the air
  Pose pose(s);
  int fewest_down = 6;
  for (int i = 0; i < kAnimationSamples; ++i) {
    sample_animation(m, kAnimationSeconds * i / (kAnimationSamples - 1), pose.q);
    forward_kinematics(s, pose);
    int down = 0;
    for (const int foot : feet) down += link_lowest_z(s, pose, foot) < kOnTheFloor ? 1 : 0;
    EXPECT_GE(down, 3);
    fewest_down = std::min(fewest_down, down);
  }
  EXPECT_EQ(fewest_down, 3);
}

TEST(Models, HumanoidStandsOnTheFloorAndIsBuiltToWalk) {
  const Model m = test::load_bundled("humanoid.model");
  const Skeleton& s = m.skeleton;
  EXPECT_EQ(s.joint_type(0), JointType::kFree);  // the pelvis, so it can walk and balance
  for (const char* j :
       {"spine", "chest", "neck", "left_shoulder", "right_shoulder", "left_hip", "right_hip"}) {
    ASSERT_GE(s.find_joint(j), 0) << j;
    EXPECT_EQ(s.joint_type(s.find_joint(j)), JointType::kSpherical) << j;
  }
  // elbows and knees bend one way only
  for (const char* j : {"left_elbow", "right_elbow", "left_knee", "right_knee"}) {
    const int k = s.dof_offset(s.find_joint(j));
    EXPECT_EQ(s.lower(k), 0.0) << j;
    EXPECT_GT(s.upper(k), 2.0) << j;
  }
  for (const char* j : {"head", "left_wrist", "right_wrist", "left_ankle", "right_ankle"})
    EXPECT_EQ(s.joint_type(s.find_joint(j)), JointType::kRevolute) << j;
  // the spine is heavier than the arms for IK
  EXPECT_GT(s.weight(s.dof_offset(s.find_joint("spine"))),
            s.weight(s.dof_offset(s.find_joint("right_shoulder"))));
  // about 1.75 m tall, feet flat on the floor, balanced over them
  const Pose rest(s);
  double lo, hi;
  model_z_range(s, rest, lo, hi);
  EXPECT_NEAR(lo, 0.0, kOnTheFloor);
  EXPECT_NEAR(hi, 1.75, 0.02);
  for (const char* foot : {"left_foot", "right_foot"})
    EXPECT_NEAR(link_lowest_z(s, rest, s.find_link(foot)), 0.0, kOnTheFloor) << foot;
  const Vec3 com = center_of_mass(s, rest);
  EXPECT_LT(std::abs(com.x), 0.05);
  EXPECT_GT(com.y, -0.19);  // the toes
  EXPECT_LT(com.y, 0.06);   // the heels
  EXPECT_GT(com.z, 0.85);
  EXPECT_LT(com.z, 1.1);
}

TEST(Models, HumanoidWavesAboveItsHead) {
  const Model m = test::load_bundled("humanoid.model");
  const Skeleton& s = m.skeleton;
  const int hand = s.find_link("right_hand"), head = s.find_link("head");
  Pose pose(s);
  double lowest_hand = 1e9, lowest_foot = 1e9, highest_foot = -1e9;
  for (int i = 0; i < kAnimationSamples; ++i) {
    sample_animation(m, kAnimationSeconds * i / (kAnimationSamples - 1), pose.q);
    forward_kinematics(s, pose);
    lowest_hand = std::min(lowest_hand, point_world(pose, hand, link_tip(s, hand)).z);
    for (const char* foot : {"left_foot", "right_foot"}) {
      const double z = link_lowest_z(s, pose, s.find_link(foot));
      lowest_foot = std::min(lowest_foot, z);
      highest_foot = std::max(highest_foot, z);
    }
  }
  // the waving hand stays up by the head the whole time; the feet stay planted
  EXPECT_GT(lowest_hand, pose.world_from_body[head].translation.z);
  EXPECT_NEAR(lowest_foot, 0.0, kOnTheFloor);
  EXPECT_NEAR(highest_foot, 0.0, kOnTheFloor);
}

TEST(Models, RobotArmsHaveSixAndSevenLimitedJoints) {
  for (const auto& [file, dof] :
       std::vector<std::pair<std::string, int>>{{"ur5_like.urdf", 6}, {"panda_like.urdf", 7}}) {
    SCOPED_TRACE(file);
    const Model m = test::load_bundled(file);
    const Skeleton& s = m.skeleton;
    EXPECT_EQ(s.dof_count(), dof);
    for (int k = 0; k < dof; ++k) {
      EXPECT_EQ(s.joint_type(s.dof_joint(k)), JointType::kRevolute);
      EXPECT_TRUE(std::isfinite(s.lower(k)) && std::isfinite(s.upper(k))) << s.dof_name(k);
    }
    EXPECT_TRUE(m.notes.empty());  // primitives only, no meshes
    // the arm stands on the floor
    const Pose rest(s);
    double lo, hi;
    model_z_range(s, rest, lo, hi);
    EXPECT_NEAR(lo, 0.0, kOnTheFloor);
  }
}

}  // namespace
}  // namespace marionette
