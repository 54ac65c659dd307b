// Inside the character importer (character_import.hpp), which is spread over the files named for
// what they build:
//   character_import.cpp     the entry, the file-to-world conversion, the joints and the skeleton
//   character_skin.cpp       the skin: rest vertices, bone weights, colours
//   character_animation.cpp  the clips: every animation sampled at its keys into joint values
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "assimp_support.hpp"
#include "marionette/formats/model.hpp"

namespace marionette::character {

// A node of the file that becomes a joint.
struct JointNode {
  const aiNode* node = nullptr;
  int parent = -1;          // joint index, -1 for the root
  bool bone = false;        // named by a mesh's weights
  bool tip = false;         // an end site below a bone: a fixed joint
  Mat4 bind_file{1.0};      // B_j: the bind transform in the file's space
  Vec3 center{0.0};         // c_j = translation(C B_j), world
  Mat3 bind_rotation{1.0};  // R_Bj = rotation(C B_j), world
};

// What the importer knows about the file, shared by its parts.
struct Character {
  std::filesystem::path path;
  assets::SceneFile file;
  Mat4 conversion{1.0};  // C: file space -> world (metres, z up)
  std::vector<JointNode> joints;
  std::map<const aiNode*, int> joint_of;  // node -> joint index
  std::vector<std::string> notes;

  Error error(const std::string& what) const { return assets::file_error(path, what); }
};

// The rotation of a transform with its scale taken out (columns normalised, then made orthonormal;
// a mirroring transform's third column is negated so the result is a rotation).
Mat3 rotation_part(const Mat4& m);

// A node's world transform in the file's own (default) pose.
Mat4 node_world(const aiNode* node);

// Where a mesh held by `node` sits at the bind pose, in the file's space: a skinned mesh's vertices
// are skinned as W_j offset_j p (assimp's contract), which leaves the node's transform out (glTF,
// Collada, DirectX) except for FBX, whose importer folds it into the offsets; so the node's world
// transform for FBX and for meshes without bones, the identity for other skinned meshes.
Mat4 mesh_placement(const Character& c, const aiNode* node, const aiMesh* mesh);

// The nearest joint at or above `node`, or -1.
int nearest_joint(const Character& c, const aiNode* node);

// The skin of the character at rest (character_skin.cpp); link_count joints.
Result<SkinMesh> build_skin(Character& c, int link_count);

struct NamedClip {
  std::string name;  // the file's name for it ("" if none)
  Clip clip;
};

// Every animation of the file as a clip for `skeleton` (character_animation.cpp); animations
// that move no joint are left out (noted).
std::vector<NamedClip> build_clips(Character& c, const Skeleton& skeleton);

}  // namespace marionette::character
