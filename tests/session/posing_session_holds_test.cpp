// The posing session's held and pulled pins, feet and grounding (issue 18): the dragged pin is
// pulled and the others held; drags of a planar mechanism land under the cursor and within 1 mm
// of the target; standing characters enter inverse mode with their feet planted and stay on the
// ground when a hand is posed; G keeps and restores the user's pins; B keeps the COM in the feet.
#include <gtest/gtest.h>

#include <cmath>

#include "marionette/session/grounding.hpp"
#include "marionette/session/posing_session.hpp"
#include "marionette/view/picking.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{800, 600};
constexpr double kFrame = 1.0 / 60.0;  // seconds, as the window's frames

double distance_to_ray(const Ray& r, const Vec3& p) {
  const Vec3 v = p - r.origin;
  return norm(v - dot(v, r.direction) * r.direction);
}

void frames(PosingSession& s, int n) {
  for (int i = 0; i < n; ++i) s.update(kFrame);
}

// The angle between a link's body z axis and the world's vertical, degrees.
double tilt_degrees(const Pose& pose, int link) {
  const Vec3 z = pose.world_from_body[link].rotation * Vec3(0, 0, 1);
  return std::acos(std::clamp(z.z, -1.0, 1.0)) * 180.0 / kPi;
}

TEST(PosingSessionHolds, Chain10DraggedFromTheDefaultCameraLandsUnderTheCursor) {
  // the issue: from the default camera (pitched 12 degrees) the drag plane faced the camera, the
  // target left the chain's plane of motion and the pin stayed 160-260 mm off for good. The chain
  // is planar: its drag plane is its plane of motion through the grabbed point.
  PosingSession s(test::load_bundled("chain10.model"), kViewport);
  s.set_mode(PoseMode::kInverse);
  const int tip = s.skeleton().find_link("link10");
  const Vec3 grab = point_world(s.pose(), tip, {0, -0.0215, 0.15});
  const Vec2 press = world_to_pixel(s.camera(), kViewport, grab).pixel;
  // a reachable point in the plane of motion, 0.6 m out to the side and 0.4 m down
  const Vec3 goal = grab + Vec3(0.6, 0, -0.4);
  const Vec2 release = world_to_pixel(s.camera(), kViewport, goal).pixel;
  s.mouse_down(MouseButton::kLeft, press, false);
  for (int i = 1; i <= 10; ++i) {
    s.mouse_move(press + (release - press) * (i / 10.0));
    frames(s, 3);
  }
  s.mouse_up(MouseButton::kLeft, release);
  frames(s, 120);
  ASSERT_EQ(s.pins().size(), 1u);
  const Pin& pin = s.pins()[0];
  // the target is under the cursor, in the plane of motion, and the tip reached it
  EXPECT_LT(distance_to_ray(pixel_ray(s.camera(), kViewport, release), pin.target), 1e-9);
  EXPECT_NEAR(pin.target.y, grab.y, 1e-9);
  EXPECT_LE(norm(pin.target - goal), 1e-6);
  EXPECT_LE(norm(s.reached(0) - pin.target), 1e-3);
  EXPECT_TRUE(pin.held) << "released and settled: held again";
  EXPECT_EQ(s.pin_miss(0), PinMiss::kNone);
}

