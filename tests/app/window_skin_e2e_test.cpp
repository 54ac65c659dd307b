// The skin in the real posing window under Xvfb, driven by xdotool: S shows the skinned hand, and
// a press and drag on a finger's skin pins that finger and bends it (the --state-out file says
// which link was pinned and how q changed).
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "json_reader.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/motion/skin.hpp"
#include "marionette/session/framing.hpp"
#include "marionette/view/skin_picking.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kWindow{800, 600};  // the window's default size

bool have(const char* program) {
  return test::run_command(std::string("command -v ") + program).exit_code == 0;
}

std::string pixel(const Vec2& p) {
  return std::to_string(static_cast<int>(p.x)) + " " + std::to_string(static_cast<int>(p.y));
}

Vec3 to_vec(const test::JsonValue& v) {
  const std::vector<double> n = v.numbers();
  return {n.at(0), n.at(1), n.at(2)};
}

class SkinWindowEndToEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have("xvfb-run") || !have("xdotool"))
      GTEST_SKIP() << "xvfb-run or xdotool is not installed (apt-get install xvfb xauth xdotool): "
                      "the real-window tests need them";
    dir_ = test::make_temp_dir("window_skin");
  }
  void TearDown() override {
    if (!dir_.empty() && !HasFailure()) std::filesystem::remove_all(dir_);
  }

  // Runs `actions` (xdotool lines, $WID is the window) against a marionette window started with
  // `args`, under a fresh Xvfb (as tests/app/window_e2e_test.cpp does).
  test::CommandResult run_window(const std::string& args, const std::string& actions) {
    const std::string script = dir_ + "/drive.sh";
    std::ofstream(script)
        << "#!/bin/sh\n"
           "for i in $(seq 1 100); do\n"
           "  xdotool getdisplaygeometry >/dev/null 2>&1 && break\n"
           "  sleep 0.1\n"
           "done\n"
        << test::marionette_exe() << " window " << args << " >" << dir_ << "/app.out 2>" << dir_
        << "/app.err &\n"
        << "PID=$!\n"
           "WID=''\n"
           "for i in $(seq 1 600); do\n"
           "  WID=$(xdotool search --name '^Marionette' 2>/dev/null | head -n 1)\n"
           "  [ -n \"$WID\" ] && break\n"
           "  kill -0 $PID 2>/dev/null || { echo 'the window died:'; cat "
        << dir_
        << "/app.err; exit 3; }\n"
           "  sleep 0.1\n"
           "done\n"
           "[ -n \"$WID\" ] || { kill $PID; echo 'no window'; exit 4; }\n"
           "sleep 1.5\n"
        << actions
        << "wait $PID\n"
           "echo \"exit=$?\"\n";
    const int server = 100 + static_cast<int>((getpid() + 400) % 800);
    return test::run_command("xvfb-run -a -n " + std::to_string(server) +
                             " -s '-screen 0 1024x768x24 -noreset' sh " + script);
  }

  std::string dir_;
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
  const OrbitCamera camera = default_camera(hand, kWindow);

  // the press: on the ring finger's middle phalanx, where its skin faces the camera
  const int finger = s.find_link("ring_middle_phalanx");
  Vec2 press(0.0);
  PickHit grabbed;
  double best = 0.0;
  for (std::size_t v = 0; v < skin->vertex_count(); ++v) {
    if (skin->bones[v][0] != finger || skin->weights[v][0] < 0.9) continue;
    const double facing = dot(n[v], glm::normalize(camera.eye() - p[v]));
    if (facing <= best) continue;
    const Vec2 at = glm::round(world_to_pixel(camera, kWindow, p[v]).pixel);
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
            pixel(glm::round(press + (release - press) * (i / double(kSteps)))) + "\nsleep 0.1\n";
  std::string q0;
  for (int k = 0; k < s.dof_count(); ++k) q0 += k ? ",0" : "0";
  const std::string actions =
      "xdotool mousemove --window $WID 780 580\n"
      "xdotool windowfocus $WID\n"
      "sleep 0.3\n"
      "xdotool key s\nsleep 2\n"
      "xdotool mousemove --window $WID " +
      pixel(press) +
      "\nsleep 0.4\n"
      "xdotool mousedown 1\nsleep 0.4\n" +
      drag +
      "xdotool mouseup 1\nsleep 3\n"
      "xdotool mousemove 1015 760\nsleep 0.5\n"
      "xdotool key Escape\n";
  const std::string state_path = dir_ + "/state.json";
  const test::CommandResult r =
      run_window("--model hand --mode ik --q " + q0 + " --state-out " + state_path, actions);
  const std::string app_err =
      read_file(dir_ + "/app.err").ok() ? *read_file(dir_ + "/app.err") : "";
  ASSERT_NE(r.out.find("exit=0"), std::string::npos) << r.out << r.err << app_err;
  EXPECT_EQ(app_err, "") << "the window reported errors";

  Result<std::string> text = read_file(state_path);
  ASSERT_TRUE(text.ok()) << text.error();
  const auto doc = test::parse_json(*text);
  ASSERT_TRUE(doc.has_value()) << *text;
  const test::JsonValue& st = *doc;
  EXPECT_TRUE(st["skin"].boolean) << "S did not show the skin";
  EXPECT_EQ(st["gl_errors"].number, 0);
  ASSERT_EQ(st["pins"].size(), 1u) << *text;
  const test::JsonValue& pin = st["pins"][0];
  EXPECT_EQ(pin["link"].string, "ring_middle_phalanx") << "the pin is not on the clicked finger";
  EXPECT_LT(glm::length(to_vec(pin["body_point"]) - grabbed.p_body), 1e-6)
      << "the pin is not at the skin point under the press";

  // the ring finger bent toward the palm; the other fingers stayed (nearly) where they were
  const std::vector<double> q = st["q"].numbers();
  ASSERT_EQ(q.size(), static_cast<std::size_t>(s.dof_count()));
  auto flexion = [&](const char* f) {
    double sum = 0.0;
    for (const char* j : {"_base", "_middle"})
      sum += q[static_cast<std::size_t>(s.dof_offset(s.find_joint(std::string(f) + j)))];
    return sum;
  };
  EXPECT_GT(flexion("ring"), 0.15) << *text;
  for (const char* other : {"index", "middle", "little"})
    EXPECT_LT(std::abs(flexion(other)), 0.02) << other << "\n" << *text;
  const Vec3 reached = to_vec(pin["reached"]), target = to_vec(pin["target"]);
  EXPECT_LT(glm::length(reached - target), 0.01) << "the finger did not follow the drag";
  EXPECT_GT(glm::length(target - grabbed.p_world), 0.01);
}

}  // namespace
}  // namespace marionette
