// Skinned characters from files made elsewhere (character_import.hpp), on Debian's
// assimp-testmodels: the skeleton at the bind pose, the file's own skinning reproduced at every
// animation key (against a reference computed here straight from assimp's scene), units and up
// axes, every animation a clip, and bad files refused in one line.
#include "marionette/formats/character_import.hpp"
#include "environment_skip.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>

#include <functional>
#include <map>

#include "marionette/formats/model_file.hpp"
#include "marionette/kinematics/pose.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

JointDesc fixed_root() {
  JointDesc root;
  root.name = "root";
  root.type = JointType::kFixed;
  return root;
}

const std::string kModels = "/usr/share/assimp/models/";

// The test models are a Debian package (assimp-testmodels); ./dev test installs it.
#define REQUIRE_TEST_MODELS()                                                               \
  do {                                                                                      \
    if (!std::filesystem::exists(kModels + "glTF2/simple_skin/simple_skin.gltf")) {         \
      if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true")              \
        FAIL() << "assimp-testmodels is not installed (apt-get install assimp-testmodels)"; \
      MARIONETTE_SKIP() << "assimp-testmodels is not installed";                            \
    }                                                                                       \
  } while (0)

Model load(const std::string& file, const LoadOptions& options = {}) {
  Result<Model> m = load_model(kModels + file, options);
  if (!m) {
    ADD_FAILURE() << m.error();
    return Model(Skeleton::create("empty", {fixed_root()}).value());
  }
  return std::move(m).value();
}

// The skinned vertices of a model's own mesh at a key of its clip (the key's q: sampling a looping
// clip at its last key's time would give its first key).
std::vector<Vec3> marionette_skin_at(const Model& m, const ClipKey& key) {
  Pose pose(m.skeleton);
  pose.q = key.q;
  forward_kinematics(m.skeleton, pose);
  std::vector<Rigid> bones;
  skin_bone_transforms(m.skeleton, pose, bones);
  std::vector<Vec3> out;
  skin_vertices(*m.mesh, bones, out);
  return out;
}

// The file's own skinning, from assimp's scene alone: every mesh (nodes depth first, as the
// importer takes them), each vertex sum_b w_b W_b(tick) offset_b p / sum_b w_b, W_b the bone node's
// world transform with the animation's channels at `tick` (linear / slerp between keys), then
// `to_world` (the conversion the file's units and axes call for). Vertices with more than four
// influences, or weights on bones that are no node, are left out (nullopt).
struct Reference {
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  explicit Reference(const std::string& file) {
    scene =
        importer.ReadFile(kModels + file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                              aiProcess_GenSmoothNormals | aiProcess_SortByPType);
  }
  aiMatrix4x4 local(const aiNode* n, const aiAnimation* a, double tick) const {
    for (unsigned c = 0; a && c < a->mNumChannels; ++c) {
      const aiNodeAnim* ch = a->mChannels[c];
      if (ch->mNodeName != n->mName) continue;
      aiVector3D s, p;
      aiQuaternion r;
      n->mTransformation.Decompose(s, r, p);
      const auto vec = [&](const aiVectorKey* k, unsigned count, aiVector3D& out) {
        if (!count) return;
        unsigned i = 0;
        while (i + 1 < count && k[i + 1].mTime <= tick) ++i;
        if (i + 1 == count || tick <= k[i].mTime) {
          out = k[i].mValue;
          return;
        }
        const double f = (tick - k[i].mTime) / (k[i + 1].mTime - k[i].mTime);
        out = k[i].mValue + static_cast<ai_real>(f) * (k[i + 1].mValue - k[i].mValue);
      };
      vec(ch->mPositionKeys, ch->mNumPositionKeys, p);
      vec(ch->mScalingKeys, ch->mNumScalingKeys, s);
      if (ch->mNumRotationKeys) {
        const aiQuatKey* k = ch->mRotationKeys;
        unsigned i = 0;
        while (i + 1 < ch->mNumRotationKeys && k[i + 1].mTime <= tick) ++i;
        if (i + 1 == ch->mNumRotationKeys || tick <= k[i].mTime) {
          r = k[i].mValue;
        } else {
          const double f = (tick - k[i].mTime) / (k[i + 1].mTime - k[i].mTime);
          aiQuaternion::Interpolate(r, k[i].mValue, k[i + 1].mValue, static_cast<ai_real>(f));
        }
      }
      return aiMatrix4x4(s, r.Normalize(), p);
    }
    return n->mTransformation;
  }
  aiMatrix4x4 world(const aiNode* n, const aiAnimation* a, double tick) const {
    return n->mParent ? world(n->mParent, a, tick) * local(n, a, tick) : local(n, a, tick);
  }
  // (every_vertex: those with more than four influences too)
  std::vector<std::optional<Vec3>> skin(const aiAnimation* a, double tick,
                                        const std::function<Vec3(const aiVector3D&)>& to_world,
                                        bool every_vertex = false) const {
    std::vector<std::optional<Vec3>> out;
    const std::function<void(const aiNode*)> visit = [&](const aiNode* node) {
      for (unsigned k = 0; k < node->mNumMeshes; ++k) {
        const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
        std::vector<aiVector3D> sum(mesh->mNumVertices, aiVector3D(0, 0, 0));
        std::vector<int> count(mesh->mNumVertices, 0);
        std::vector<double> total(mesh->mNumVertices, 0.0);  // files need not normalise
        std::vector<bool> lost(mesh->mNumVertices, false);
        for (unsigned b = 0; b < mesh->mNumBones; ++b) {
          const aiBone* bone = mesh->mBones[b];
          const aiNode* bn = scene->mRootNode->FindNode(bone->mName);
          for (unsigned w = 0; w < bone->mNumWeights; ++w) {
            const aiVertexWeight& vw = bone->mWeights[w];
            if (!bn) {
              lost[vw.mVertexId] = true;
              continue;
            }
            const aiMatrix4x4 m = world(bn, a, tick) * bone->mOffsetMatrix;
            sum[vw.mVertexId] += vw.mWeight * (m * mesh->mVertices[vw.mVertexId]);
            ++count[vw.mVertexId];
            total[vw.mVertexId] += vw.mWeight;
          }
        }
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
          if (count[v] == 0 || (count[v] > 4 && !every_vertex) || lost[v])
            out.push_back(std::nullopt);
          else
            out.push_back(to_world(sum[v] / static_cast<ai_real>(total[v])));
        }
      }
      for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c]);
    };
    visit(scene->mRootNode);
    return out;
  }
};

