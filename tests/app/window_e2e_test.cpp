// The real posing window under Xvfb, driven by xdotool as a user would drive it: number key,
// Space, a click on the chain and a drag; then its --state-out file, its screenshot, and
// `marionette render` of the same state.
#include <gtest/gtest.h>

#include <optional>

#include "json.hpp"
#include "marionette/formats/clip_file.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/media/image.hpp"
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
// Screen shots and renders of the same state: llvmpipe draws both, so they agree up to the
// panel's frame-time text.
constexpr int kPixelThreshold = 40;
constexpr double kMaxDifferingFraction = 0.01;
constexpr double kMaxMeanDifference = 1.5;

std::string vec(const Vec3& v) {
  return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
}

// Integer pixels, as the cursor reports them.
Vec2 whole(const Vec2& p) {
  return {std::round(p.x), std::round(p.y)};
}

// The window tests' fixture: a fresh Xvfb for each window (tests/app/xvfb_driver.hpp).
class WindowEndToEnd : public test::XvfbWindowTest {
 protected:
  WindowEndToEnd() : XvfbWindowTest("window", 0) {}
};

TEST_F(WindowEndToEnd, NumberKeySpaceClickAndDragPosesTheChain) {
  // where the chain's top link is on screen at rest, seen by the window's default camera
  const Model chain = test::load_bundled("chain10.model");
  const Skeleton& s = chain.skeleton;
  const Pose rest(s);
  const OrbitCamera camera = window_camera(chain);
  const int tip = s.find_link("link10");
  const Vec2 press =
      whole(world_to_pixel(camera, kWindow, point_world(rest, tip, {0, -0.0215, 0.12})).pixel);
  const PickHit grabbed = pick_pixel(s, rest, camera, kWindow, press);
  ASSERT_EQ(grabbed.link, tip) << "the test's press pixel misses the chain";
  const Vec2 release = press + Vec2(-120, 40);

  // 2: the chain; Space: inverse kinematics; R: the rest pose; then press on the tip and drag in
  // steps; wait for IK; click on empty space (nothing selected); move off the window (nothing
  // hovered); screenshot; Esc
  std::string drag;
  constexpr int kSteps = 8;
  for (int i = 1; i <= kSteps; ++i)
    drag += "xdotool mousemove --window $WID " +
            test::xdotool_pixel(whole(press + (release - press) * (i / double(kSteps)))) +
            "\nsleep 0.1\n";
  const std::string xshot = dir_ + "/x-screenshot.png";
  const bool have_import = test::have_program("import");
  const std::string actions =
      "xdotool mousemove --window $WID 780 580\n"
      "xdotool windowfocus $WID\n"
      "sleep 0.3\n"
      "xdotool key 2\nsleep 0.8\n"
      "xdotool key space\nsleep 0.4\n"
      "xdotool key r\nsleep 0.6\n"
      "xdotool mousemove --window $WID " +
      test::xdotool_pixel(press) +
      "\nsleep 0.4\n"
      "xdotool mousedown 1\nsleep 0.4\n" +
      drag +
      "xdotool mouseup 1\nsleep 3\n"
      // a click on empty space clears the selection (the pin), which `render` does not draw
      "xdotool mousemove --window $WID 780 580\nsleep 0.3\nxdotool click 1\nsleep 0.3\n"
      "xdotool mousemove 1015 760\nsleep 1\n" +
      (have_import ? "import -window $WID " + xshot + "\n" : std::string()) +
      "xdotool key Escape\n";
  const std::string state_path = dir_ + "/state.json";
  const std::string shot = dir_ + "/screenshot.png";
  const test::CommandResult r =
      run_window("--state-out " + state_path + " --screenshot-out " + shot, actions);
  const std::string app_err = app_errors();
  ASSERT_NE(r.out.find("exit=0"), std::string::npos) << r.out << r.err << app_err;
  EXPECT_EQ(app_err, "") << "the window reported errors";

  // the state file
  const std::optional<test::WindowStateFile> state = read_state(state_path);
  ASSERT_TRUE(state);
  const test::Json& st = state->json;
  EXPECT_EQ(st.at("mode").get<std::string>(), "ik");
  EXPECT_EQ(st.at("model").get<std::string>(), "chain10");
  EXPECT_EQ(st.at("gl_errors").get<double>(), 0);
  EXPECT_EQ(st.at("viewport").get<std::vector<double>>(), (std::vector<double>{800, 600}));
  ASSERT_EQ(st.at("pins").size(), 1u) << state->text;
  const test::Json& pin = st.at("pins").at(0);
  EXPECT_EQ(pin.at("link").get<std::string>(), "link10");
  EXPECT_LT(glm::length(test::json_vec3(pin.at("body_point")) - grabbed.p_body), 1e-9)
      << "the pin is not at the point under the press";

  // the chain is planar: the target moved in its plane of motion (y constant) through the
  // grabbed point, and sits under the release
  const Vec3 target = test::json_vec3(pin.at("target"));
  const Vec3 start = grabbed.p_world;
  EXPECT_NEAR(target.y, start.y, 1e-9);
  const Ray ray = pixel_ray(camera, kWindow, release);
  const Vec3 v = target - ray.origin;
  EXPECT_LT(glm::length(v - dot(v, ray.direction) * ray.direction), 1e-9);
  EXPECT_GT(glm::length(target - start), 0.2);

  // and the chain's tip followed it to within 1 mm (a reachable target), on screen under the
  // release; released, the pin is held again
  const Vec3 reached = test::json_vec3(pin.at("reached"));
  EXPECT_LE(glm::length(reached - target), 1e-3);
  EXPECT_LT(glm::length(world_to_pixel(camera, kWindow, reached).pixel - release), 3.0);
  EXPECT_TRUE(pin.at("held").get<bool>());
  const std::vector<double> q = st.at("q").get<std::vector<double>>();
  ASSERT_EQ(q.size(), 10u);
  EXPECT_GT(std::abs(q[0]) + std::abs(q[1]) + std::abs(q[2]), 0.05);

  // `marionette render` of the same state matches what the window showed
  std::string qs;
  for (double x : q) qs += (qs.empty() ? "" : ",") + format_number(x);
  const test::Json& c = st.at("camera");
  const std::string cam = format_number(c.at("yaw").get<double>()) + "," +
                          format_number(c.at("pitch").get<double>()) + "," +
                          format_number(c.at("distance").get<double>()) + "," +
                          vec(test::json_vec3(c.at("target")));
  const std::string rendered = dir_ + "/render.png";
  const test::CommandResult rr = test::run_command(
      test::marionette_exe() + " render --model " + st.at("model_file").get<std::string>() +
      " --q " + qs + " --mode ik --pin link10:" + vec(test::json_vec3(pin.at("body_point"))) + "=" +
      vec(target) + " --camera " + cam + " --size 800x600 --ui --out " + rendered);
  ASSERT_EQ(rr.exit_code, 0) << rr.err;
  Result<media::Image> from_render = media::read_png(rendered);
  ASSERT_TRUE(from_render.ok()) << from_render.error();
  std::vector<std::string> shots = {shot};
  if (have_import) shots.push_back(xshot);
  for (const std::string& path : shots) {
    Result<media::Image> from_window = media::read_png(path);
    ASSERT_TRUE(from_window.ok()) << from_window.error();
    const media::ImageDiff d = media::compare_images(*from_window, *from_render, kPixelThreshold);
    ASSERT_TRUE(d.same_size) << path << " is " << from_window->width << "x" << from_window->height;
    EXPECT_LE(d.fraction_over, kMaxDifferingFraction) << path << " vs " << rendered;
    EXPECT_LE(d.mean_abs, kMaxMeanDifference) << path << " vs " << rendered;
  }
}

