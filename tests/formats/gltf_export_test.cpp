// glTF 2.0 export (gltf_export.hpp): the document's layout, the .glb container, and the file read
// back by assimp (an independent reader) giving every joint where Marionette's FK puts it at
// every key.
#include "marionette/formats/gltf_export.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <map>

#include "json.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/kinematics/pose.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

JointDesc fixed_root() {
  JointDesc root;
  root.name = "root";
  root.type = JointType::kFixed;
  return root;
}

// A joint's world position read back against FK: glTF stores floats.
constexpr double kFloatTolerance = 1e-5;  // metres

std::string export_text(const Model& m, const Clip* clip, bool binary,
                        GltfSummary* summary = nullptr) {
  GltfExport what;
  what.model = &m;
  what.mesh = m.mesh.get();
  what.clip = clip;
  Result<std::string> text = format_gltf(what, binary, summary);
  EXPECT_TRUE(text.ok()) << text.error();
  return text.ok() ? *text : std::string();
}

TEST(GltfExport, NodesSkinMeshAndOneChannelPerMotion) {
  const Model m = test::load_bundled("telescope.model");  // revolute and prismatic joints
  const std::optional<Clip> clip = model_motion_clip(m);
  ASSERT_TRUE(clip.has_value());
  GltfSummary summary;
  const auto doc = test::parse_json(export_text(m, &*clip, false, &summary));
  ASSERT_TRUE(doc.has_value());
  const Skeleton& s = m.skeleton;
  EXPECT_EQ((*doc).at("asset").at("version").get<std::string>(), "2.0");
  // one node per joint, named as it, plus the mesh's; the scene holds the root and the mesh
  ASSERT_EQ((*doc).at("nodes").size(), static_cast<std::size_t>(s.joint_count() + 1));
  for (int j = 0; j < s.joint_count(); ++j) {
    const test::Json& node = (*doc).at("nodes")[static_cast<std::size_t>(j)];
    EXPECT_EQ(node.at("name").get<std::string>(), s.joint_name(j));
    EXPECT_FALSE(node.contains("rotation"));  // rest frames are world-aligned
    const std::vector<double> t = node.at("translation").get<std::vector<double>>();
    const Vec3 o = s.offset_in_parent(j);
    EXPECT_EQ(t, (std::vector<double>{o.x, o.z, -o.y})) << "z-up to y-up";
  }
  EXPECT_EQ((*doc).at("skins")[0].at("joints").size(), static_cast<std::size_t>(s.joint_count()));
  // channels: rotation for revolute, spherical, free; translation for prismatic and free
  std::map<std::string, int> paths;
  for (const test::Json& c : (*doc).at("animations")[0].at("channels"))
    ++paths[c["target"]["path"].get<std::string>()];
  int rotations = 0, translations = 0;
  for (int j = 0; j < s.joint_count(); ++j) {
    const JointType t = s.joint_type(j);
    rotations += t == JointType::kRevolute || t == JointType::kSpherical || t == JointType::kFree;
    translations += t == JointType::kPrismatic || t == JointType::kFree;
  }
  EXPECT_EQ(paths["rotation"], rotations);
  EXPECT_EQ(paths["translation"], translations);
  EXPECT_GT(translations, 0);
  // POSITION carries its bounds (the spec requires them); the buffer is a data: URI
  const int position = static_cast<int>(
      (*doc).at("meshes")[0].at("primitives")[0].at("attributes").at("POSITION").get<double>());
  EXPECT_TRUE((*doc).at("accessors")[static_cast<std::size_t>(position)].contains("min"));
  EXPECT_EQ((*doc).at("buffers")[0].at("uri").get<std::string>().rfind(
                "data:application/octet-stream;base64,", 0),
            0u);
  EXPECT_EQ(summary.keys, static_cast<int>(clip->keys.size()));
}

TEST(GltfExport, GlbContainer) {
  const Model m = test::load_bundled("arm2.model");
  const std::string glb = export_text(m, nullptr, true);
  ASSERT_GE(glb.size(), 28u);
  std::uint32_t header[5];
  std::memcpy(header, glb.data(), sizeof header);
  EXPECT_EQ(header[0], 0x46546C67u);  // "glTF"
  EXPECT_EQ(header[1], 2u);
  EXPECT_EQ(header[2], glb.size());
  EXPECT_EQ(header[3] % 4, 0u);       // the JSON chunk, padded
  EXPECT_EQ(header[4], 0x4E4F534Au);  // "JSON"
  const auto json = test::parse_json(glb.substr(20, header[3]));
  ASSERT_TRUE(json.has_value());
  EXPECT_FALSE((*json).at("buffers")[0].contains("uri"));  // the BIN chunk holds it
  std::uint32_t bin[2];
  std::memcpy(bin, glb.data() + 20 + header[3], sizeof bin);
  EXPECT_EQ(bin[1], 0x004E4942u);  // "BIN"
  EXPECT_EQ(bin[0], static_cast<std::uint32_t>(
                        (*json).at("buffers")[0].at("byteLength").get<double>() + 3) /
                        4 * 4);
  EXPECT_FALSE((*json).contains("animations"));  // no clip given
}