// y-up file coordinates in metres per unit `scale` to Marionette's z-up world.
std::function<Vec3(const aiVector3D&)> y_up(double scale) {
  return [scale](const aiVector3D& p) { return scale * Vec3(p.x, -p.z, p.y); };
}

// Marionette's skin against the reference at every key of the first animation.
void expect_skin_follows_file(const std::string& file, double scale, double tolerance) {
  const Model m = load(file);
  ASSERT_NE(m.mesh, nullptr);
  ASSERT_TRUE(m.clip.has_value());
  const Reference ref(file);
  ASSERT_NE(ref.scene, nullptr);
  const aiAnimation* a = ref.scene->mAnimations[0];
  const double tps = a->mTicksPerSecond > 0 ? a->mTicksPerSecond : 25.0;
  int compared = 0;
  std::optional<double> lift;
  for (const ClipKey& key : m.clip->keys) {
    const std::vector<Vec3> ours = marionette_skin_at(m, key);
    const std::vector<std::optional<Vec3>> theirs = ref.skin(a, key.time * tps, y_up(scale));
    ASSERT_EQ(ours.size(), theirs.size());
    for (std::size_t v = 0; v < ours.size(); ++v) {
      if (!theirs[v]) continue;
      // a character whose rest pose sinks below the floor is lifted onto it: the same vertical
      // shift for every vertex at every key, found at the first one
      if (!lift) lift = ours[v].z - theirs[v]->z;
      ASSERT_LT(norm(ours[v] - *theirs[v] - Vec3(0, 0, *lift)), tolerance)
          << file << " vertex " << v << " at " << key.time << " s: (" << ours[v].x << " "
          << ours[v].y << " " << ours[v].z << ") against (" << theirs[v]->x << " " << theirs[v]->y
          << " " << theirs[v]->z << ")";
      ++compared;
    }
  }
  EXPECT_GT(compared, 0);
  // lifted only as far as the floor: then the lowest point at rest is on it
  ASSERT_TRUE(lift.has_value());
  EXPECT_GE(*lift, -tolerance);
  if (*lift > tolerance) {
    double lowest = INFINITY;
    for (const Vec3& p : m.mesh->positions) lowest = std::min(lowest, p.z);
    EXPECT_NEAR(lowest, 0.0, 1e-9) << file;
  }
}