TEST(PosingSessionHolds, TheDraggedPinIsPulledTheOthersHeld) {
  // chain10: a pin in the middle, then the tip dragged far beyond reach. The middle pin does not
  // move (before: 0.31 m); the dragged pin stays pulled once released out of reach, and says why
  PosingSession s(test::load_bundled("chain10.model"), kViewport);
  s.set_mode(PoseMode::kInverse);
  // Without the window's default rest pull: with it the held pin drifts ~2e-7 m and the tip's
  // miss is labelled "moving" instead of "held by another pin" (a known defect: see
  // TheRestPullKeepsTheHeldPinWithinAMicron below)
  s.set_rest_pull(false);
  const Skeleton& k = s.skeleton();
  const int mid = k.find_link("link5"), tip = k.find_link("link10");
  // a held pin on the middle, as a click makes one
  const Vec3 mid_point = point_world(s.pose(), mid, {0, -0.02, 0.1});
  const Vec2 mid_pixel = world_to_pixel(s.camera(), kViewport, mid_point).pixel;
  s.mouse_down(MouseButton::kLeft, mid_pixel, false);
  s.mouse_up(MouseButton::kLeft, mid_pixel);
  ASSERT_EQ(s.pins().size(), 1u);
  EXPECT_TRUE(s.pins()[0].held);
  const Vec3 held_at = s.pins()[0].target;
  // drag the tip 3 m out
  const Vec3 grab = point_world(s.pose(), tip, {0, -0.0215, 0.15});
  const Vec2 press = world_to_pixel(s.camera(), kViewport, grab).pixel;
  const Vec2 release = world_to_pixel(s.camera(), kViewport, grab + Vec3(3.0, 0, -0.5)).pixel;
  s.mouse_down(MouseButton::kLeft, press, false);
  double worst = 0.0;
  for (int i = 1; i <= 30; ++i) {
    s.mouse_move(press + (release - press) * (i / 30.0));
    frames(s, 2);
    EXPECT_FALSE(s.pins()[1].held) << "the dragged pin is pulled";
    worst = std::max(worst, norm(s.reached(0) - held_at));
  }
  s.mouse_up(MouseButton::kLeft, release);
  frames(s, 240);
  worst = std::max(worst, norm(s.reached(0) - held_at));
  EXPECT_LE(worst, DlsSolver::kHeldSlack);
  EXPECT_LE(norm(s.reached(0) - held_at), 1e-9);
  EXPECT_FALSE(s.pins()[1].held) << "out of reach: it stays pulled, moving no held pin";
  EXPECT_EQ(s.pin_miss(1), PinMiss::kHeldBack);
  EXPECT_EQ(s.pin_miss(0), PinMiss::kNone);
  // T makes the middle pin pulled: the tip now takes the whole chain out toward its target
  EXPECT_TRUE(s.toggle_pin_kind(0));
  EXPECT_FALSE(s.pins()[0].held);
  frames(s, 600);  // straightening toward a target out of reach is slow (near a singularity)
  // no longer held back; the chain straightens toward the target only slowly (near a
  // singularity), so after 10 s it may still say "moving" rather than "out of reach"
  EXPECT_NE(s.pin_miss(1), PinMiss::kHeldBack);
  EXPECT_NE(s.pin_miss(1), PinMiss::kNone);
  EXPECT_TRUE(s.undo());  // the toggle is an edit
  EXPECT_TRUE(s.pins()[0].held);
}

TEST(PosingSessionHolds, TheRestPullKeepsTheHeldPinWithinAMicron) {
  // with the rest pull on (a free-root character's default): chain10's held middle pin while the
  // tip is pulled 3 m
  // past reach; the null-space pull's second-order drift keeps it 0.05-0.2 micrometres off
  // (measured)
  PosingSession s(test::load_bundled("chain10.model"), kViewport);
  s.set_mode(PoseMode::kInverse);
  EXPECT_FALSE(s.rest_pull()) << "off by default for a fixed base";
  s.set_rest_pull(true);
  const Skeleton& k = s.skeleton();
  const int mid = k.find_link("link5"), tip = k.find_link("link10");
  const Vec3 mid_point = point_world(s.pose(), mid, {0, -0.02, 0.1});
  ASSERT_TRUE(s.add_pin({mid, {0, -0.02, 0.1}, mid_point, 1.0, true}));
  const Vec3 tip_point = point_world(s.pose(), tip, {0, -0.0215, 0.15});
  ASSERT_TRUE(s.add_pin({tip, {0, -0.0215, 0.15}, tip_point}));
  double worst = 0.0;
  for (int i = 1; i <= 60; ++i) {
    s.set_pin_target(1, tip_point + Vec3(3.0, 0, -0.5) * (i / 60.0));
    frames(s, 2);
    worst = std::max(worst, norm(s.reached(0) - mid_point));
  }
  frames(s, 240);
  EXPECT_LE(worst, DlsSolver::kHeldSlack);
  EXPECT_LE(norm(s.reached(0) - mid_point), 1e-6);
}

TEST(PosingSessionHolds, StandingCharactersEnterIkWithTheirFeetPlanted) {
  for (const auto& [file, feet] : {std::pair{"humanoid.model", 4}, {"bug.model", 6}}) {
    PosingSession s(test::load_bundled(file), kViewport);
    EXPECT_TRUE(s.standing()) << file;
    s.toggle_mode();  // Space
    ASSERT_EQ(static_cast<int>(s.pins().size()), feet) << file;
    // the animation may have a foot up when IK starts: it is planted below, and steps down
    for (std::size_t i = 0; i < s.pins().size(); ++i) {
      EXPECT_TRUE(s.pins()[i].held) << file;
      EXPECT_EQ(s.pins()[i].target.z, 0.0) << file << ": on the floor";
      EXPECT_LE(norm(s.reached(static_cast<int>(i)) - s.pins()[i].target), 0.1) << file;
    }
    frames(s, 60);
    for (std::size_t i = 0; i < s.pins().size(); ++i)
      EXPECT_LE(norm(s.reached(static_cast<int>(i)) - s.pins()[i].target), 1e-3) << file;
    s.clear_pins();  // C clears them with the rest
    EXPECT_TRUE(s.pins().empty());
    EXPECT_TRUE(s.plant_feet());  // F plants them again
    EXPECT_EQ(static_cast<int>(s.pins().size()), feet);
    EXPECT_TRUE(s.plant_feet());  // once only
    EXPECT_EQ(static_cast<int>(s.pins().size()), feet);
    EXPECT_TRUE(s.undo());
  }
  // characters that do not stand get no feet
  PosingSession chain(test::load_bundled("chain10.model"), kViewport);
  EXPECT_FALSE(chain.standing());
  chain.toggle_mode();
  EXPECT_TRUE(chain.pins().empty());
  EXPECT_FALSE(chain.plant_feet());
  EXPECT_NE(chain.status().find("does not stand"), std::string::npos);
}

