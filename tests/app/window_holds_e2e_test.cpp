// Posing in the real window under Xvfb (issue 18): the humanoid's hand dragged up with its feet
// planted, and chain10's tip dragged past its reach with a held pin in its middle; the window's
// --state-out file says where every pin ended and of which kind it is.
#include <gtest/gtest.h>

#include <optional>

#include "json.hpp"
#include "marionette/session/framing.hpp"
#include "marionette/ui/panel.hpp"
#include "marionette/view/picking.hpp"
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

Vec2 whole(const Vec2& p) {
  return {std::round(p.x), std::round(p.y)};
}

// xdotool lines: press at `from`, move to `to` in `steps` steps (a pause each), release, wait.
std::string drag_lines(const Vec2& from, const Vec2& to, int steps) {
  std::string lines = "xdotool mousemove --window $WID " + test::xdotool_pixel(from) +
                      "\nsleep 0.4\nxdotool mousedown 1\nsleep 0.4\n";
  for (int i = 1; i <= steps; ++i)
    lines += "xdotool mousemove --window $WID " +
             test::xdotool_pixel(whole(from + (to - from) * (i / double(steps)))) +
             "\nsleep 0.15\n";
  return lines + "xdotool mouseup 1\nsleep 3\n";
}

class WindowHolds : public test::XvfbWindowTest {
 protected:
  WindowHolds() : XvfbWindowTest("holds", 500) {}
};

TEST_F(WindowHolds, HumanoidHandDraggedUpWithItsFeetPlanted) {
  // Space enters inverse mode with the feet planted (held pins), R the rest pose; the left hand
  // is dragged up 120 px: it follows to within 1 mm, the feet do not move, the body stays put
  const Model humanoid = test::load_bundled("humanoid.model");
  const Skeleton& s = humanoid.skeleton;
  const Pose rest(s);
  const OrbitCamera camera = window_camera(humanoid);
  const int hand = s.find_link("left_hand");
  const Vec2 press =
      whole(world_to_pixel(camera, kWindow, point_world(rest, hand, {0, -0.01, -0.06})).pixel);
  const PickHit grabbed = pick_pixel(s, rest, camera, kWindow, press);
  ASSERT_EQ(grabbed.link, hand) << "the test's press pixel misses the hand";
  const Vec2 release = press + Vec2(20, -120);
  const std::string state_path = dir_ + "/state.json";
  const test::CommandResult r =
      run_window("--model humanoid --state-out " + state_path,
                 "xdotool mousemove --window $WID 780 580\nxdotool windowfocus $WID\nsleep 0.3\n"
                 "xdotool key space\nsleep 0.5\nxdotool key r\nsleep 0.8\n" +
                     drag_lines(press, release, 10) + "xdotool mousemove 1015 760\nsleep 0.5\n" +
                     "xdotool key Escape\n");
  ASSERT_NE(r.out.find("exit=0"), std::string::npos) << r.out << r.err << app_errors();
  const std::optional<test::WindowStateFile> state = read_state(state_path);
  ASSERT_TRUE(state);
  const test::Json& st = state->json;
  EXPECT_EQ(st.at("mode").get<std::string>(), "ik");
  EXPECT_TRUE(st.at("standing").get<bool>());
  ASSERT_EQ(st.at("pins").size(), 5u) << state->text;
  for (std::size_t i = 0; i < 4; ++i) {
    const test::Json& foot = st.at("pins")[i];
    EXPECT_NE(foot.at("link").get<std::string>().find("foot"), std::string::npos);
    EXPECT_TRUE(foot.at("held").get<bool>());
    EXPECT_LE(glm::length(test::json_vec3(foot.at("reached")) - test::json_vec3(foot.at("target"))),
              1e-9)
        << "foot pin " << i;
  }
  const test::Json& pin = st.at("pins")[4];
  EXPECT_EQ(pin.at("link").get<std::string>(), "left_hand");
  const Vec3 target = test::json_vec3(pin.at("target"));
  EXPECT_GT(target.z - grabbed.p_world.z, 0.25) << "dragged up";
  EXPECT_LE(glm::length(test::json_vec3(pin.at("reached")) - target), 1e-3);
  EXPECT_TRUE(pin.at("held").get<bool>()) << "released and settled: held";
  EXPECT_EQ(pin.at("miss").get<std::string>(), "");
  // the body stayed on the ground: the pelvis (q 0..2) within 2 cm of rest
  const std::vector<double> q = st.at("q").get<std::vector<double>>();
  EXPECT_LE(std::hypot(q[0], q[1], q[2]), 0.02);
}

