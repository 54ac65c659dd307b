// The posing session's view and hand posing: the camera frames the character beside the panel
// (again when the free part changes, only shifted once the user moved the camera), Tab, the
// screen box; a DOF set by hand (inverse mode, limits, undo, pins holding the pose); a joint
// posed by a drag of its ring (the IK steps waiting); the selected pin removed by Delete; the
// mirror; "(modified)" only after a key changed; the message fading.
#include <gtest/gtest.h>

#include "marionette/session/framing.hpp"
#include "marionette/session/posing_session.hpp"
#include "marionette/view/joint_gizmo.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{800, 600};
const PixelRect kPanel{10, 10, 236, 230};

bool inside(const PixelRect& inner, const PixelRect& outer) {
  return inner.x >= outer.x - 1e-6 && inner.y >= outer.y - 1e-6 &&
         inner.x + inner.width <= outer.x + outer.width + 1e-6 &&
         inner.y + inner.height <= outer.y + outer.height + 1e-6;
}

TEST(PosingSessionView, TheCameraFramesTheCharacterBesideThePanel) {
  for (const std::string& file : test::bundled_list_files()) {
    SCOPED_TRACE(file);
    PosingSession s(test::load_bundled(file), kViewport);
    s.set_panel(kPanel);
    EXPECT_EQ(s.free_area(), (PixelRect{246, 0, 554, 600}));
    EXPECT_TRUE(s.camera_framed());
    // every pose the motion takes stays beside the panel
    for (double t = 0.0; t < 8.0; t += 0.25) {
      s.set_animation_time(t);
      const PixelRect box = s.screen_box();
      EXPECT_FALSE(box.overlaps(kPanel)) << "t = " << t;
      EXPECT_TRUE(inside(box, s.free_area())) << "t = " << t;
    }
    // Tab: the whole window, framed again
    s.toggle_ui();
    EXPECT_EQ(s.free_area(), whole_viewport(kViewport));
    EXPECT_TRUE(s.camera_framed());
    EXPECT_EQ(s.camera().shift, Vec2(0.0));
  }
}

TEST(PosingSessionView, AMovedCameraKeepsItsViewAndOnlyShiftsIntoTheFreePart) {
  PosingSession s(test::load_bundled("humanoid.model"), kViewport);
  s.set_panel(kPanel);
  s.mouse_down(MouseButton::kRight, {600, 300}, false);
  s.mouse_move({640, 300});
  s.mouse_up(MouseButton::kRight, {640, 300});
  EXPECT_FALSE(s.camera_framed());
  const OrbitCamera moved = s.camera();
  s.toggle_ui();  // the panel hidden: the target goes to the window's centre, nothing else moves
  EXPECT_EQ(s.camera().yaw, moved.yaw);
  EXPECT_EQ(s.camera().distance, moved.distance);
  EXPECT_EQ(s.camera().target, moved.target);
  EXPECT_EQ(s.camera().shift, Vec2(0.0));
  // F frames it again
  s.frame_model();
  EXPECT_TRUE(s.camera_framed());
  // a resized window frames a framed camera again
  s.set_viewport({1000, 500});
  EXPECT_TRUE(s.camera_framed());
  EXPECT_EQ(s.camera().yaw, default_camera(s.model(), {1000, 500}).yaw);
}

TEST(PosingSessionView, ADofSetByHandEntersInverseModeStaysWithinLimitsAndIsUndoable) {
  PosingSession s(test::load_bundled("arm2.model"), kViewport);
  s.set_mode(PoseMode::kInverse);
  s.reset_pose();
  // a pin on the forearm's tip
  const Vec3 tip = point_world(s.pose(), 2, {0.7, 0, 0});
  s.add_pin({2, {0.7, 0, 0}, tip});
  s.set_mode(PoseMode::kForward);
  const std::vector<double> animated = s.pose().q;
  s.set_dof(1, 10.0);  // past the elbow's limit
  EXPECT_EQ(s.mode(), PoseMode::kInverse);
  EXPECT_DOUBLE_EQ(s.pose().q[1], s.skeleton().upper(1));
  // the pin holds the new pose: its target moved to where the tip is now
  EXPECT_LT(norm(s.pins()[0].target - point_world(s.pose(), 2, {0.7, 0, 0})), 1e-12);
  const std::vector<double> posed = s.pose().q;
  s.update(1.0 / 60.0);
  EXPECT_EQ(s.pose().q, posed);  // no pull back
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.pose().q, animated);
  EXPECT_LT(norm(s.pins()[0].target - tip), 1e-12);
}

