// Skinned characters through assimp (character_import.hpp, which gives the maths): the entry, the
// file-to-world conversion, the joints chosen from the node hierarchy, the skeleton, and the
// model assembled from it, its skin (character_skin.cpp) and its clips (character_animation.cpp).
#include "marionette/formats/character_import.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>

#include "character_parts.hpp"
#include "marionette/formats/bone_geometry.hpp"
#include "marionette/formats/text.hpp"

namespace marionette {
namespace character {
namespace {

// Without units in the file, the rest height h (file units) picks them (as for BVH files).
constexpr double kMetresHeightUpTo = 3.0;         // file units
constexpr double kCentimetresHeightUpTo = 300.0;  // file units
// The recommended damping, delta = this * L^2 (as for URDF robots; delta has units of length^2).
constexpr double kDampingPerSquareLength = 0.01;
// Columns shorter than this are a degenerate transform (a zero scale).
constexpr double kMinColumnLength = 1e-12;

// The unit vector of axis `axis` (0, 1, 2) with `sign`.
Vec3 axis_vector(int axis, int sign) {
  Vec3 v(0.0);
  v[std::clamp(axis, 0, 2)] = sign < 0 ? -1.0 : 1.0;
  return v;
}

// An integer from the scene's metadata, or `fallback`.
int metadata_int(const aiScene* scene, const char* key, int fallback) {
  int value = fallback;
  if (scene->mMetaData && scene->mMetaData->Get(key, value)) return value;
  return fallback;
}

// The rotation from the file's axes to Marionette's: up -> +z, front -> -y, right -> +x. FBX
// files say their axes; assimp gives the other formats y-up, right-handed.
Mat3 axes_rotation(const Character& c) {
  const aiScene* scene = c.file.scene;
  Vec3 right(1, 0, 0), up(0, 1, 0), front(0, 0, 1);
  if (c.file.format.find("FBX") != std::string::npos) {
    up = axis_vector(metadata_int(scene, "UpAxis", 1), metadata_int(scene, "UpAxisSign", 1));
    front =
        axis_vector(metadata_int(scene, "FrontAxis", 2), metadata_int(scene, "FrontAxisSign", 1));
    right =
        axis_vector(metadata_int(scene, "CoordAxis", 0), metadata_int(scene, "CoordAxisSign", 1));
  }
  // world_from_file maps right, up, front to x, z, -y: [x z -y] * [right up front]^T
  const Mat3 from_file = glm::transpose(Mat3(right, up, front));
  return Mat3(Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(0, -1, 0)) * from_file;
}

// Metres per file unit: glTF's metres, FBX's UnitScaleFactor (centimetres per unit), Collada's
// <unit> already applied by assimp; else 0 (detect from the height).
double known_units(const Character& c) {
  const std::string& format = c.file.format;
  if (format.find("glTF") != std::string::npos) return 1.0;
  if (format.find("Collada") != std::string::npos) return 1.0;
  if (format.find("FBX") != std::string::npos) {
    double factor = 1.0;
    float f = 0.0f;
    const aiMetadata* meta = c.file.scene->mMetaData;
    if (meta && meta->Get("UnitScaleFactor", f) && std::isfinite(f) && f > 0.0f) factor = f;
    double d = 0.0;
    if (meta && meta->Get("UnitScaleFactor", d) && std::isfinite(d) && d > 0.0) factor = d;
    return factor / 100.0;
  }
  return 0.0;
}

// The lowest and highest z of every mesh vertex where it sits at the bind pose, rotated by `axes`
// (file units).
std::pair<double, double> rest_span(const Character& c, const Mat3& axes) {
  double lo = INFINITY, hi = -INFINITY;
  const std::function<void(const aiNode*)> visit = [&](const aiNode* node) {
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const aiMesh* mesh = c.file.scene->mMeshes[node->mMeshes[k]];
      const Mat4 world = mesh_placement(c, node, mesh);
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D& p = mesh->mVertices[v];
        const double z = (axes * Vec3(world * glm::dvec4(p.x, p.y, p.z, 1.0))).z;
        lo = std::min(lo, z);
        hi = std::max(hi, z);
      }
    }
    for (unsigned i = 0; i < node->mNumChildren; ++i) visit(node->mChildren[i]);
  };
  visit(c.file.scene->mRootNode);
  return hi >= lo ? std::make_pair(lo, hi) : std::make_pair(0.0, 0.0);
}

// Whether `node` or anything below it holds a mesh.
bool holds_mesh(const aiNode* node) {
  if (node->mNumMeshes > 0) return true;
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    if (holds_mesh(node->mChildren[i])) return true;
  return false;
}

// A node name as a joint name: one word without '#' or control characters, unique.
std::string joint_name(const aiNode* node, std::set<std::string>& taken) {
  std::string name = node->mName.C_Str();
  for (char& ch : name)
    if (static_cast<unsigned char>(ch) <= 0x20 || ch == '#' || ch == 0x7f) ch = '_';
  if (name.empty() || !is_valid_utf8(name)) name = "joint";
  std::string unique = name;
  for (int k = 2; taken.count(unique); ++k) unique = name + "_" + std::to_string(k);
  taken.insert(unique);
  return unique;
}

// The bones the meshes name, their nodes, and for each the mesh node and the offset matrix of the
// first mesh (in node order) that names it.
struct BoneBinding {
  Mat4 placement{1.0};  // mesh_placement of the mesh
  Mat4 offset{1.0};
};

// Chooses the joints: the bones, the nodes between them and their lowest common ancestor (the
// root), and the end sites below them; with their bind transforms. Fills c.joints and c.joint_of.
void choose_joints(Character& c) {
  const aiScene* scene = c.file.scene;
  std::map<const aiNode*, BoneBinding> bones;
  std::set<std::string> missing;
  const std::function<void(const aiNode*)> visit = [&](const aiNode* node) {
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
      for (unsigned b = 0; b < mesh->mNumBones; ++b) {
        const aiBone* bone = mesh->mBones[b];
        const aiNode* bone_node = scene->mRootNode->FindNode(bone->mName);
        if (!bone_node) {
          missing.insert(bone->mName.C_Str());
          continue;
        }
        if (!bones.count(bone_node))
          bones[bone_node] = {mesh_placement(c, node, mesh), assets::to_mat4(bone->mOffsetMatrix)};
      }
    }
    for (unsigned i = 0; i < node->mNumChildren; ++i) visit(node->mChildren[i]);
  };
  visit(scene->mRootNode);
  if (!missing.empty()) {
    std::string names;
    for (const std::string& n : missing)
      names += (names.empty() ? "" : ", ") + marionette::quoted(n);
    c.notes.push_back(c.path.string() + ": bones that are no node of the hierarchy (" + names +
                      ") dropped; their weights go to the vertices' other bones");
  }
  if (bones.empty()) {
    // no skeleton: one rigid body on a free root
    c.joints.push_back(JointNode{scene->mRootNode, -1, false, false, Mat4(1.0)});
    c.joint_of[scene->mRootNode] = 0;
    c.notes.push_back(c.path.string() + ": no bones: the meshes move as one rigid body");
    return;
  }