// The humanoid in inverse mode at rest, its hand's palm and the points that must stay put.
struct Humanoid {
  PosingSession s{test::load_bundled("humanoid.model"), kViewport};
  int hand = 0, left_foot = 0, right_foot = 0, chest = 0;
  Vec3 palm{0, 0, -0.1};
  Humanoid() {
    s.set_mode(PoseMode::kInverse);
    const Skeleton& k = s.skeleton();
    hand = k.find_link("left_hand");
    left_foot = k.find_link("left_foot");
    right_foot = k.find_link("right_foot");
    chest = k.find_link("chest");
  }
  Vec3 at(int link, const Vec3& p = Vec3(0.0)) const { return point_world(s.pose(), link, p); }
};

TEST(PosingSessionHolds, HumanoidLiftsAHandWithoutFloating) {
  // only the hand pinned (the feet cleared), lifted 0.3 m within reach: the issue measured the
  // pelvis moving 0.24 m and the feet 0.25 m; now at most 2 cm and 1 cm (item 2)
  Humanoid h;
  h.s.clear_pins();
  const Vec3 pelvis0 = h.at(0);
  const Vec3 sole(0, -0.07, -0.075);
  const Vec3 left0 = h.at(h.left_foot, sole), right0 = h.at(h.right_foot, sole);
  const Vec3 start = h.at(h.hand, h.palm);
  Pin pin{h.hand, h.palm, start};  // a pulled pin, lifted in steps as a drag would
  ASSERT_TRUE(h.s.add_pin(pin));
  for (int i = 1; i <= 30; ++i) {
    h.s.set_pin_target(0, start + Vec3(0, 0, 0.3 * i / 30.0));
    frames(h.s, 2);
  }
  frames(h.s, 300);
  EXPECT_LE(norm(h.s.reached(0) - h.s.pins()[0].target), 1e-3) << "the hand got there";
  EXPECT_LE(norm(h.at(0) - pelvis0), 0.02);
  EXPECT_LE(norm(h.at(h.left_foot, sole) - left0), 0.01);
  EXPECT_LE(norm(h.at(h.right_foot, sole) - right0), 0.01);
}

TEST(PosingSessionHolds, HumanoidRaisesAHandAboveTheShoulderStandingUpright) {
  // feet planted (held), the hand dragged up above the shoulder: the arm rises, the torso leans
  // at most 10 degrees (the issue measured 40 with the arm staying horizontal)
  Humanoid h;
  ASSERT_EQ(h.s.pins().size(), 4u);
  const Vec3 shoulder =
      h.s.pose().world_from_body[h.s.skeleton().find_link("left_upper_arm")].translation;
  const Vec3 start = h.at(h.hand, h.palm);
  const Vec3 goal = shoulder + Vec3(0.15, -0.05, 0.45);
  ASSERT_TRUE(h.s.add_pin({h.hand, h.palm, start}));
  for (int i = 1; i <= 60; ++i) {
    h.s.set_pin_target(4, start + (goal - start) * (i / 60.0));
    frames(h.s, 2);
  }
  frames(h.s, 300);
  EXPECT_GT(h.at(h.hand, h.palm).z, shoulder.z + 0.3) << "the hand is above the shoulder";
  EXPECT_LE(norm(h.s.reached(4) - goal), 1e-3);
  EXPECT_LE(tilt_degrees(h.s.pose(), h.s.skeleton().find_link("abdomen")), 10.0);
  EXPECT_LE(tilt_degrees(h.s.pose(), h.chest), 10.0);
  for (int i = 0; i < 4; ++i) EXPECT_LE(norm(h.s.reached(i) - h.s.pins()[i].target), 1e-9);
}