// Every joint's world position at every key, from a file read back by assimp (through Marionette's
// importer: the joints it finds are the file's nodes), against FK of the model that was written.
void expect_round_trip(const std::string& name) {
  const Model m = test::load_bundled(name);
  const std::optional<Clip> clip = model_motion_clip(m);
  ASSERT_TRUE(clip.has_value()) << name;
  const std::string dir = test::make_temp_dir("gltf_round_trip");
  const std::string path = dir + "/" + std::filesystem::path(name).stem().string() + ".glb";
  GltfExport what;
  what.model = &m;
  what.mesh = m.mesh.get();
  what.clip = &*clip;
  const Result<GltfSummary> saved = save_gltf(what, path);
  ASSERT_TRUE(saved.ok()) << saved.error();
  const Result<Model> back = load_model(path);
  ASSERT_TRUE(back.ok()) << back.error();
  ASSERT_TRUE(back->clip.has_value());
  const Skeleton& a = m.skeleton;
  const Skeleton& b = back->skeleton;
  Pose pa(a), pb(b);
  int compared = 0;
  for (const ClipKey& key : clip->keys) {
    sample_clip(a, *clip, key.time, pa.q);
    forward_kinematics(a, pa);
    sample_clip(b, *back->clip, key.time, pb.q);
    forward_kinematics(b, pb);
    for (int j = 0; j < a.joint_count(); ++j) {
      const int k = b.find_joint(a.joint_name(j));
      if (k < 0) continue;  // a joint no vertex weighs: not a bone of the file
      EXPECT_LT(norm(pa.world_from_body[j].translation - pb.world_from_body[k].translation),
                kFloatTolerance)
          << name << " joint " << a.joint_name(j) << " at " << key.time << " s";
      ++compared;
    }
  }
  EXPECT_GT(compared, a.joint_count());
}

TEST(GltfExport, ReadBackByAssimpEveryJointWhereFkPutsItAtEveryKey) {
  // (not the telescope: imported joints only rotate, so its slides come back as bind offsets)
  for (const char* name : {"arm2.model", "chain10.model", "bug.model", "meshed_arm.urdf"})
    expect_round_trip(name);
}

TEST(GltfExport, KeysAreShiftedToStartAtZeroAndBigTurnsGetKeysBetween) {
  const Model m = test::load_bundled("arm2.model");
  Clip clip = make_clip(m.skeleton);
  set_key(clip, -1.0, {0.0, 0.0});
  set_key(clip, 1.0, {2.5, 0.0});  // 2.5 rad in one step: three keys' worth
  GltfSummary summary;
  const auto doc = test::parse_json(export_text(m, &clip, false, &summary));
  ASSERT_TRUE(doc.has_value());
  EXPECT_EQ(summary.time_shift, 1.0);
  EXPECT_EQ(summary.keys, 4);  // ceil(2.5 / kMaxTurnPerKey) = 3 intervals
  const int input =
      static_cast<int>((*doc).at("animations")[0].at("samplers")[0].at("input").get<double>());
  const test::Json& times = (*doc).at("accessors")[static_cast<std::size_t>(input)];
  EXPECT_EQ(times.at("min").get<std::vector<double>>(), std::vector<double>{0.0});
  EXPECT_EQ(times.at("max").get<std::vector<double>>(), std::vector<double>{2.0});
}

TEST(GltfExport, RefusesWhatItCannotWrite) {
  const Model m = test::load_bundled("arm2.model");
  Clip wrong = make_clip(test::load_bundled("chain10.model").skeleton);
  set_key(wrong, 0.0, std::vector<double>(wrong.dof_names.size(), 0.0));
  GltfExport what;
  what.model = &m;
  what.clip = &wrong;
  const Result<std::string> r = format_gltf(what, true);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("DOF"), std::string::npos) << r.error();
  // a skeleton without shapes or mesh has nothing to draw
  const Model bare(Skeleton::create("bare", {fixed_root()}).value());
  what.model = &bare;
  what.clip = nullptr;
  EXPECT_EQ(format_gltf(what, true).error(),
            "glTF export: the model has no shapes and no mesh to write");
  // a failed write leaves no file
  what.model = &m;
  const Result<GltfSummary> saved = save_gltf(what, "/nonexistent/dir/x.glb");
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().find("/nonexistent/dir/x.glb"), std::string::npos) << saved.error();
}

}  // namespace
}  // namespace marionette