  // the lowest common ancestor of the bones, and every node on the way up to it
  std::vector<const aiNode*> chain;  // root node .. first bone
  for (const aiNode* n = bones.begin()->first; n; n = n->mParent) chain.insert(chain.begin(), n);
  std::size_t common = chain.size();
  for (const auto& [bone, binding] : bones) {
    std::set<const aiNode*> up;
    for (const aiNode* n = bone; n; n = n->mParent) up.insert(n);
    std::size_t k = 0;
    while (k < common && up.count(chain[k])) ++k;
    common = k;
  }
  const aiNode* root = chain[common - 1];
  std::set<const aiNode*> marked;
  for (const auto& [bone, binding] : bones)
    for (const aiNode* n = bone; n && n != root->mParent; n = n->mParent) marked.insert(n);

  // depth first from the root, children in file order; bind transforms parents first
  const std::function<void(const aiNode*, int)> add = [&](const aiNode* node, int parent) {
    JointNode j;
    j.node = node;
    j.parent = parent;
    j.bone = bones.count(node) > 0;
    j.tip = !marked.count(node);
    const Mat4 local = assets::to_mat4(node->mTransformation);
    if (j.bone) {
      const BoneBinding& b = bones.at(node);
      j.bind_file = b.placement * glm::inverse(b.offset);
    } else {
      j.bind_file = parent >= 0 ? c.joints[static_cast<std::size_t>(parent)].bind_file * local
                                : node_world(node);
    }
    const int index = static_cast<int>(c.joints.size());
    c.joints.push_back(j);
    c.joint_of[node] = index;
    if (j.tip) return;
    for (unsigned i = 0; i < node->mNumChildren; ++i) {
      const aiNode* child = node->mChildren[i];
      // end sites: nodes below a bone that hold no mesh and are no bone's ancestors
      if (marked.count(child) || (j.bone && !holds_mesh(child))) add(child, index);
    }
  };
  add(root, -1);
}

}  // namespace

Mat3 rotation_part(const Mat4& m) {
  Vec3 x(m[0]), y(m[1]);
  // Gram-Schmidt on the columns (scale taken out); the third is x cross y, so a mirror is undone
  if (norm(x) < kMinColumnLength) x = Vec3(1, 0, 0);
  x /= norm(x);
  y -= dot(y, x) * x;
  if (norm(y) < kMinColumnLength)
    y = std::abs(x.x) < 0.9 ? cross(x, Vec3(1, 0, 0)) : cross(x, Vec3(0, 1, 0));
  y /= norm(y);
  return Mat3(x, y, cross(x, y));
}

Mat4 node_world(const aiNode* node) {
  Mat4 world(1.0);
  for (const aiNode* n = node; n; n = n->mParent)
    world = assets::to_mat4(n->mTransformation) * world;
  return world;
}

Mat4 mesh_placement(const Character& c, const aiNode* node, const aiMesh* mesh) {
  if (mesh->mNumBones == 0 || c.file.format.find("FBX") != std::string::npos)
    return node_world(node);
  return Mat4(1.0);
}

