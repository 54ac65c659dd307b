// glTF files checked by tools no one here wrote (installed by tests/tools/install_test_tools.sh
// into the build folder at pinned versions): every export passes the Khronos validator with no
// errors, and pygltflib + numpy (tests/tools/gltf_read.py) read every joint back where
// Marionette's FK puts it at every key, within 1e-5 m; an imported glTF skin, posed by Marionette,
// is where the glTF spec's skinning puts it. Without the tools the tests are skipped, and fail
// under CI=true.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "environment_skip.hpp"
#include "json.hpp"
#include "marionette/formats/clip_file.hpp"
#include "marionette/formats/gltf_export.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/kinematics/pose.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

namespace fs = std::filesystem;

const fs::path kTools = MARIONETTE_TEST_TOOLS_DIR;
const std::string kScripts = std::string(MARIONETTE_SOURCE_DIR) + "/tests/tools/";
constexpr double kJointTolerance = 1e-5;  // metres: the bar; glTF stores floats

#define REQUIRE_TOOLS()                                                             \
  do {                                                                              \
    if (!fs::exists(kTools / "node/node_modules/gltf-validator") ||                 \
        !fs::exists(kTools / "venv/bin/python")) {                                  \
      const char* ci = std::getenv("CI");                                           \
      if (ci && std::string(ci) == "true")                                          \
        FAIL() << "the glTF test tools are not in " << kTools                       \
               << " (tests/tools/install_test_tools.sh failed; see its log there)"; \
      MARIONETTE_SKIP() << "the glTF test tools are not installed in " << kTools;   \
    }                                                                               \
  } while (0)

test::Json run_json(const std::string& command) {
  const test::CommandResult r = test::run_command(command);
  EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.err;
  const auto json = test::parse_json(r.out);
  EXPECT_TRUE(json.has_value()) << command << "\n" << r.out << r.err;
  return json ? *json : test::Json{};
}

void expect_valid(const fs::path& file) {
  const test::Json report = run_json("node " + kScripts + "gltf_validate.js " +
                                     (kTools / "node/node_modules").string() + " " + file.string());
  EXPECT_EQ(report.at("errors").get<double>(), 0.0)
      << file << ": "
      << (report.at("messages").size() ? report.at("messages")[0].get<std::string>() : "");
  EXPECT_EQ(report.at("warnings").get<double>(), 0.0)
      << file << ": "
      << (report.at("messages").size() ? report.at("messages")[0].get<std::string>() : "");
}

Vec3 to_gltf(const Vec3& p) {
  return {p.x, p.z, -p.y};
}