TEST(PosingSessionView, ADragOfAJointsRingPosesItAndTheSolverWaits) {
  PosingSession s(test::load_bundled("arm2.model"), kViewport);
  s.set_mode(PoseMode::kInverse);
  s.reset_pose();
  const Vec3 tip = point_world(s.pose(), 2, {0.7, 0, 0});
  s.add_pin({2, {0.7, 0, 0}, tip});
  const int elbow = s.skeleton().find_joint("elbow");
  const Vec2 ring =
      world_to_pixel(s.camera(), kViewport, s.pose().world_from_body[elbow].translation).pixel;
  ASSERT_EQ(s.joint_at(ring), elbow);
  s.mouse_down(MouseButton::kLeft, ring, false);
  EXPECT_EQ(s.selected_joint(), elbow);
  EXPECT_TRUE(s.pins().size() == 1u);  // no new pin
  s.mouse_move(ring + Vec2(0, -20));
  s.mouse_move(ring + Vec2(0, -40));
  EXPECT_EQ(s.posed_joint(), elbow);
  const std::vector<double> dragged = s.pose().q;
  EXPECT_GT(dragged[1], 0.0);
  s.update(1.0 / 60.0);
  EXPECT_EQ(s.pose().q, dragged);  // the pin does not pull while the joint is held
  s.mouse_up(MouseButton::kLeft, ring + Vec2(0, -40));
  EXPECT_EQ(s.posed_joint(), -1);
  EXPECT_LT(norm(s.pins()[0].target - point_world(s.pose(), 2, {0.7, 0, 0})), 1e-12);
  ASSERT_TRUE(s.undo());  // the whole drag: one edit
  EXPECT_DOUBLE_EQ(s.pose().q[1], 0.0);
}

TEST(PosingSessionView, DeleteRemovesTheSelectedPinUndoably) {
  PosingSession s(test::load_bundled("chain10.model"), kViewport);
  s.set_mode(PoseMode::kInverse);
  s.add_pin({5, {0, 0, 0.05}, point_world(s.pose(), 5, {0, 0, 0.05})});
  EXPECT_FALSE(s.remove_selected_pin());  // nothing selected
  s.select_pin(0);
  EXPECT_EQ(s.selected_pin(), 0);
  EXPECT_TRUE(s.remove_selected_pin());
  EXPECT_TRUE(s.pins().empty());
  EXPECT_EQ(s.selected_pin(), -1);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.pins().size(), 1u);
}

TEST(PosingSessionView, MirrorCopiesOneSideMirroredAndIsUndoable) {
  PosingSession s(test::load_bundled("humanoid.model"), kViewport);
  ASSERT_TRUE(s.can_mirror());
  s.set_animation_time(1.3);  // the right arm waves
  const std::vector<double> before = s.pose().q;
  ASSERT_TRUE(s.mirror(MirrorDirection::kRightToLeft).ok());
  EXPECT_EQ(s.mode(), PoseMode::kInverse);
  const Skeleton& sk = s.skeleton();
  for (const char* side : {"_shoulder", "_elbow", "_wrist", "_hip", "_knee", "_ankle"}) {
    const int l = sk.find_joint(std::string("left") + side);
    const int r = sk.find_joint(std::string("right") + side);
    for (int c = 0; c < sk.dof_count(l); ++c) {
      const double ql = s.pose().q[sk.dof_offset(l) + c];
      const double qr = s.pose().q[sk.dof_offset(r) + c];
      // equal up to sign, unless the left's limits cut it short
      if (ql > sk.lower(sk.dof_offset(l) + c) && ql < sk.upper(sk.dof_offset(l) + c)) {
        EXPECT_NEAR(std::abs(ql), std::abs(qr), 1e-12) << side << " " << c;
      }
    }
  }
  EXPECT_EQ(s.pose().q[sk.dof_offset(sk.find_joint("right_elbow"))],
            before[sk.dof_offset(sk.find_joint("right_elbow"))]);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.pose().q, before);
  // a character without sides says why
  PosingSession arm(test::load_bundled("arm2.model"), kViewport);
  EXPECT_FALSE(arm.can_mirror());
  EXPECT_FALSE(arm.mirror(MirrorDirection::kLeftToRight).ok());
  EXPECT_NE(arm.status().find("left/right"), std::string::npos) << arm.status();
}

TEST(PosingSessionView, TheClipIsModifiedOnlyAfterAKeyChanged) {
  PosingSession s(test::load_bundled("arm2.model"), kViewport);
  s.set_mode(PoseMode::kInverse);
  s.add_pin({2, {0.7, 0, 0}, point_world(s.pose(), 2, {0.7, 0, 0})});
  s.clear_pins();  // an edit of the pins alone
  EXPECT_FALSE(s.clip_modified());
  ASSERT_TRUE(s.undo());  // a pin's undo leaves the clip as it was
  EXPECT_FALSE(s.clip_modified());
  s.store_key();
  EXPECT_TRUE(s.clip_modified());
  ASSERT_TRUE(s.undo());  // back to no keys: as loaded
  EXPECT_FALSE(s.clip_modified());
  ASSERT_TRUE(s.redo());
  EXPECT_TRUE(s.clip_modified());
}

TEST(PosingSessionView, TheMessageFadesAfterAFewSeconds) {
  PosingSession s(test::load_bundled("arm2.model"), kViewport);
  s.set_info("saved");
  EXPECT_EQ(s.message_opacity(), 1.0);
  s.update(StatusLine::kShowSeconds - 0.5);
  EXPECT_EQ(s.message_opacity(), 1.0);
  s.update(0.5 + 0.5 * StatusLine::kFadeSeconds);
  EXPECT_NEAR(s.message_opacity(), 0.5, 1e-9);
  s.update(StatusLine::kFadeSeconds);
  EXPECT_EQ(s.message_opacity(), 0.0);
  EXPECT_EQ(s.info(), "saved");  // kept for the state file
  s.set_info("again");
  EXPECT_EQ(s.message_opacity(), 1.0);
}

}  // namespace
}  // namespace marionette