TEST(CharacterImport, SimpleSkinRestPoseIsItsBindPose) {
  REQUIRE_TEST_MODELS();
  const Model m = load("glTF2/simple_skin/simple_skin.gltf");
  const Skeleton& s = m.skeleton;
  // the two joints (nodes 1 and 2), the root free, at the bind position the inverse bind
  // matrices give, (0.5, 1, 0) y-up, not where the nodes stand by default (0, 1, 0)
  ASSERT_EQ(s.joint_count(), 2);
  EXPECT_EQ(s.joint_type(0), JointType::kFree);
  EXPECT_EQ(s.joint_type(1), JointType::kSpherical);
  EXPECT_EQ(s.center(0), Vec3(0.5, 0, 1));
  EXPECT_EQ(s.center(1), Vec3(0.5, 0, 1));
  // its 10 vertices at rest are the file's own positions (x, y, z) -> (x, -z, y)
  ASSERT_EQ(m.mesh->vertex_count(), 10u);
  const Reference ref("glTF2/simple_skin/simple_skin.gltf");
  const aiMesh* mesh = ref.scene->mMeshes[0];
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    const aiVector3D& p = mesh->mVertices[v];
    EXPECT_LT(norm(m.mesh->positions[v] - Vec3(p.x, -p.z, p.y)), 1e-6) << v;
  }
  // the animation: 12 keys, 0 to 5.5 s
  ASSERT_TRUE(m.clip.has_value());
  EXPECT_EQ(m.clip->keys.size(), 12u);
  EXPECT_DOUBLE_EQ(m.clip->end_time(), 5.5);
}

TEST(CharacterImport, SimpleSkinFollowsTheFileAtEveryKey) {
  REQUIRE_TEST_MODELS();
  expect_skin_follows_file("glTF2/simple_skin/simple_skin.gltf", 1.0, 1e-6);
}

TEST(CharacterImport, FbxIsCentimetresYUpAndFollowsTheFile) {
  REQUIRE_TEST_MODELS();
  // Blender's FBX export: UnitScaleFactor 1 (centimetres), y up; a 72 m tube of radius 91.7 cm
  const Model m = load("FBX/animation_with_skeleton.fbx");
  Aabb box;
  for (const Vec3& p : m.mesh->positions) box.add(p);
  EXPECT_NEAR(box.hi.z - box.lo.z, 2 * 0.916667, 1e-3);  // the file's y extent, now z
  EXPECT_NEAR(box.lo.z, 0.0, 1e-6);                      // lifted onto the floor
  EXPECT_NEAR(box.hi.y - box.lo.y, 2 * 0.916667, 1e-3);
  EXPECT_NEAR(box.lo.x, -36.42, 0.01);
  EXPECT_NEAR(box.hi.x, 34.79, 0.01);
  // assimp's scene is in floats: a 72 m tube in centimetres holds positions to ~1e-5 m
  expect_skin_follows_file("FBX/animation_with_skeleton.fbx", 0.01, 1e-4);
  // more than four influences on some vertices: cut, with a note
  bool noted = false;
  for (const std::string& n : m.notes)
    noted = noted || n.find("vertices had more than 4 bone influences") != std::string::npos;
  EXPECT_TRUE(noted);
  for (const auto& w : m.mesh->weights) EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-12);
}