// `shell` (a sh command line that ends by printing "exit=STATUS") under a fresh Xvfb.
test::CommandResult under_xvfb(const std::string& shell) {
  return test::run_command(
      "xvfb-run -a -s '-screen 0 1024x768x24 -noreset' bash -o pipefail -c \"" + shell +
      "; echo exit=\\$?\"");
}

TEST_F(WindowEndToEnd, AStateFileThatCannotBeWrittenExitsOne) {
  // one rule for every command (issue 17, item 13): a failure to write exits 1. A directory at
  // --state-out is found before the window opens; a full disk (the file size limit) when the state
  // is written on exit, and the old state file stays whole
  const std::string sub = dir_ + "/sub", state = dir_ + "/state.json";
  std::filesystem::create_directory(sub);
  ASSERT_TRUE(write_file_atomic(state, "the old state\n").ok());
  const test::CommandResult folder =
      under_xvfb(test::marionette_exe() + " window --model arm2 --frames 3 --state-out " + sub);
  EXPECT_NE(folder.out.find("exit=1"), std::string::npos) << folder.out << folder.err;
  EXPECT_NE(folder.err.find("marionette: --state-out: " + sub +
                            ": not a regular file (a directory), not replaced\n"),
            std::string::npos)
      << folder.err;
  EXPECT_TRUE(std::filesystem::is_empty(sub));
  const test::CommandResult full =
      under_xvfb("(trap '' XFSZ; ulimit -f 0; export MESA_SHADER_CACHE_DISABLE=true; exec " +
                 test::marionette_exe() + " window --model arm2 --frames 3 --autosave-dir " + dir_ +
                 "/autosave --state-out " + state + ") 2>&1 | cat");
  EXPECT_NE(full.out.find("marionette: " + state + ": write failed (File too large)"),
            std::string::npos)
      << full.out << full.err;
  EXPECT_NE(full.out.find("exit=1"), std::string::npos) << full.out << full.err;
  EXPECT_EQ(*read_file(state), "the old state\n");
  for (const auto& e : std::filesystem::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
}

TEST_F(WindowEndToEnd, RightClickRemovesAPinAndTheWindowQuitsCleanly) {
  // start on the chain in inverse mode with one pin where the tip is (no motion), right-click its
  // marker, and check the state file says it is gone
  const Model chain = test::load_bundled("chain10.model");
  const Pose rest(chain.skeleton);
  const OrbitCamera camera = window_camera(chain);
  const Vec3 p_body(0, 0, 0.2);
  const Vec3 p = point_world(rest, chain.skeleton.find_link("link10"), p_body);
  const Vec2 at = whole(world_to_pixel(camera, kWindow, p).pixel);
  const std::string state_path = dir_ + "/state.json";
  const test::CommandResult r =
      run_window("--model chain10 --mode ik --pin link10:" + vec(p_body) + "=" + vec(p) +
                     " --state-out " + state_path,
                 "xdotool mousemove --window $WID " + test::xdotool_pixel(at) +
                     "\nsleep 0.4\nxdotool click 3\nsleep 0.8\n"
                     "xdotool windowfocus $WID\nxdotool key Escape\n");
  ASSERT_NE(r.out.find("exit=0"), std::string::npos) << r.out << r.err;
  const std::optional<test::WindowStateFile> state = read_state(state_path);
  ASSERT_TRUE(state);
  EXPECT_EQ(state->json.at("mode").get<std::string>(), "ik");
  EXPECT_EQ(state->json.at("pins").size(), 0u) << state->text;
  EXPECT_GT(state->json.at("frames").get<double>(), 3);
}

TEST_F(WindowEndToEnd, KeysStoredWithKPlayBackInterpolatedWithP) {
  // the chain at rest: K stores key 1 at 0 s (the playhead moves on by --key-step), a drag of
  // its tip poses it, K stores key 2 at 4 s, P plays from 0 s; on exit the pose must be the clip
  // sampled at the playhead, strictly between the two keys; Ctrl+S saved the clip
  const Model chain = test::load_bundled("chain10.model");
  const Skeleton& s = chain.skeleton;
  const Pose rest(s);
  const OrbitCamera camera = window_camera(chain);
  const int tip = s.find_link("link10");
  const Vec2 press =
      whole(world_to_pixel(camera, kWindow, point_world(rest, tip, {0, -0.0215, 0.12})).pixel);
  ASSERT_EQ(pick_pixel(s, rest, camera, kWindow, press).link, tip);
  const Vec2 release = press + Vec2(-120, 40);
  std::string drag;
  constexpr int kSteps = 6;
  for (int i = 1; i <= kSteps; ++i)
    drag += "xdotool mousemove --window $WID " +
            test::xdotool_pixel(whole(press + (release - press) * (i / double(kSteps)))) +
            "\nsleep 0.1\n";
  const std::string actions =
      "xdotool mousemove --window $WID 780 580\n"
      "xdotool windowfocus $WID\n"
      "sleep 0.3\n"
      "xdotool key r\nsleep 0.5\n"
      "xdotool key k\nsleep 0.4\n"
      "xdotool mousemove --window $WID " +
      test::xdotool_pixel(press) + "\nsleep 0.4\nxdotool mousedown 1\nsleep 0.3\n" + drag +
      "xdotool mouseup 1\nsleep 2\n"
      "xdotool mousemove --window $WID 780 580\nsleep 0.3\n"
      "xdotool key k\nsleep 0.4\n"
      "xdotool key ctrl+s\nsleep 0.4\n"
      "xdotool key p\nsleep 1.5\n"
      "xdotool key Escape\n";
  const std::string state_path = dir_ + "/state.json";
  const std::string clip_path = dir_ + "/chain.clip";
  const test::CommandResult r =
      run_window("--model chain10 --mode ik --key-step 4 --clip " + clip_path + " --autosave-dir " +
                     dir_ + "/autosave --state-out " + state_path,
                 actions);
  const std::string app_err = app_errors();
  ASSERT_NE(r.out.find("exit=0"), std::string::npos) << r.out << r.err << app_err;
  EXPECT_EQ(app_err, "");

  const std::optional<test::WindowStateFile> state = read_state(state_path);
  ASSERT_TRUE(state);
  const test::Json& st = state->json;
  const test::Json& keys = st.at("clip").at("keys");
  ASSERT_EQ(keys.size(), 2u) << state->text;
  EXPECT_EQ(keys[0].at("time").get<double>(), 0.0);
  EXPECT_EQ(keys[1].at("time").get<double>(), 4.0);
  EXPECT_TRUE(st.at("playing").get<bool>()) << state->text;
  const std::vector<double> a = keys[0].at("q").get<std::vector<double>>(),
                            b = keys[1].at("q").get<std::vector<double>>();
  ASSERT_EQ(a.size(), 10u);
  ASSERT_EQ(b.size(), 10u);
  // the drag made the two keys differ
  double apart = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) apart = std::max(apart, std::abs(b[k] - a[k]));
  ASSERT_GT(apart, 0.05) << "the drag did not pose the chain";
  // the pose is the clip at the playhead, between the keys (chain10's joints interpolate linearly)
  const double t = st.at("playhead").get<double>();
  EXPECT_GT(t, 0.2);
  EXPECT_LT(t, 3.8);
  const std::vector<double> q = st.at("q").get<std::vector<double>>();
  ASSERT_EQ(q.size(), 10u);
  double from_a = 0.0, from_b = 0.0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    EXPECT_NEAR(q[k], a[k] + (t / 4.0) * (b[k] - a[k]), 1e-6) << "DOF " << k;
    from_a = std::max(from_a, std::abs(q[k] - a[k]));
    from_b = std::max(from_b, std::abs(q[k] - b[k]));
  }
  EXPECT_GT(from_a, 0.05 * apart);
  EXPECT_GT(from_b, 0.05 * apart);

  // Ctrl+S wrote the clip, so nothing was left to autosave
  Result<Clip> saved = load_clip_file(clip_path, &s);
  ASSERT_TRUE(saved.ok()) << saved.error();
  EXPECT_EQ(saved->keys.size(), 2u);
  EXPECT_FALSE(st.at("clip").at("modified").get<bool>());
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/autosave/chain10.clip"));
}

