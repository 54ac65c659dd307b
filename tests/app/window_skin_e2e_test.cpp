// The skin in the real posing window under Xvfb, driven by xdotool: S shows the skinned hand, and
// a press and drag on a finger's skin pins that finger and bends it (the --state-out file says
// which link was pinned and how q changed).
#include <gtest/gtest.h>

#include <optional>

#include "json.hpp"
#include "marionette/motion/skin.hpp"
#include "marionette/session/framing.hpp"
#include "marionette/ui/panel.hpp"
#include "marionette/view/joint_gizmo.hpp"
#include "marionette/view/markers.hpp"
#include "marionette/view/skin_picking.hpp"
#include "run_command.hpp"
#include "test_models.hpp"
#include "xvfb_driver.hpp"

namespace marionette {
namespace {

const Viewport kWindow{800, 600};  // the window's default size

// The window's default camera: the character framed beside the panel (its width is fixed).
OrbitCamera window_camera(const Model& m) {
  const PixelRect panel{render::kPanelMargin, render::kPanelMargin, render::kPanelWidth, 1.0};
  return default_camera(m, kWindow, free_area(kWindow, panel));
}

// The window tests' fixture (tests/app/xvfb_driver.hpp), its X servers numbered apart from
// window_e2e_test.cpp's.
class SkinWindowEndToEnd : public test::XvfbWindowTest {
 protected:
  SkinWindowEndToEnd() : XvfbWindowTest("window_skin", 400) {}
};

TEST_F(SkinWindowEndToEnd, SThenADragOnTheSkinnedHandBendsTheClickedFinger) {
  // the hand at q = 0 in inverse mode, seen by the window's default camera, and its skin as the
  // window makes it
  const Model hand = test::load_bundled("hand.model");
  const Skeleton& s = hand.skeleton;
  Pose pose(s);
  std::fill(pose.q.begin(), pose.q.end(), 0.0);
  forward_kinematics(s, pose);
  Result<SkinMesh> skin = make_skin(s);
  ASSERT_TRUE(skin.ok()) << skin.error();
  std::vector<Rigid> bones;
  skin_bone_transforms(s, pose, bones);
  std::vector<Vec3> p, n;
  skin_vertices(*skin, bones, p, &n);
  const OrbitCamera camera = window_camera(hand);

  // the press: on the ring finger's middle phalanx, where its skin faces the camera, off the
  // joints' rings (a press there selects the joint)
  const int finger = s.find_link("ring_middle_phalanx");
  Vec2 press(0.0);
  PickHit grabbed;
  double best = 0.0;
  for (std::size_t v = 0; v < skin->vertex_count(); ++v) {
    if (skin->bones[v][0] != finger || skin->weights[v][0] < 0.9) continue;
    const double facing = dot(n[v], glm::normalize(camera.eye() - p[v]));
    if (facing <= best) continue;
    const Vec2 at = glm::round(world_to_pixel(camera, kWindow, p[v]).pixel);
    if (joint_near_pixel(s, pose, camera, kWindow, at, markers::kJointGrabRadius) >= 0) continue;
    const PickHit hit = pick_skin(*skin, s, p, pose, pixel_ray(camera, kWindow, at));
    if (hit.link != finger) continue;
    best = facing;
    press = at;
    grabbed = hit;
  }
  ASSERT_EQ(grabbed.link, finger) << "no pixel of the ring finger's skin faces the camera";
  // drag the finger down the screen: it can only get there by curling toward the palm
  const Vec2 release = press + Vec2(0, 45);

  std::string drag;
  constexpr int kSteps = 8;
  for (int i = 1; i <= kSteps; ++i)
    drag += "xdotool mousemove --window $WID " +
            test::xdotool_pixel(glm::round(press + (release - press) * (i / double(kSteps)))) +
            "\nsleep 0.1\n";
  std::string q0;
  for (int k = 0; k < s.dof_count(); ++k) q0 += k ? ",0" : "0";
  const std::string actions =
      "xdotool mousemove --window $WID 780 580\n"
      "xdotool windowfocus $WID\n"
      "sleep 0.3\n"
      "xdotool key s\nsleep 2\n"
      "xdotool mousemove --window $WID " +
      test::xdotool_pixel(press) +
      "\nsleep 0.4\n"
      "xdotool mousedown 1\nsleep 0.4\n" +
      drag +
      "xdotool mouseup 1\nsleep 3\n"
      "xdotool mousemove 1015 760\nsleep 0.5\n"
      "xdotool key Escape\n";
  const std::string state_path = dir_ + "/state.json";
  const test::CommandResult r =
      run_window("--model hand --mode ik --q " + q0 + " --state-out " + state_path, actions);
  const std::string app_err = app_errors();
  ASSERT_NE(r.out.find("exit=0"), std::string::npos) << r.out << r.err << app_err;
  EXPECT_EQ(app_err, "") << "the window reported errors";

  const std::optional<test::WindowStateFile> state = read_state(state_path);
  ASSERT_TRUE(state);
  const test::Json& st = state->json;
  EXPECT_TRUE(st.at("skin").get<bool>()) << "S did not show the skin";
  EXPECT_EQ(st.at("gl_errors").get<double>(), 0);
  ASSERT_EQ(st.at("pins").size(), 1u) << state->text;
  const test::Json& pin = st.at("pins").at(0);
  EXPECT_EQ(pin.at("link").get<std::string>(), "ring_middle_phalanx")
      << "the pin is not on the clicked finger";
  EXPECT_LT(glm::length(test::json_vec3(pin.at("body_point")) - grabbed.p_body), 1e-6)
      << "the pin is not at the skin point under the press";

  // the ring finger bent toward the palm; the other fingers stayed (nearly) where they were
  const std::vector<double> q = st.at("q").get<std::vector<double>>();
  ASSERT_EQ(q.size(), static_cast<std::size_t>(s.dof_count()));
  auto flexion = [&](const char* f) {
    double sum = 0.0;
    for (const char* j : {"_base", "_middle"})
      sum += q[static_cast<std::size_t>(s.dof_offset(s.find_joint(std::string(f) + j)))];
    return sum;
  };
  EXPECT_GT(flexion("ring"), 0.15) << state->text;
  for (const char* other : {"index", "middle", "little"})
    EXPECT_LT(std::abs(flexion(other)), 0.02) << other << "\n" << state->text;
  const Vec3 reached = test::json_vec3(pin.at("reached")),
             target = test::json_vec3(pin.at("target"));
  EXPECT_LT(glm::length(reached - target), 0.01) << "the finger did not follow the drag";
  EXPECT_GT(glm::length(target - grabbed.p_world), 0.01);
}

}  // namespace
}  // namespace marionette
