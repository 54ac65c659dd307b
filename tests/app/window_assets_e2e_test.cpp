// A meshed robot in the real posing window under Xvfb, driven by xdotool: its meshes are shown
// (the state file's skin), a key stored with K, and Ctrl+E writes the glTF beside the clip file.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "json.hpp"
#include "run_command.hpp"
#include "xvfb_driver.hpp"

namespace marionette {
namespace {

// The window tests' fixture (tests/app/xvfb_driver.hpp), its X servers numbered apart from the
// other window tests'.
class AssetsWindowEndToEnd : public test::XvfbWindowTest {
 protected:
  AssetsWindowEndToEnd() : XvfbWindowTest("window_assets", 600) {}
};

TEST_F(AssetsWindowEndToEnd, CtrlEWritesTheMeshedRobotAsGlbBesideTheClip) {
  const std::string clip = dir_ + "/arm.clip", glb = dir_ + "/arm.glb";
  const std::string state_path = dir_ + "/state.json";
  const std::string actions =
      "xdotool mousemove --window $WID 780 580\n"
      "xdotool windowfocus $WID\n"
      "sleep 0.5\n"
      "xdotool key k\nsleep 0.5\n"
      "xdotool key ctrl+e\n"
      // wait on the file, not on a fixed time (a loaded machine draws slowly)
      "for i in $(seq 1 100); do [ -s " +
      glb +
      " ] && break; sleep 0.1; done\nsleep 0.3\n"
      "xdotool key Escape\n";
  const test::CommandResult r =
      run_window("--model " + test::models_dir() + "/meshed_arm.urdf --mode ik --clip " + clip +
                     " --autosave-dir " + dir_ + "/autosave --state-out " + state_path,
                 actions);
  const std::string app_err = app_errors();
  ASSERT_NE(r.out.find("exit=0"), std::string::npos) << r.out << r.err << app_err;
  const std::optional<test::WindowStateFile> state = read_state(state_path);
  ASSERT_TRUE(state);
  EXPECT_TRUE(state->json.at("skin").get<bool>()) << "the meshes are shown";
  EXPECT_NE(state->json.at("info").get<std::string>().find("exported " + glb +
                                                           ": 10 joints, 15872 triangles, 1 keys"),
            std::string::npos)
      << state->text;
  // a .glb whose JSON names the robot's joints and has the one key
  std::ifstream in(glb, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(bytes.size(), 20u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  std::uint32_t json_length = 0;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  const auto doc = test::parse_json(bytes.substr(20, json_length));
  ASSERT_TRUE(doc.has_value());
  EXPECT_EQ((*doc).at("nodes").size(), 11u);  // 10 joints and the mesh
  EXPECT_EQ((*doc).at("nodes")[1].at("name").get<std::string>(), "panda_joint1");
}

}  // namespace
}  // namespace marionette