TEST_F(WindowEndToEnd, CtrlZUndoesKeysCtrlShiftZRedoesAndAFailedLoadChangesNothing) {
  // three keys with K, two undone with Ctrl+Z, one redone with Ctrl+Shift+Z; then Ctrl+O of a
  // clip file that does not exist: the clip stays and the status line says why
  const std::string state_path = dir_ + "/state.json";
  const test::CommandResult r =
      run_window("--model chain10 --mode ik --clip " + dir_ + "/missing.clip --autosave-dir " +
                     dir_ + "/autosave --state-out " + state_path,
                 "xdotool mousemove --window $WID 780 580\nxdotool windowfocus $WID\nsleep 0.3\n"
                 "xdotool key k\nsleep 0.2\nxdotool key k\nsleep 0.2\nxdotool key k\nsleep 0.2\n"
                 "xdotool key ctrl+z\nsleep 0.2\nxdotool key ctrl+z\nsleep 0.2\n"
                 "xdotool key ctrl+shift+z\nsleep 0.2\nxdotool key ctrl+o\nsleep 0.3\n"
                 "xdotool key Escape\n");
  ASSERT_NE(r.out.find("exit=0"), std::string::npos) << r.out << r.err;
  const std::optional<test::WindowStateFile> state = read_state(state_path);
  ASSERT_TRUE(state);
  const test::Json& st = state->json;
  EXPECT_EQ(st.at("clip").at("keys").size(), 2u) << state->text;
  EXPECT_EQ(st.at("redo_depth").get<double>(), 1) << state->text;
  EXPECT_NE(st.at("status").get<std::string>().find("missing.clip"), std::string::npos)
      << state->text;
  // the unsaved clip went to the recovery file on exit
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/autosave/chain10.clip"));
}

}  // namespace
}  // namespace marionette
