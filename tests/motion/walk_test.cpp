#include "marionette/motion/walk.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_models.hpp"

namespace marionette {
namespace {

// A foot in stance may not slide more than this (metres; the bar).
constexpr double kStanceSlip = 1e-3;
constexpr double kFrame = 1.0 / 60.0;  // seconds per update, as in the window

struct Walk {
  explicit Walk(const char* file)
      : model(test::load_bundled(file)), pose(model.skeleton), solver(model.skeleton) {
    solver.settings().damping = model.damping;
  }
  Model model;
  Pose pose;
  DlsSolver solver;
};

// Walks straight for 3 body lengths; checks the distance, the line, the feet and the balance.
void walk_three_lengths(const char* file, bool expect_balance) {
  Walk w(file);
  const Skeleton& s = w.model.skeleton;
  Result<WalkController> made = WalkController::create(s, w.solver, w.pose);
  ASSERT_TRUE(made.ok()) << made.error();
  WalkController& walk = *made;
  const Vec3 start = w.pose.world_from_body[0].translation;
  const double goal = 3.0 * s.characteristic_length();
  int frames = 0, com_outside = 0, swings = 0;
  std::vector<char> was_stance(walk.legs().size(), 1);
  while (walk.distance() < goal && frames < 100000) {
    walk.update(kFrame);
    ++frames;
    for (std::size_t l = 0; l < walk.legs().size(); ++l) {
      if (was_stance[l] && !walk.in_stance(static_cast<int>(l))) ++swings;
      was_stance[l] = walk.in_stance(static_cast<int>(l));
    }
    const Vec3 com = center_of_mass(s, w.pose);
    if (walk.support().size() >= 3 && !inside_polygon(walk.support(), {com.x, com.y}, 0.0))
      ++com_outside;
    for (double q : w.pose.q) ASSERT_TRUE(std::isfinite(q));
  }
  const Vec3 end = w.pose.world_from_body[0].translation;
  // three body lengths, straight ahead (-y), without drifting sideways
  EXPECT_GE(start.y - end.y, goal * 0.95);
  EXPECT_LE(std::abs(end.x - start.x), 0.05 * s.characteristic_length());
  // every leg stepped, and no foot slid while it stood
  EXPECT_GE(swings, 2 * static_cast<int>(walk.legs().size()));
  EXPECT_LE(walk.max_stance_error(), kStanceSlip);
  if (expect_balance) {
    EXPECT_EQ(com_outside, 0) << "frames with the COM outside the stance soles";
  }
  // the body stayed up (did not collapse onto the floor)
  EXPECT_GT(end.z, 0.8 * start.z);
}

TEST(Walk, HumanoidWalksThreeBodyLengthsWithoutSlidingAndBalanced) {
  walk_three_lengths("humanoid.model", true);
}

TEST(Walk, BugWalksThreeBodyLengthsWithoutSliding) {
  walk_three_lengths("bug.model", false);
}

TEST(Walk, FindsTheBugsSixLegsAsTwoTripods) {
  const Model m = test::load_bundled("bug.model");
  const std::vector<WalkLeg> legs = find_legs(m.skeleton);
  ASSERT_EQ(legs.size(), 6u);
  // each tripod: one leg on one side's middle, the front and hind legs on the other side
  int left[2] = {0, 0};
  for (const WalkLeg& l : legs) {
    const std::string& name = m.skeleton.link(l.link).name;
    EXPECT_NE(name.find("tibia"), std::string::npos);
    if (name.rfind("left", 0) == 0) ++left[l.group];
  }
  EXPECT_TRUE((left[0] == 1 && left[1] == 2) || (left[0] == 2 && left[1] == 1));
}

TEST(Walk, FindsTheHumanoidsFeetAsTwoAlternatingFlatLegs) {
  const Model m = test::load_bundled("humanoid.model");
  const std::vector<WalkLeg> legs = find_legs(m.skeleton);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_NE(legs[0].group, legs[1].group);
  for (const WalkLeg& l : legs) {
    EXPECT_TRUE(l.flat);
    EXPECT_EQ(l.sole.size(), 4u);
    EXPECT_NE(m.skeleton.link(l.link).name.find("foot"), std::string::npos);
  }
}

TEST(Walk, SteeringTurnsTheHeading) {
  Walk w("humanoid.model");
  const Skeleton& s = w.model.skeleton;
  WalkSettings settings;
  settings.turn_rate = 0.3;  // rad/s to the left
  Result<WalkController> made = WalkController::create(s, w.solver, w.pose, settings);
  ASSERT_TRUE(made.ok()) << made.error();
  for (int i = 0; i < 600; ++i) made->update(kFrame);  // 10 s: about 3 rad of turning
  // facing direction of the pelvis: its rest forward (-y) turned by the heading
  const Vec3 facing = w.pose.world_from_body[0].rotation * Vec3(0, -1, 0);
  const double turned = std::atan2(facing.x, -facing.y);  // counter-clockwise from -y
  EXPECT_NEAR(std::remainder(turned - 3.0, 2 * kPi), 0.0, 0.2);
  EXPECT_LE(made->max_stance_error(), kStanceSlip);
}

TEST(Walk, NeedsAFreeRootAndLegs) {
  const Model arm = test::load_bundled("arm2.model");
  Pose pose(arm.skeleton);
  DlsSolver solver(arm.skeleton);
  const Result<WalkController> r = WalkController::create(arm.skeleton, solver, pose);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "walking needs a free root joint (the body must travel); 'base' is fixed");
}

// The angle between a link's body z axis and the world's vertical, degrees.
double tilt_degrees(const Pose& pose, int link) {
  const Vec3 z = pose.world_from_body[link].rotation * Vec3(0, 0, 1);
  return std::acos(std::clamp(z.z, -1.0, 1.0)) * 180.0 / kPi;
}

TEST(Walk, HumanoidWalksTenSecondsUprightWithItsHeadLevel) {
  // the issue: the walking humanoid threw its head back and leaned its trunk hard to one side;
  // over a 10 s walk (turning for the second half) its trunk stays within 10 degrees of upright
  // and its head within 10 degrees of level
  constexpr double kUpright = 10.0;  // degrees
  Walk w("humanoid.model");
  const Skeleton& s = w.model.skeleton;
  Result<WalkController> made = WalkController::create(s, w.solver, w.pose);
  ASSERT_TRUE(made.ok()) << made.error();
  WalkController& walk = *made;
  ASSERT_EQ(walk.head(), s.find_link("head"));
  double trunk = 0.0, head = 0.0;
  for (int frame = 0; frame < 600; ++frame) {
    if (frame == 300) walk.settings().turn_rate = 0.5;
    walk.update(kFrame);
    for (const char* link : {"abdomen", "chest"})
      trunk = std::max(trunk, tilt_degrees(w.pose, s.find_link(link)));
    head = std::max(head, tilt_degrees(w.pose, walk.head()));
  }
  EXPECT_GT(walk.distance(), 2.0);
  EXPECT_LE(trunk, kUpright);
  EXPECT_LE(head, kUpright);
  EXPECT_LE(walk.max_stance_error(), kStanceSlip);
}

TEST(Walk, KeptPinsRideAlongWithTheBody) {
  // a held pin on the raised left hand stays where it is relative to the body; one on a foot is
  // the walker's to drive and is dropped
  Walk w("humanoid.model");
  const Skeleton& s = w.model.skeleton;
  const int hand = s.find_link("left_hand"), foot = s.find_link("left_foot");
  const Vec3 raised = point_world(w.pose, hand, {0, 0, -0.1}) + Vec3(0.1, -0.2, 0.3);
  const std::vector<Pin> keep = {
      {hand, {0, 0, -0.1}, raised, 1.0, true},
      {foot, Vec3(0.0), point_world(w.pose, foot, Vec3(0.0)), 1.0, true}};
  Result<WalkController> made = WalkController::create(s, w.solver, w.pose, {}, keep);
  ASSERT_TRUE(made.ok()) << made.error();
  WalkController& walk = *made;
  EXPECT_EQ(walk.kept_pins(), 1);
  const Vec3 offset = raised - w.pose.world_from_body[0].translation;
  double worst = 0.0, drift = 0.0;
  for (int frame = 0; frame < 300; ++frame) {
    walk.update(kFrame);
    if (frame < 60) continue;  // the arm first goes up
    const Pin& riding = w.solver.constraints().pins.back();
    const Vec3 at = point_world(w.pose, hand, {0, 0, -0.1});
    worst = std::max(worst, norm(at - riding.target));
    drift = std::max(drift, norm(at - w.pose.world_from_body[0].translation - offset));
  }
  EXPECT_GT(walk.distance(), 1.0);
  // the hand follows its riding target (the body path's frame); the pelvis sways and lags that
  // path, so relative to the pelvis the hand moves more (measured: up to 0.16 m). Measured:
  // 12.7 mm behind its target at worst
  EXPECT_LE(worst, 0.02);
  RecordProperty("hand_from_pelvis_drift_m", std::to_string(drift));
}

}  // namespace
}  // namespace marionette
