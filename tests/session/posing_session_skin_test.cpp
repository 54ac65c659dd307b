// The posing session's skin (S): shown and hidden, made per character, and picked so that a
// press on a finger's skin pins that finger and a drag bends it. No GL.
#include <gtest/gtest.h>

#include "marionette/formats/json_writer.hpp"
#include "marionette/motion/skin.hpp"
#include "marionette/session/posing_session.hpp"
#include "marionette/view/skin_picking.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{800, 600};

// A pixel where the skin of `link` faces the camera and is what the skin picks there, off the
// joints' rings (a press there selects the joint).
Vec2 skin_pixel_of(const PosingSession& session, int link) {
  const SkinMesh& skin = *session.skin();
  std::vector<Rigid> bones;
  std::vector<Vec3> p, n;
  skin_bone_transforms(session.skeleton(), session.pose(), bones);
  skin_vertices(skin, bones, p, &n);
  const OrbitCamera& camera = session.camera();
  Vec2 best_pixel(-1.0);
  double best = 0.0;
  for (std::size_t v = 0; v < skin.vertex_count(); ++v) {
    if (skin.bones[v][0] != link || skin.weights[v][0] < 0.9) continue;
    const double facing = dot(n[v], glm::normalize(camera.eye() - p[v]));
    if (facing <= best) continue;
    const Vec2 at = glm::round(world_to_pixel(camera, kViewport, p[v]).pixel);
    if (session.joint_at(at) >= 0) continue;
    if (pick_skin(skin, session.skeleton(), p, session.pose(), pixel_ray(camera, kViewport, at))
            .link != link)
      continue;
    best = facing;
    best_pixel = at;
  }
  return best_pixel;
}

PosingSession hand_at_rest() {
  PosingSession session(test::load_bundled("hand.model"), kViewport);
  session.set_mode(PoseMode::kInverse);
  EXPECT_TRUE(session.set_q(std::vector<double>(session.skeleton().dof_count(), 0.0)).ok());
  return session;
}

TEST(PosingSessionSkin, SShowsAndHidesTheSkinMadeOncePerCharacter) {
  PosingSession session = hand_at_rest();
  EXPECT_FALSE(session.skin_visible());
  EXPECT_EQ(session.skin(), nullptr);
  session.toggle_skin();
  ASSERT_TRUE(session.skin_visible());
  ASSERT_NE(session.skin(), nullptr);
  const std::uint64_t serial = session.skin()->serial;
  session.toggle_skin();
  EXPECT_FALSE(session.skin_visible());
  session.toggle_skin();
  EXPECT_EQ(session.skin()->serial, serial) << "the skin was made again";
  // a new character gets its own skin while the skin is shown
  session.set_model(test::load_bundled("chain10.model"));
  EXPECT_TRUE(session.skin_visible());
  ASSERT_NE(session.skin(), nullptr);
  EXPECT_NE(session.skin()->serial, serial);
  EXPECT_EQ(session.skin()->link_count, session.skeleton().link_count());
  JsonWriter json;
  json.begin_object();
  write_session_state(json, session);
  json.end_object();
  EXPECT_NE(json.str().find("\"skin\":true"), std::string::npos) << json.str();
}

TEST(PosingSessionSkin, ACharacterWithoutShapesKeepsItsLinksAndSaysWhy) {
  JointDesc root;
  root.name = "root";
  root.type = JointType::kFixed;
  Result<Skeleton> s = Skeleton::create("bare", {root});
  ASSERT_TRUE(s.ok()) << s.error();
  PosingSession session(Model(std::move(s).value()), kViewport);
  EXPECT_FALSE(session.set_skin_visible(true).ok());
  EXPECT_FALSE(session.skin_visible());
  EXPECT_NE(session.status().find("no shapes"), std::string::npos) << session.status();
}

TEST(PosingSessionSkin, APressOnTheSkinPinsThatFingerAndADragBendsIt) {
  PosingSession session = hand_at_rest();
  ASSERT_TRUE(session.set_skin_visible(true).ok());
  const Skeleton& s = session.skeleton();
  const int finger = s.find_link("ring_middle_phalanx");
  const Vec2 press = skin_pixel_of(session, finger);
  ASSERT_GE(press.x, 0.0) << "no pixel shows the ring finger's skin";
  session.mouse_move(press);
  EXPECT_EQ(session.hovered_link(), finger) << "hovering uses the skin";
  session.mouse_down(MouseButton::kLeft, press, false);
  ASSERT_EQ(session.pins().size(), 1u);
  EXPECT_EQ(session.pins()[0].link, finger);
  for (int i = 1; i <= 5; ++i) session.mouse_move(press + Vec2(0, 9.0 * i));
  session.mouse_up(MouseButton::kLeft, press + Vec2(0, 45));
  for (int frame = 0; frame < 200; ++frame) session.update(1.0 / 60.0);
  const std::vector<double>& q = session.pose().q;
  auto flexion = [&](const std::string& f) {
    return q[s.dof_offset(s.find_joint(f + "_base"))] +
           q[s.dof_offset(s.find_joint(f + "_middle"))];
  };
  EXPECT_GT(flexion("ring"), 0.15);
  for (const char* other : {"index", "middle", "little"})
    EXPECT_LT(std::abs(flexion(other)), 0.02) << other;
  EXPECT_LT(glm::length(session.reached(0) - session.pins()[0].target), 0.01);
}

TEST(PosingSessionSkin, WithTheSkinHiddenPickingUsesTheLinks) {
  PosingSession session = hand_at_rest();
  ASSERT_TRUE(session.set_skin_visible(true).ok());
  const Vec2 press = skin_pixel_of(session, session.skeleton().find_link("index_distal"));
  ASSERT_TRUE(session.set_skin_visible(false).ok());
  session.mouse_down(MouseButton::kLeft, press, false);
  const PickHit rigid =
      pick_pixel(session.skeleton(), session.pose(), session.camera(), kViewport, press);
  if (rigid.hit()) {
    ASSERT_EQ(session.pins().size(), 1u);
    EXPECT_EQ(session.pins()[0].link, rigid.link);
    EXPECT_LT(glm::length(session.pins()[0].p_body - rigid.p_body), 1e-12);
  } else {
    EXPECT_TRUE(session.pins().empty());
  }
}

}  // namespace
}  // namespace marionette
