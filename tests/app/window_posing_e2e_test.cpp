// The posing view in the real window under Xvfb, driven by xdotool: the panel and the framing of
// every bundled character (the state file's "panel" and "screen_box" against each other), a pin
// grabbed 7 pixels off its centre, a joint turned by a drag of its ring, and M mirroring a pose.
#include <gtest/gtest.h>

#include <optional>

#include "json.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/kinematics/mirror.hpp"
#include "marionette/session/framing.hpp"
#include "marionette/session/joint_drag.hpp"
#include "marionette/ui/panel.hpp"
#include "run_command.hpp"
#include "test_models.hpp"
#include "xvfb_driver.hpp"

namespace marionette {
namespace {

const Viewport kWindow{800, 600};  // the window's default size
// The bar: at the default framing the panel covers at most this share of the window.
constexpr double kMaxPanelShare = 0.20;

// The window's default camera: the character framed beside the panel (its width is fixed).
OrbitCamera window_camera(const Model& m) {
  const PixelRect panel{render::kPanelMargin, render::kPanelMargin, render::kPanelWidth, 1.0};
  return default_camera(m, kWindow, free_area(kWindow, panel));
}

Vec2 whole(const Vec2& p) {
  return {std::round(p.x), std::round(p.y)};
}

std::string vec(const Vec3& v) {
  return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
}

PixelRect json_rect(const test::Json& v) {
  return {v.at("x").get<double>(), v.at("y").get<double>(), v.at("width").get<double>(),
          v.at("height").get<double>()};
}

// xdotool lines moving the cursor from `from` to `to` in `steps` steps, a little apart.
std::string moves(const Vec2& from, const Vec2& to, int steps) {
  std::string out;
  for (int i = 1; i <= steps; ++i)
    out += "xdotool mousemove --window $WID " +
           test::xdotool_pixel(whole(from + (to - from) * (i / double(steps)))) + "\nsleep 0.1\n";
  return out;
}

class WindowPosing : public test::XvfbWindowTest {
 protected:
  WindowPosing() : XvfbWindowTest("posing", 37) {}