TEST_F(WindowHolds, ChainTipDraggedPastReachDoesNotMoveAHeldPin) {
  // a click in chain10's middle makes a held pin; the tip dragged far out cannot move it (before:
  // 0.31 m), stays pulled once released, and the state says why it misses
  const Model chain = test::load_bundled("chain10.model");
  const Skeleton& s = chain.skeleton;
  const Pose rest(s);
  const OrbitCamera camera = window_camera(chain);
  const int mid = s.find_link("link5"), tip = s.find_link("link10");
  const Vec2 mid_pixel =
      whole(world_to_pixel(camera, kWindow, point_world(rest, mid, {0, -0.03, 0.1})).pixel);
  const Vec2 press =
      whole(world_to_pixel(camera, kWindow, point_world(rest, tip, {0, -0.0215, 0.12})).pixel);
  ASSERT_EQ(pick_pixel(s, rest, camera, kWindow, mid_pixel).link, mid);
  ASSERT_EQ(pick_pixel(s, rest, camera, kWindow, press).link, tip);
  const Vec2 release = whole(press + Vec2(330, 60));
  const std::string state_path = dir_ + "/state.json";
  const test::CommandResult r =
      run_window("--model chain10 --mode ik --state-out " + state_path,
                 "xdotool mousemove --window $WID 780 580\nxdotool windowfocus $WID\nsleep 0.3\n"
                 "xdotool key r\nsleep 0.8\n"  // the rest pose, where the pixels were computed
                 "xdotool mousemove --window $WID " +
                     test::xdotool_pixel(mid_pixel) + "\nsleep 0.3\nxdotool click 1\nsleep 0.5\n" +
                     drag_lines(press, release, 12) + "xdotool mousemove 1015 760\nsleep 0.5\n" +
                     "xdotool key Escape\n");
  ASSERT_NE(r.out.find("exit=0"), std::string::npos) << r.out << r.err << app_errors();
  const std::optional<test::WindowStateFile> state = read_state(state_path);
  ASSERT_TRUE(state);
  const test::Json& st = state->json;
  ASSERT_EQ(st.at("pins").size(), 2u) << state->text;
  const test::Json& held = st.at("pins")[0];
  EXPECT_EQ(held.at("link").get<std::string>(), "link5");
  EXPECT_TRUE(held.at("held").get<bool>());
  // within the slack a step may move a held point while a pulled one is dragged (before: 0.31 m);
  // measured 83 um 3 s after release under load (with the rest pull on then; it settles slowly)
  EXPECT_FALSE(st.at("rest_pull").get<bool>()) << "off by default for a fixed base";
  EXPECT_LE(glm::length(test::json_vec3(held.at("reached")) - test::json_vec3(held.at("target"))),
            1e-4);
  const test::Json& dragged = st.at("pins")[1];
  EXPECT_EQ(dragged.at("link").get<std::string>(), "link10");
  EXPECT_FALSE(dragged.at("held").get<bool>());
  EXPECT_GT(
      glm::length(test::json_vec3(dragged.at("reached")) - test::json_vec3(dragged.at("target"))),
      0.1);
  // with the rest pull on it may still read "moving" (a known defect, see the report); without
  // it "held by another pin" (PosingSessionHolds.TheDraggedPinIsPulledTheOthersHeld)
  EXPECT_NE(dragged.at("miss").get<std::string>(), "");
  RecordProperty("dragged_miss", dragged.at("miss").get<std::string>());
}

}  // namespace
}  // namespace marionette