TEST(PosingSessionHolds, PinsRefuseNonFiniteTargets) {
  Humanoid h;
  const std::size_t n = h.s.pins().size();
  EXPECT_FALSE(h.s.add_pin({h.hand, h.palm, Vec3(NAN, 0, 1)}));
  EXPECT_FALSE(h.s.add_pin({h.hand, Vec3(INFINITY), Vec3(0, 0, 1)}));
  EXPECT_FALSE(h.s.add_pin({999, h.palm, Vec3(0, 0, 1)}));
  EXPECT_EQ(h.s.pins().size(), n);
  EXPECT_NE(h.s.status().find("refused"), std::string::npos);
  EXPECT_FALSE(h.s.set_pin_target(0, Vec3(0, NAN, 0)));
  EXPECT_FALSE(h.s.set_pin_target(0, Vec3(0, 0, -INFINITY)));
  EXPECT_EQ(h.s.pins()[0].target.z, 0.0);
}

TEST(PosingSessionHolds, BalanceTakesAComOutsideTheFeetToTheirMiddle) {
  // the feet planted, the head pulled far to the side: the COM leaves the feet. B (support, the
  // default) takes it to the middle of the feet, then keeps it inside while the head still pulls
  Humanoid h;
  const int head = h.s.skeleton().find_link("head");
  ASSERT_TRUE(h.s.add_pin({head, Vec3(0.0), h.at(head) + Vec3(0.9, 0, -0.4)}));
  frames(h.s, 120);
  const std::vector<Point2> feet = h.s.support();
  ASSERT_GE(feet.size(), 3u);
  Vec3 com = center_of_mass(h.s.skeleton(), h.s.pose());
  ASSERT_LT(depth_in_polygon(feet, {com.x, com.y}), 0.0) << "the COM is outside the feet";
  h.s.toggle_balance();  // B
  EXPECT_EQ(h.s.balance(), BalanceMode::kSupport);
  double outside = INFINITY;
  for (int i = 0; i < 240; ++i) {
    h.s.update(kFrame);
    com = center_of_mass(h.s.skeleton(), h.s.pose());
    if (i > 120) outside = std::min(outside, depth_in_polygon(feet, {com.x, com.y}));
  }
  EXPECT_GE(outside, 0.0) << "the COM stays inside the feet";
  // the feet hold (the rest pull's second-order drift keeps them a few micrometres off; without
  // it they are exact)
  for (int i = 0; i < 4; ++i) EXPECT_LE(norm(h.s.reached(i) - h.s.pins()[i].target), 1e-5);
  h.s.set_rest_pull(false);
  frames(h.s, 120);
  for (int i = 0; i < 4; ++i) EXPECT_LE(norm(h.s.reached(i) - h.s.pins()[i].target), 1e-6);
  // the fixed-floor-point mode stays as an option
  h.s.set_balance(BalanceMode::kFixed);
  EXPECT_EQ(h.s.balance(), BalanceMode::kFixed);
}

TEST(PosingSessionHolds, WalkingKeepsTheUsersHeldPinsAndGivesThemBack) {
  // a held pin on the raised hand rides along while the humanoid walks; G again gives back the
  // user's pins (the feet and the hand, with their kinds)
  Humanoid h;
  const Vec3 start = h.at(h.hand, h.palm);
  Pin hand{h.hand, h.palm, start + Vec3(0.2, -0.25, 0.35), 1.0, true};
  ASSERT_TRUE(h.s.add_pin(hand));
  frames(h.s, 200);
  const Vec3 raised = h.s.reached(4) - h.at(0);  // the hand relative to the pelvis
  ASSERT_TRUE(h.s.toggle_walking().ok());
  frames(h.s, 300);  // 5 s
  EXPECT_GT(h.s.walk_distance(), 0.5);
  // the hand rides along with the body path (the walker's last pin); the pelvis sways and lags
  // that path, so relative to the pelvis it moves more (measured 0.066 m)
  const Vec3 now = point_world(h.s.pose(), h.hand, h.palm);
  EXPECT_LE(norm(now - h.s.pins().back().target), 0.01) << "the hand stayed raised";
  EXPECT_LE(norm(now - h.at(0) - raised), 0.1) << "relative to the pelvis";
  ASSERT_TRUE(h.s.toggle_walking().ok());
  ASSERT_EQ(h.s.pins().size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(h.s.pins()[i].held);
  // holding the pose the walk ended in
  for (int i = 0; i < 5; ++i) EXPECT_LE(norm(h.s.reached(i) - h.s.pins()[i].target), 1e-9);
}

}  // namespace
}  // namespace marionette