int nearest_joint(const Character& c, const aiNode* node) {
  for (const aiNode* n = node; n; n = n->mParent)
    if (const auto it = c.joint_of.find(n); it != c.joint_of.end()) return it->second;
  return -1;
}

}  // namespace character

bool is_skinned_character_file(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext == ".gltf" || ext == ".glb" || ext == ".fbx" || ext == ".dae" || ext == ".x";
}

Result<Model> load_character_file(const std::filesystem::path& path, const LoadOptions& options) {
  using namespace character;
  Character c;
  c.path = path;
  Result<assets::SceneFile> file = assets::read_scene(path, {});
  if (!file) return make_error(file.error());
  c.file = std::move(file).value();
  if (c.file.scene->mNumMeshes == 0) return c.error("holds no meshes (expected a skinned mesh)");

  // file space to world: the axes, then the units, then up onto the floor if it sinks below it
  const Mat3 axes = axes_rotation(c);
  const auto [lowest, highest] = rest_span(c, axes);
  double metres = known_units(c);
  if (metres == 0.0) {
    const double h = highest - lowest;
    metres = h <= kMetresHeightUpTo ? 1.0 : h <= kCentimetresHeightUpTo ? 0.01 : 0.001;
  }
  const double lift = lowest < 0.0 ? -lowest * metres : 0.0;
  c.conversion = Mat4(metres * axes);
  c.conversion[3] = glm::dvec4(0.0, 0.0, lift, 1.0);
  if (lift > 0.0) {
    char note[160];
    std::snprintf(note, sizeof note,
                  ": lifted %.3g m onto the floor (its lowest point at rest was below it)", lift);
    c.notes.push_back(path.string() + note);
  }

  choose_joints(c);
  if (static_cast<int>(c.joints.size()) > kMaxSkinBones)
    return c.error("has " + std::to_string(c.joints.size()) + " joints, at most " +
                   std::to_string(kMaxSkinBones) + " can drive a skin");

  // the joints at rest: world-aligned frames at the bind positions
  std::vector<JointDesc> descs(c.joints.size());
  std::set<std::string> taken;
  for (std::size_t i = 0; i < c.joints.size(); ++i) {
    JointNode& j = c.joints[i];
    const Mat4 world = c.conversion * j.bind_file;
    j.center = Vec3(world[3]);
    j.bind_rotation = rotation_part(world);
    if (!is_finite(j.center) || !std::isfinite(glm::determinant(j.bind_rotation)))
      return c.error("node " + marionette::quoted(j.node->mName.C_Str()) +
                     " has a transform that is not finite");
    JointDesc& d = descs[i];
    d.name = joint_name(j.node, taken);
    d.link.name = d.name;
    d.parent = j.parent;
    d.type = j.parent < 0 ? JointType::kFree : j.tip ? JointType::kFixed : JointType::kSpherical;
    d.center = j.center;
  }
  add_bone_geometry(descs);
  Result<Skeleton> skeleton =
      Skeleton::create(path.stem().string(), std::move(descs), Skeleton::kDefaultDensity);
  if (!skeleton) return c.error(skeleton.error());
  Model model(std::move(skeleton).value());
  model.source = path.string();
  const double size = model.skeleton.characteristic_length();
  model.damping = kDampingPerSquareLength * size * size;

  Result<SkinMesh> skin = build_skin(c, model.skeleton.link_count());
  if (!skin) return make_error(skin.error());
  model.mesh = std::make_shared<SkinMesh>(std::move(skin).value());

  // the clips, and the one that plays
  std::vector<NamedClip> clips = build_clips(c, model.skeleton);
  std::string listed;
  for (std::size_t k = 0; k < clips.size(); ++k)
    listed += (k ? ", " : "") + std::to_string(k) +
              (clips[k].name.empty() ? std::string() : " " + marionette::quoted(clips[k].name));
  std::size_t chosen = 0;
  if (!options.animation.empty()) {
    chosen = clips.size();
    for (std::size_t k = 0; k < clips.size() && chosen == clips.size(); ++k)
      if (clips[k].name == options.animation) chosen = k;
    if (chosen == clips.size()) {
      const auto index = parse_count(options.animation);
      if (index && static_cast<std::size_t>(*index) < clips.size())
        chosen = static_cast<std::size_t>(*index);
    }
    if (chosen == clips.size())
      return c.error("no animation " + marionette::quoted(options.animation) +
                     (clips.empty() ? std::string(" (it has none)") : " (it has " + listed + ")"));
  }
  if (!clips.empty()) {
    model.clip = std::move(clips[chosen].clip);
    model.clip_name = clips[chosen].name;
    if (clips.size() > 1)
      c.notes.push_back(path.string() + ": " + std::to_string(clips.size()) + " animations (" +
                        listed + "); playing " + std::to_string(chosen) +
                        " (--animation NAME|INDEX picks another)");
  }
  model.notes = std::move(c.notes);
  return model;
}

}  // namespace marionette