  // Runs the window on `args` with `actions`, and returns its state file.
  std::optional<test::WindowStateFile> run(const std::string& args, const std::string& actions) {
    const std::string state_path = dir_ + "/state.json";
    const test::CommandResult r =
        run_window(args + " --autosave-dir " + dir_ + "/autosave --state-out " + state_path,
                   "xdotool mousemove --window $WID 790 590\nxdotool windowfocus $WID\n"
                   "sleep 0.5\n" +
                       actions + "xdotool key Escape\n");
    const std::string errors = app_errors();
    EXPECT_NE(r.out.find("exit=0"), std::string::npos) << r.out << r.err << errors;
    EXPECT_EQ(errors, "");
    if (r.out.find("exit=0") == std::string::npos) return std::nullopt;
    return read_state(state_path);
  }
};

TEST_F(WindowPosing, ThePanelLeavesEveryBundledCharacterInSight) {
  for (const std::string& file : test::bundled_list_files()) {
    SCOPED_TRACE(file);
    const std::optional<test::WindowStateFile> state =
        run("--model " + test::models_dir() + "/" + file, "sleep 1\n");
    ASSERT_TRUE(state);
    const test::Json& st = state->json;
    ASSERT_TRUE(st.at("panel").at("visible").get<bool>()) << state->text;
    const PixelRect panel = json_rect(st.at("panel"));
    const PixelRect box = json_rect(st.at("screen_box"));
    const PixelRect window = whole_viewport(kWindow);
    // the panel: at the top left, at most a fifth of the window
    EXPECT_EQ(panel.x, render::kPanelMargin);
    EXPECT_EQ(panel.y, render::kPanelMargin);
    EXPECT_LE(panel.area(), kMaxPanelShare * window.area())
        << "the panel is " << panel.width << "x" << panel.height;
    // the character: framed (not moved by anyone), in the window, none of it under the panel
    EXPECT_TRUE(st.at("camera").at("framed").get<bool>());
    EXPECT_FALSE(box.empty());
    EXPECT_FALSE(box.overlaps(panel)) << "the character's box (" << box.x << ", " << box.y << ", "
                                      << box.width << "x" << box.height << ") meets the panel";
    EXPECT_GE(box.x, panel.x + panel.width);
    EXPECT_GE(box.y, 0.0);
    EXPECT_LE(box.x + box.width, window.width);
    EXPECT_LE(box.y + box.height, window.height);
  }
}

TEST_F(WindowPosing, TabHidesThePanelAndTheCharacterIsFramedInTheWholeWindow) {
  const std::optional<test::WindowStateFile> state =
      run("--model humanoid", "xdotool key Tab\nsleep 1\n");
  ASSERT_TRUE(state);
  const test::Json& st = state->json;
  EXPECT_FALSE(st.at("panel").at("visible").get<bool>()) << state->text;
  EXPECT_FALSE(st.at("ui_visible").get<bool>());
  const PixelRect free = json_rect(st.at("free_area"));
  EXPECT_EQ(free, whole_viewport(kWindow));
  EXPECT_TRUE(st.at("camera").at("framed").get<bool>());
  EXPECT_EQ(st.at("camera").at("shift").get<std::vector<double>>(),
            (std::vector<double>{0.0, 0.0}));
}

TEST_F(WindowPosing, APressSevenPixelsOffAPinGrabsItAndDoesNotOrbit) {
  // the chain at rest in inverse mode, a pin on its tip where the tip is
  const Model chain = test::load_bundled("chain10.model");
  const Pose rest(chain.skeleton);
  const OrbitCamera camera = window_camera(chain);
  const Vec3 p_body(0, 0, 0.2);
  const Vec3 p = point_world(rest, chain.skeleton.find_link("link10"), p_body);
  const Vec2 marker = world_to_pixel(camera, kWindow, p).pixel;
  const Vec2 press = whole(marker + Vec2(7, 0));
  const Vec2 release = press + Vec2(-60, 0);
  const std::optional<test::WindowStateFile> state =
      run("--model chain10 --mode ik --q 0,0,0,0,0,0,0,0,0,0 --pin link10:" + vec(p_body) + "=" +
              vec(p),
          "xdotool mousemove --window $WID " + test::xdotool_pixel(press) +
              "\nsleep 0.4\nxdotool mousedown 1\nsleep 0.3\n" + moves(press, release, 6) +
              "xdotool mouseup 1\nsleep 0.5\n");
  ASSERT_TRUE(state);
  const test::Json& st = state->json;
  // no orbit: the camera is still the default framing
  EXPECT_TRUE(st.at("camera").at("framed").get<bool>()) << state->text;
  EXPECT_NEAR(st.at("camera").at("yaw").get<double>(), camera.yaw, 1e-12);
  EXPECT_NEAR(st.at("camera").at("pitch").get<double>(), camera.pitch, 1e-12);
  // the pin was grabbed and its target dragged 60 pixels left, in the chain's plane of motion
  // (a planar mechanism: every axis along y) and under the cursor: 60 pixels left of the marker
  ASSERT_EQ(st.at("pins").size(), 1u) << state->text;
  EXPECT_EQ(st.at("selected_pin").get<double>(), 0);
  const Vec3 target = test::json_vec3(st.at("pins")[0].at("target"));
  EXPECT_NEAR(target.y, p.y, 1e-9);
  const Vec2 moved = world_to_pixel(camera, kWindow, target).pixel;
  EXPECT_NEAR(moved.x, marker.x - 60.0, 0.5);  // the press was rounded to a whole pixel
  EXPECT_NEAR(moved.y, marker.y, 0.5);
}

TEST_F(WindowPosing, ADragOfAJointsRingTurnsItByTheExpectedAngle) {
  // the arm at rest, held (inverse mode, no pins); the elbow's ring dragged 60 pixels up: half a
  // degree per pixel along the screen direction the forearm's tip moves in, which is up to within
  // the perspective's tilt
  const Model arm = test::load_bundled("arm2.model");
  const Pose rest(arm.skeleton);
  const OrbitCamera camera = window_camera(arm);
  const int elbow = arm.skeleton.find_joint("elbow");
  const Vec2 ring =
      whole(world_to_pixel(camera, kWindow, rest.world_from_body[elbow].translation).pixel);
  const Vec2 release = ring + Vec2(0, -60);
  const std::optional<test::WindowStateFile> state =
      run("--model arm2 --mode ik --q 0,0",
          "xdotool mousemove --window $WID " + test::xdotool_pixel(ring) +
              "\nsleep 0.4\nxdotool mousedown 1\nsleep 0.3\n" + moves(ring, release, 6) +
              "xdotool mouseup 1\nsleep 0.5\n");
  ASSERT_TRUE(state);
  const test::Json& st = state->json;
  EXPECT_EQ(st.at("selected_joint").get<std::string>(), "elbow") << state->text;
  EXPECT_TRUE(st.at("camera").at("framed").get<bool>()) << "the drag orbited the camera";
  EXPECT_TRUE(st.at("pins").size() == 0u) << "the drag pinned the arm";
  const std::vector<double> q = st.at("q").get<std::vector<double>>();
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[0], 0.0);
  const double expected = 60 * JointDrag::kRadiansPerPixel;  // 30 degrees
  EXPECT_NEAR(q[1], expected, 0.01 * expected) << "the elbow turned by " << q[1] << " rad";
  EXPECT_EQ(st.at("undo_depth").get<double>(), 1);  // one edit
}

TEST_F(WindowPosing, MMirrorsTheLeftSideOntoTheRight) {
  // the humanoid with its left arm and leg posed, the right side at rest; M, then the state
  const Model humanoid = test::load_bundled("humanoid.model");
  const Skeleton& s = humanoid.skeleton;
  std::vector<double> q(static_cast<std::size_t>(s.dof_count()), 0.0);
  auto set = [&](const char* joint, int c, double v) {
    q[static_cast<std::size_t>(s.dof_offset(s.find_joint(joint)) + c)] = v;
  };
  set("left_shoulder", 0, -0.6);  // forward
  set("left_shoulder", 1, -0.5);  // sideways
  set("left_elbow", 0, 0.9);
  set("left_hip", 0, -0.4);
  set("left_knee", 0, 0.7);
  std::string qs;
  for (double v : q) qs += (qs.empty() ? "" : ",") + format_number(v);
  const std::optional<test::WindowStateFile> state =
      run("--model humanoid --mode ik --q " + qs, "xdotool key m\nsleep 0.8\n");
  ASSERT_TRUE(state);
  const test::Json& st = state->json;
  EXPECT_NE(st.at("info").get<std::string>().find("mirrored"), std::string::npos) << state->text;
  const std::vector<double> after = st.at("q").get<std::vector<double>>();
  ASSERT_EQ(after.size(), q.size());
  Result<MirrorMap> map = make_mirror_map(s);
  ASSERT_TRUE(map.ok()) << map.error();
  for (const MirrorMap::Pair& p : map->pairs) {
    for (int c = 0; c < s.dof_count(p.left); ++c) {
      const double l = after[static_cast<std::size_t>(s.dof_offset(p.left) + c)];
      const double r = after[static_cast<std::size_t>(s.dof_offset(p.right) + c)];
      EXPECT_NEAR(std::abs(l), std::abs(r), 1e-9) << s.joint_name(p.left) << " " << c;
      EXPECT_EQ(l, q[static_cast<std::size_t>(s.dof_offset(p.left) + c)]);  // the left unchanged
    }
  }
  // the raised arm is raised on the right now: the mirrored sideways raise is positive there
  EXPECT_GT(after[static_cast<std::size_t>(s.dof_offset(s.find_joint("right_shoulder")) + 1)], 0.4);
  EXPECT_EQ(st.at("undo_depth").get<double>(), 1);
}

}  // namespace
}  // namespace marionette