// The model and clip the CLI exports, written with `marionette export-gltf`, validated, read back.
void check_export(const std::string& model_arg, const std::string& extra, const std::string& ext) {
  const std::string path =
      model_arg.find('/') == std::string::npos ? test::models_dir() + "/" + model_arg : model_arg;
  const fs::path dir = test::make_temp_dir("gltf_tools");
  const fs::path out = dir / ("out" + ext);
  const test::CommandResult r = test::run_command(test::marionette_exe() + " export-gltf --model " +
                                                  path + " " + extra + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid(out);

  // the same model and clip here, and FK at each key the file holds
  LoadOptions options;
  if (const std::size_t at = extra.find("--animation "); at != std::string::npos)
    options.animation = extra.substr(at + 12, extra.find(' ', at + 12) - at - 12);
  Result<Model> m = load_model(path, options);
  ASSERT_TRUE(m.ok()) << m.error();
  const std::optional<Clip> clip = model_motion_clip(*m);
  ASSERT_TRUE(clip.has_value());
  const test::Json back = run_json((kTools / "venv/bin/python").string() + " " + kScripts +
                                   "gltf_read.py joints " + out.string());
  const Skeleton& s = m->skeleton;
  ASSERT_EQ(back.at("joints").size(), static_cast<std::size_t>(s.joint_count()));
  const double shift = clip->start_time() < 0.0 ? -clip->start_time() : 0.0;
  Pose pose(s);
  std::size_t keys_checked = 0;
  for (std::size_t k = 0; k < back.at("times").size(); ++k) {
    const double t = back.at("times")[k].get<double>() - shift;
    // at a key of the clip its own q (a looping clip sampled at its end gives its start)
    pose.q.clear();
    for (const ClipKey& key : clip->keys)
      if (std::abs(key.time - t) < 1e-6) pose.q = key.q;
    if (pose.q.empty()) sample_clip(s, *clip, t, pose.q);
    forward_kinematics(s, pose);
    for (int j = 0; j < s.joint_count(); ++j) {
      ASSERT_EQ(back.at("joints")[static_cast<std::size_t>(j)].get<std::string>(), s.joint_name(j));
      const std::vector<double> p =
          back.at("positions")[k][static_cast<std::size_t>(j)].get<std::vector<double>>();
      const Vec3 ours = to_gltf(pose.world_from_body[static_cast<std::size_t>(j)].translation);
      ASSERT_LT(norm(Vec3(p[0], p[1], p[2]) - ours), kJointTolerance)
          << model_arg << " joint " << s.joint_name(j) << " at " << t << " s";
    }
    ++keys_checked;
  }
  EXPECT_GE(keys_checked, clip->keys.size());
}

TEST(GltfTools, BundledCharactersPassTheValidatorAndReadBackAtEveryKey) {
  REQUIRE_TOOLS();
  for (const char* model : {"arm2.model", "chain10.model", "telescope.model", "bug.model",
                            "humanoid.model", "hand.model", "panda_like.urdf", "ur5_like.urdf"})
    check_export(model, "", ".glb");
  check_export("meshed_arm.urdf", "", ".gltf");  // its meshes, and the .gltf form
}

TEST(GltfTools, ImportedCharactersPassTheValidatorAndReadBackAtEveryKey) {
  REQUIRE_TOOLS();
  const std::string models = "/usr/share/assimp/models/";
  if (!fs::exists(models + "glTF2/simple_skin/simple_skin.gltf"))
    MARIONETTE_SKIP() << "no assimp-testmodels";
  check_export(models + "glTF2/simple_skin/simple_skin.gltf", "", ".glb");
  check_export(models + "FBX/animation_with_skeleton.fbx", "", ".glb");
  check_export(models + "X/Testwuson.X", "--animation Wuson_Walk", ".gltf");
}

TEST(GltfTools, ImportedSkinIsWhereTheGltfSpecPutsIt) {
  REQUIRE_TOOLS();
  const std::string file = "/usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf";
  if (!fs::exists(file)) MARIONETTE_SKIP() << "no assimp-testmodels";
  Result<Model> m = load_model(file);
  ASSERT_TRUE(m.ok()) << m.error();
  for (const ClipKey& key : m->clip->keys) {
    Pose pose(m->skeleton);
    pose.q = key.q;
    forward_kinematics(m->skeleton, pose);
    std::vector<Rigid> bones;
    skin_bone_transforms(m->skeleton, pose, bones);
    std::vector<Vec3> ours;
    skin_vertices(*m->mesh, bones, ours);
    const test::Json theirs =
        run_json((kTools / "venv/bin/python").string() + " " + kScripts + "gltf_read.py skin " +
                 file + " " + std::to_string(key.time));
    ASSERT_EQ(theirs.at("positions").size(), ours.size());
    for (std::size_t v = 0; v < ours.size(); ++v) {
      const std::vector<double> p = theirs.at("positions")[v].get<std::vector<double>>();
      EXPECT_LT(norm(Vec3(p[0], p[1], p[2]) - to_gltf(ours[v])), 1e-6)
          << "vertex " << v << " at " << key.time << " s";
    }
  }
}

}  // namespace
}  // namespace marionette