TEST(CharacterImport, DirectXWithEveryAnimationAsAClip) {
  REQUIRE_TEST_MODELS();
  const Model m = load("X/Testwuson.X");
  EXPECT_EQ(m.clip_name, "Wuson_Run");
  bool listed = false;
  for (const std::string& n : m.notes)
    listed = listed || n.find(
                           "3 animations (0 'Wuson_Run', 1 'Wuson_Walk', 2 'Wuson_Bind'); "
                           "playing 0") != std::string::npos;
  EXPECT_TRUE(listed);
  LoadOptions walk;
  walk.animation = "Wuson_Walk";
  EXPECT_EQ(load("X/Testwuson.X", walk).clip_name, "Wuson_Walk");
  LoadOptions third;
  third.animation = "2";
  EXPECT_EQ(load("X/Testwuson.X", third).clip_name, "Wuson_Bind");
  LoadOptions missing;
  missing.animation = "Wuson_Fly";
  const Result<Model> bad = load_model(kModels + "X/Testwuson.X", missing);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(), kModels +
                             "X/Testwuson.X: no animation 'Wuson_Fly' (it has 0 "
                             "'Wuson_Run', 1 'Wuson_Walk', 2 'Wuson_Bind')");
  // the run, against the file: units detected from its height (DirectX has none)
  double height = 0.0;
  {
    Aabb box;
    for (const Vec3& p : m.mesh->positions) box.add(p);
    height = box.hi.z - box.lo.z;
  }
  const Reference ref("X/Testwuson.X");
  double file_height = 0.0;
  {
    Aabb box;
    for (unsigned k = 0; k < ref.scene->mNumMeshes; ++k)
      for (unsigned v = 0; v < ref.scene->mMeshes[k]->mNumVertices; ++v) {
        const aiVector3D& p = ref.scene->mMeshes[k]->mVertices[v];
        box.add(Vec3(p.x, p.y, p.z));
      }
    file_height = box.hi.y - box.lo.y;
  }
  const double scale = file_height <= 3 ? 1.0 : file_height <= 300 ? 0.01 : 0.001;
  EXPECT_NEAR(height, scale * file_height, 1e-3 * scale * file_height);
  expect_skin_follows_file("X/Testwuson.X", scale, 1e-5);
}

TEST(CharacterImport, BonesMissingFromTheHierarchyAreNoted) {
  REQUIRE_TEST_MODELS();
  // the exporter lost two of the four bones' nodes (X/anim_test.txt says so)
  const Model m = load("X/anim_test.x");
  EXPECT_EQ(m.skeleton.joint_count(), 2);
  bool noted = false;
  for (const std::string& n : m.notes)
    noted = noted || n.find("('joint3', 'joint4') dropped") != std::string::npos;
  EXPECT_TRUE(noted);
  ASSERT_TRUE(m.clip.has_value());
  EXPECT_EQ(m.clip->keys.size(), 24u);
  EXPECT_NEAR(m.clip->start_time(), 1.0 / 24.0, 1e-12);  // ticks 1 .. 24 at 24 per second
}

// Every bad file of the test models (and a few of our own): one line naming the file, no crash.
TEST(CharacterImport, BadFilesAreOneLineNamingTheFile) {
  REQUIRE_TEST_MODELS();
  std::vector<std::string> files = {"invalid/empty.x",
                                    "glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf",
                                    "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
                                    "glTF2/RecursiveNodes/RecursiveNodes.gltf",
                                    "glTF2/MissingBin/BoxTextured.gltf",
                                    "glTF2/SchemaFailures/sceneWrongType.gltf",
                                    "invalid/OutOfMemory.off",
                                    "invalid/empty.obj"};
  for (const auto& e : std::filesystem::directory_iterator(kModels + "glTF2/wrongTypes"))
    if (e.path().extension() == ".gltf")
      files.push_back("glTF2/wrongTypes/" + e.path().filename().string());
  for (const std::string& f : files) {
    const Result<Model> m = load_model(kModels + f);
    ASSERT_FALSE(m.ok()) << f;
    EXPECT_EQ(m.error().rfind(kModels + f + ": ", 0), 0u) << m.error();
    EXPECT_EQ(m.error().find('\n'), std::string::npos) << m.error();
  }
}

// A file assimp repairs as it reads (out-of-range indices: their faces dropped) loads whole.
TEST(CharacterImport, RepairedFilesLoadWhole) {
  REQUIRE_TEST_MODELS();
  const Model m = load("glTF2/IndexOutOfRange/IndexOutOfRange.gltf");
  ASSERT_NE(m.mesh, nullptr);
  for (const std::uint32_t i : m.mesh->indices) EXPECT_LT(i, m.mesh->vertex_count());
}

}  // namespace
}  // namespace marionette
