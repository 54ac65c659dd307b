#include "marionette/session/posing_session.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "json.hpp"
#include "marionette/motion/clip.hpp"
#include "marionette/view/picking.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{800, 600};

double distance_to_ray(const Ray& r, const Vec3& p) {
  const Vec3 v = p - r.origin;
  return norm(v - dot(v, r.direction) * r.direction);
}

// The chain in inverse mode at rest, and the pixel of the front of its top link.
struct ChainFixture {
  PosingSession session{test::load_bundled("chain10.model"), kViewport};
  Vec2 tip_pixel{0.0};
  int tip_link = 0;

  ChainFixture() {
    session.set_mode(PoseMode::kInverse);
    session.reset_pose();
    tip_link = session.skeleton().find_link("link10");
    const Vec3 p = point_world(session.pose(), tip_link, {0, -0.0215, 0.15});
    tip_pixel = world_to_pixel(session.camera(), kViewport, p).pixel;
  }
};

TEST(PosingSession, ForwardModePlaysTheAnimation) {
  PosingSession s(test::load_bundled("arm2.model"), kViewport);
  EXPECT_EQ(s.mode(), PoseMode::kForward);
  s.update(0.05);
  s.update(0.05);
  std::vector<double> expected;
  sample_model_motion(s.model(), 0.1, expected);
  ASSERT_EQ(s.pose().q.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(s.pose().q[k], expected[k], 1e-12);
  // world transforms follow q
  Pose check(s.skeleton());
  check.q = expected;
  forward_kinematics(s.skeleton(), check);
  EXPECT_NEAR(norm(check.world_from_body[2].translation - s.pose().world_from_body[2].translation),
              0.0, 1e-12);
  // a stalled frame does not jump the clock
  s.update(10.0);
  EXPECT_NEAR(s.animation_time(), 0.1 + PosingSession::kMaxTimeStep, 1e-12);
}

TEST(PosingSession, ClicksInForwardModeOnlyMoveTheView) {
  ChainFixture f;
  f.session.set_mode(PoseMode::kForward);
  const double yaw = f.session.camera().yaw;
  f.session.mouse_down(MouseButton::kLeft, f.tip_pixel, false);
  f.session.mouse_move(f.tip_pixel + Vec2(30, 0));
  f.session.mouse_up(MouseButton::kLeft, f.tip_pixel + Vec2(30, 0));
  EXPECT_TRUE(f.session.pins().empty());
  EXPECT_NE(f.session.camera().yaw, yaw);
}

TEST(PosingSession, InverseModeFreezesThePoseUntilDragged) {
  PosingSession s(test::load_bundled("chain10.model"), kViewport);
  s.update(0.3);
  const std::vector<double> q = s.pose().q;
  s.set_mode(PoseMode::kInverse);
  for (int i = 0; i < 10; ++i) s.update(0.05);
  EXPECT_EQ(s.pose().q, q);
}

TEST(PosingSession, ClickOnTheBodyAddsAPinAtThePickedPoint) {
  ChainFixture f;
  f.session.mouse_down(MouseButton::kLeft, f.tip_pixel, false);
  f.session.mouse_up(MouseButton::kLeft, f.tip_pixel);
  ASSERT_EQ(f.session.pins().size(), 1u);
  const Pin& pin = f.session.pins()[0];
  EXPECT_EQ(pin.link, f.tip_link);
  const PickHit hit = pick_pixel(f.session.skeleton(), f.session.pose(), f.session.camera(),
                                 kViewport, f.tip_pixel);
  EXPECT_NEAR(norm(pin.p_body - hit.p_body), 0.0, 1e-12);
  EXPECT_NEAR(norm(pin.target - f.session.reached(0)), 0.0, 1e-12);
  // nothing to solve: the pose does not move
  const std::vector<double> q = f.session.pose().q;
  f.session.update(1.0 / 60);
  for (std::size_t k = 0; k < q.size(); ++k) EXPECT_NEAR(f.session.pose().q[k], q[k], 1e-12);
}

TEST(PosingSession, DragMovesAPlanarChainsTargetInItsPlaneOfMotionAndIkFollows) {
  ChainFixture f;
  const Vec2 to = f.tip_pixel + Vec2(90, 40);
  f.session.mouse_down(MouseButton::kLeft, f.tip_pixel, false);
  const Vec3 start = f.session.pins()[0].target;
  f.session.mouse_move(f.tip_pixel + Vec2(30, 10));
  EXPECT_EQ(f.session.dragged_pin(), 0);
  f.session.mouse_move(to);
  f.session.mouse_up(MouseButton::kLeft, to);
  EXPECT_EQ(f.session.dragged_pin(), -1);
  ASSERT_EQ(f.session.pins().size(), 1u);  // released: the pin stays
  const OrbitCamera& c = f.session.camera();
  const Vec3 target = f.session.pins()[0].target;
  // in the chain's plane of motion through the start (every axis is -y), under the cursor
  EXPECT_NEAR(target.y, start.y, 1e-12);
  EXPECT_LT(distance_to_ray(pixel_ray(c, kViewport, to), target), 1e-9);
  EXPECT_GT(norm(target - start), 0.1);
  // the chain follows within a few frames, to within 1 mm: the target is where it can go
  for (int i = 0; i < 60; ++i) f.session.update(1.0 / 60);
  EXPECT_LE(norm(f.session.reached(0) - target), 1e-3);
  EXPECT_LE(f.session.residual(), 1e-3);
}

TEST(PosingSession, DragMovesTheTargetInTheViewPlaneOfANonPlanarCharacter) {
  // the Panda-like arm (axes in every direction): the plane through the target facing the camera
  PosingSession s(test::load_bundled("panda_like.urdf"), kViewport);
  s.set_mode(PoseMode::kInverse);
  const Skeleton& k = s.skeleton();
  Vec2 press(0.0);
  PickHit hit;
  for (int link = k.link_count() - 1; link > 0 && !hit.hit(); --link) {
    press = world_to_pixel(s.camera(), kViewport, s.pose().world_from_body[link].translation).pixel;
    hit = pick_pixel(k, s.pose(), s.camera(), kViewport, press);
  }
  ASSERT_TRUE(hit.hit());
  const Vec2 to = press + Vec2(40, -30);
  s.mouse_down(MouseButton::kLeft, press, false);
  const Vec3 start = s.pins()[0].target;
  s.mouse_move(to);
  s.mouse_up(MouseButton::kLeft, to);
  const OrbitCamera& c = s.camera();
  const Vec3 target = s.pins()[0].target;
  EXPECT_NEAR(dot(target - start, c.forward()), 0.0, 1e-12);
  EXPECT_LT(distance_to_ray(pixel_ray(c, kViewport, to), target), 1e-9);
  // by the expected amount: 40 px right and 30 px up at the start's depth
  const double depth = dot(start - c.eye(), c.forward());
  const double px = world_per_pixel(c, kViewport, depth);
  EXPECT_NEAR(dot(target - start, c.right()), 40 * px, 1e-9);
  EXPECT_NEAR(dot(target - start, c.up()), 30 * px, 1e-9);
}

TEST(PosingSession, ClickOnAPinSelectsItDraggingItMovesItAndRightClickRemovesIt) {
  ChainFixture f;
  f.session.mouse_down(MouseButton::kLeft, f.tip_pixel, false);
  f.session.mouse_up(MouseButton::kLeft, f.tip_pixel);
  ASSERT_EQ(f.session.pins().size(), 1u);
  EXPECT_EQ(f.session.pin_at(f.tip_pixel + Vec2(3, -2)), 0);
  EXPECT_EQ(f.session.pin_at(f.tip_pixel + Vec2(30, 0)), -1);

  // press on it and drag: the same pin moves, by the cursor's motion (no jump to the cursor)
  const Vec3 before = f.session.pins()[0].target;
  f.session.mouse_down(MouseButton::kLeft, f.tip_pixel + Vec2(2, 0), false);
  f.session.mouse_move(f.tip_pixel + Vec2(52, 0));
  f.session.mouse_up(MouseButton::kLeft, f.tip_pixel + Vec2(52, 0));
  ASSERT_EQ(f.session.pins().size(), 1u);
  const OrbitCamera& c = f.session.camera();
  const double s = world_per_pixel(c, kViewport, dot(before - c.eye(), c.forward()));
  EXPECT_NEAR(dot(f.session.pins()[0].target - before, c.right()), 50 * s, 1e-9);

  // a click (press and release in place) on its target selects it, and removes nothing
  const Vec2 target_pixel = world_to_pixel(c, kViewport, f.session.pins()[0].target).pixel;
  f.session.select_pin(-1);
  f.session.mouse_down(MouseButton::kLeft, target_pixel, false);
  f.session.mouse_up(MouseButton::kLeft, target_pixel + Vec2(1, 1));
  ASSERT_EQ(f.session.pins().size(), 1u);
  EXPECT_EQ(f.session.selected_pin(), 0);
  // a right-click removes it
  f.session.mouse_down(MouseButton::kRight, target_pixel, false);
  f.session.mouse_up(MouseButton::kRight, target_pixel + Vec2(1, 1));
  EXPECT_TRUE(f.session.pins().empty());
}

TEST(PosingSession, RightClickOnAPinRemovesItARightDragFromItDoesNotOrbit) {
  ChainFixture f;
  f.session.mouse_down(MouseButton::kLeft, f.tip_pixel, false);
  f.session.mouse_up(MouseButton::kLeft, f.tip_pixel);
  const double yaw = f.session.camera().yaw;
  // a right-drag starting on the pin keeps it and leaves the camera
  f.session.mouse_down(MouseButton::kRight, f.tip_pixel, false);
  f.session.mouse_move(f.tip_pixel + Vec2(40, 0));
  f.session.mouse_up(MouseButton::kRight, f.tip_pixel + Vec2(40, 0));
  EXPECT_EQ(f.session.pins().size(), 1u);
  EXPECT_EQ(f.session.camera().yaw, yaw);
  // right-click on it removes it
  const Vec2 p = world_to_pixel(f.session.camera(), kViewport, f.session.pins()[0].target).pixel;
  f.session.mouse_down(MouseButton::kRight, p, false);
  f.session.mouse_up(MouseButton::kRight, p);
  EXPECT_TRUE(f.session.pins().empty());
}

TEST(PosingSession, PressOnEmptySpaceOrbitsShiftAndMiddlePanWheelZooms) {
  ChainFixture f;
  const OrbitCamera before = f.session.camera();
  f.session.mouse_down(MouseButton::kLeft, {20, 580}, false);
  f.session.mouse_move({60, 560});
  f.session.mouse_up(MouseButton::kLeft, {60, 560});
  EXPECT_TRUE(f.session.pins().empty());
  EXPECT_NE(f.session.camera().yaw, before.yaw);

  const Vec3 target = f.session.camera().target;
  f.session.mouse_down(MouseButton::kLeft, f.tip_pixel, /*shift=*/true);  // on the body, but Shift
  f.session.mouse_move(f.tip_pixel + Vec2(25, 0));
  f.session.mouse_up(MouseButton::kLeft, f.tip_pixel + Vec2(25, 0));
  EXPECT_TRUE(f.session.pins().empty());
  EXPECT_GT(norm(f.session.camera().target - target), 0.0);

  const Vec3 target2 = f.session.camera().target;
  f.session.mouse_down(MouseButton::kMiddle, {400, 300}, false);
  f.session.mouse_move({400, 340});
  f.session.mouse_up(MouseButton::kMiddle, {400, 340});
  EXPECT_GT(norm(f.session.camera().target - target2), 0.0);

  const double d = f.session.camera().distance;
  f.session.scroll(2.0);
  EXPECT_LT(f.session.camera().distance, d);
}

TEST(PosingSession, KeysResetClearAndToggle) {
  ChainFixture f;
  f.session.mouse_down(MouseButton::kLeft, f.tip_pixel, false);
  f.session.mouse_move(f.tip_pixel + Vec2(80, 0));
  f.session.mouse_up(MouseButton::kLeft, f.tip_pixel + Vec2(80, 0));
  for (int i = 0; i < 10; ++i) f.session.update(1.0 / 60);
  EXPECT_NE(f.session.pose().q, std::vector<double>(10, 0.0));
  f.session.clear_pins();
  EXPECT_TRUE(f.session.pins().empty());
  f.session.reset_pose();
  EXPECT_EQ(f.session.pose().q, std::vector<double>(10, 0.0));
  f.session.toggle_mode();
  EXPECT_EQ(f.session.mode(), PoseMode::kForward);
  f.session.toggle_mode();
  EXPECT_EQ(f.session.mode(), PoseMode::kInverse);
  const bool help = f.session.help_visible();
  f.session.toggle_help();
  EXPECT_NE(f.session.help_visible(), help);
}

TEST(PosingSession, HoverHighlightsTheLinkUnderTheCursorInInverseMode) {
  ChainFixture f;
  f.session.mouse_move(f.tip_pixel);
  EXPECT_EQ(f.session.hovered_link(), f.tip_link);
  f.session.mouse_move({5, 595});
  EXPECT_EQ(f.session.hovered_link(), -1);
  f.session.mouse_move(f.tip_pixel);
  f.session.mouse_leave();
  EXPECT_EQ(f.session.hovered_link(), -1);
}

TEST(PosingSession, AFailedLoadKeepsTheCurrentModel) {
  PosingSession s(test::load_bundled("arm2.model"), kViewport);
  const Result<void> r = s.load_model(test::test_data_dir() + "/malformed.model");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(s.skeleton().name(), "Two-link planar arm");
  EXPECT_NE(s.status().find("malformed.model:"), std::string::npos) << s.status();
  EXPECT_EQ(s.status().find('\n'), std::string::npos);
  EXPECT_FALSE(s.select_bundled(7).ok());
  EXPECT_EQ(s.status(), "no character on key 7");
  // a good load clears the status
  ASSERT_TRUE(s.load_model(test::models_dir() + "/chain10.model").ok());
  EXPECT_EQ(s.status(), "");
  EXPECT_EQ(s.skeleton().dof_count(), 10);
}

TEST(PosingSession, NumberKeysLoadFromTheList) {
  PosingSession s(test::load_bundled("arm2.model"), kViewport);
  Result<ModelList> list = load_model_list(test::models_dir() + "/bundled.list");
  ASSERT_TRUE(list.ok());
  s.set_model_list(std::move(list).value());
  s.set_mode(PoseMode::kInverse);
  s.add_pin({1, {0, 0, 0}, {0, 0, 1}});
  ASSERT_TRUE(s.select_bundled(2).ok());
  EXPECT_EQ(s.skeleton().name(), "Ten-link planar chain");
  EXPECT_TRUE(s.pins().empty());  // pins belong to the old character
  EXPECT_EQ(s.mode(), PoseMode::kInverse);
  EXPECT_DOUBLE_EQ(s.damping(), s.model().damping);
}

TEST(PosingSession, SettingsAreClamped) {
  PosingSession s(test::load_bundled("arm2.model"), kViewport);
  s.set_ik_steps_per_frame(1000);
  EXPECT_EQ(s.ik_steps_per_frame(), PosingSession::kMaxIkSteps);
  s.set_ik_steps_per_frame(0);
  EXPECT_EQ(s.ik_steps_per_frame(), PosingSession::kMinIkSteps);
  s.set_damping(1e-20);
  EXPECT_EQ(s.damping(), PosingSession::kMinDamping);
  s.set_damping(0.01);
  EXPECT_EQ(s.damping(), 0.01);
  EXPECT_EQ(s.solver().settings().damping, 0.01);
  EXPECT_FALSE(s.set_q({1.0}).ok());
  EXPECT_TRUE(s.set_q({0.3, -0.4}).ok());
  EXPECT_EQ(s.pose().q[1], -0.4);
}

TEST(PosingSession, StateJsonHoldsModeModelPinsAndQ) {
  ChainFixture f;
  f.session.mouse_down(MouseButton::kLeft, f.tip_pixel, false);
  f.session.mouse_up(MouseButton::kLeft, f.tip_pixel);
  JsonWriter j;
  j.begin_object();
  write_session_state(j, f.session);
  j.end_object();
  const auto doc = test::parse_json(j.str());
  ASSERT_TRUE(doc.has_value()) << j.str();
  EXPECT_EQ(doc->at("mode").get<std::string>(), "ik");
  EXPECT_EQ(doc->at("model").get<std::string>(), "chain10");
  EXPECT_EQ(doc->at("q").get<std::vector<double>>().size(), 10u);
  ASSERT_EQ(doc->at("pins").size(), 1u);
  EXPECT_EQ(doc->at("pins").at(0).at("link").get<std::string>(), "link10");
  EXPECT_EQ(doc->at("pins").at(0).at("target").get<std::vector<double>>().size(), 3u);
  EXPECT_EQ(doc->at("pins").at(0).at("reached").get<std::vector<double>>().size(), 3u);
  EXPECT_EQ(doc->at("camera").at("distance").get<double>(), f.session.camera().distance);
  EXPECT_EQ(doc->at("viewport").get<std::vector<double>>(), (std::vector<double>{800, 600}));
}

}  // namespace
}  // namespace marionette
