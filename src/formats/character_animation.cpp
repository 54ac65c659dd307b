// The animations of an imported character as clips (character_import.hpp): at every time any
// joint's channel has a key, the hierarchy is posed (each channel's position and scale keys
// interpolated linearly, its rotation keys by slerp; a node without a channel keeps its own
// transform), and each joint's body frame read off as
//   world_from_body_j = [rotation(C W_j) R_Bj^T | translation(C W_j)],
// the root's q = (translation - c_root, log R_root), a spherical joint's q = log(R_parent^T R_j),
// each rotation vector the one nearest the previous key's (continuous motion).
#include <algorithm>
#include <glm/matrix.hpp>
#include <map>
#include <set>
#include <string>

#include "character_parts.hpp"
#include "marionette/formats/text.hpp"

namespace marionette::character {
namespace {

// assimp's convention when a file gives no ticks per second.
constexpr double kDefaultTicksPerSecond = 25.0;
// A joint whose animated position differs from where its bind offset puts it by more than this
// fraction of the character's size is named in a note.
constexpr double kNotedOffsetFraction = 1e-3;

// The value of a key track at `t`: clamped at the ends, linear (or slerp) between keys.
template <class Key, class Blend>
auto sample_keys(const Key* keys, unsigned count, double t, Blend blend) {
  if (t <= keys[0].mTime || count == 1) return keys[0].mValue;
  if (t >= keys[count - 1].mTime) return keys[count - 1].mValue;
  const Key* next = std::upper_bound(keys, keys + count, t,
                                     [](double time, const Key& k) { return time < k.mTime; });
  const Key* prev = next - 1;
  const double span = next->mTime - prev->mTime;
  const double s = span > 0.0 ? (t - prev->mTime) / span : 0.0;
  return blend(prev->mValue, next->mValue, s);
}

// The node's local transform at tick t from its channel.
Mat4 channel_transform(const aiNodeAnim* ch, const aiMatrix4x4& fallback, double t) {
  aiVector3D scale, position;
  aiQuaternion rotation;
  fallback.Decompose(scale, rotation, position);
  const auto lerp = [](const aiVector3D& a, const aiVector3D& b, double s) {
    return a + static_cast<ai_real>(s) * (b - a);
  };
  if (ch->mNumPositionKeys > 0)
    position = sample_keys(ch->mPositionKeys, ch->mNumPositionKeys, t, lerp);
  if (ch->mNumScalingKeys > 0) scale = sample_keys(ch->mScalingKeys, ch->mNumScalingKeys, t, lerp);
  if (ch->mNumRotationKeys > 0)
    rotation = sample_keys(ch->mRotationKeys, ch->mNumRotationKeys, t,
                           [](const aiQuaternion& a, const aiQuaternion& b, double s) {
                             aiQuaternion out;
                             aiQuaternion::Interpolate(out, a, b, static_cast<ai_real>(s));
                             return out.Normalize();
                           });
  return assets::to_mat4(aiMatrix4x4(scale, rotation.Normalize(), position));
}

// One animation as a clip; `largest` receives the largest offset difference and `moved` the
// joints over the noted fraction.
Clip animation_clip(const Character& c, const Skeleton& s, const aiAnimation* anim, double& largest,
                    std::set<std::string>& moved) {
  const int n = s.joint_count();
  std::vector<const aiNodeAnim*> channel(static_cast<std::size_t>(n), nullptr);
  std::set<double> ticks;
  for (unsigned k = 0; k < anim->mNumChannels; ++k) {
    const aiNodeAnim* ch = anim->mChannels[k];
    const aiNode* node = c.file.scene->mRootNode->FindNode(ch->mNodeName);
    const auto it = node ? c.joint_of.find(node) : c.joint_of.end();
    if (it == c.joint_of.end()) continue;
    channel[static_cast<std::size_t>(it->second)] = ch;
    for (unsigned i = 0; i < ch->mNumPositionKeys; ++i) ticks.insert(ch->mPositionKeys[i].mTime);
    for (unsigned i = 0; i < ch->mNumRotationKeys; ++i) ticks.insert(ch->mRotationKeys[i].mTime);
    for (unsigned i = 0; i < ch->mNumScalingKeys; ++i) ticks.insert(ch->mScalingKeys[i].mTime);
  }
  Clip clip = make_clip(s);
  clip.end = ClipEnd::kLoop;
  const double tps = anim->mTicksPerSecond > 0.0 ? anim->mTicksPerSecond : kDefaultTicksPerSecond;
  // the nodes above the root stay in their own pose
  const aiNode* above = c.joints[0].node->mParent;
  const Mat4 above_world = above ? node_world(above) : Mat4(1.0);
  const double size = s.characteristic_length();
  std::vector<Mat4> world(static_cast<std::size_t>(n));
  std::vector<Rigid> body(static_cast<std::size_t>(n));
  std::vector<double> q(static_cast<std::size_t>(s.dof_count()), 0.0), previous;
  for (const double t : ticks) {
    if (!std::isfinite(t)) continue;
    for (int i = 0; i < n; ++i) {
      const JointNode& j = c.joints[static_cast<std::size_t>(i)];
      const aiNodeAnim* ch = channel[static_cast<std::size_t>(i)];
      const Mat4 local = ch ? channel_transform(ch, j.node->mTransformation, t)
                            : assets::to_mat4(j.node->mTransformation);
      world[static_cast<std::size_t>(i)] =
          (j.parent < 0 ? above_world : world[static_cast<std::size_t>(j.parent)]) * local;
      const Mat4 w = c.conversion * world[static_cast<std::size_t>(i)];
      Rigid& b = body[static_cast<std::size_t>(i)];
      b.rotation = rotation_part(w) * glm::transpose(j.bind_rotation);
      b.translation = Vec3(w[3]);
      const int dof = s.dof_offset(i);
      if (j.parent < 0) {
        const Vec3 t_root = b.translation - s.center(i);
        for (int a = 0; a < 3; ++a) q[static_cast<std::size_t>(dof + a)] = t_root[a];
      }
      const JointType type = s.joint_type(i);
      if (type != JointType::kSpherical && type != JointType::kFree) continue;
      const Mat3 relative =
          j.parent < 0
              ? b.rotation
              : glm::transpose(body[static_cast<std::size_t>(j.parent)].rotation) * b.rotation;
      const int r = dof + (type == JointType::kFree ? 3 : 0);
      Vec3 rv = log_so3(relative);
      if (!previous.empty())
        rv =
            nearest_equivalent_rotation_vector(rv, Vec3(previous[static_cast<std::size_t>(r)],
                                                        previous[static_cast<std::size_t>(r + 1)],
                                                        previous[static_cast<std::size_t>(r + 2)]));
      for (int a = 0; a < 3; ++a) q[static_cast<std::size_t>(r + a)] = rv[a];
      // where the joint's bind offset puts it, against where the file's animation has it
      if (j.parent >= 0) {
        const Rigid& p = body[static_cast<std::size_t>(j.parent)];
        const double d = norm(p.apply(s.offset_in_parent(i)) - b.translation);
        largest = std::max(largest, d);
        if (d > kNotedOffsetFraction * size) moved.insert(s.joint_name(i));
      }
    }
    bool finite = true;
    for (double v : q) finite = finite && std::isfinite(v);
    if (!finite) continue;
    set_key(clip, t / tps, q);
    previous = q;
  }
  return clip;
}

}  // namespace

std::vector<NamedClip> build_clips(Character& c, const Skeleton& skeleton) {
  std::vector<NamedClip> out;
  const aiScene* scene = c.file.scene;
  std::string empty_names;
  double largest = 0.0;
  std::set<std::string> moved;
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    const aiAnimation* anim = scene->mAnimations[a];
    Clip clip = animation_clip(c, skeleton, anim, largest, moved);
    const std::string name = anim->mName.C_Str();
    if (clip.keys.empty()) {
      empty_names += (empty_names.empty() ? "" : ", ") + std::to_string(a) +
                     (name.empty() ? std::string() : " " + marionette::quoted(name));
      continue;
    }
    out.push_back({name, std::move(clip)});
  }
  const std::string file = c.path.string();
  if (!empty_names.empty())
    c.notes.push_back(file + ": animations that move no joint left out (" + empty_names + ")");
  if (!moved.empty()) {
    std::string names;
    int listed = 0;
    for (const std::string& m : moved)
      if (listed++ < 6) names += (names.empty() ? "" : ", ") + marionette::quoted(m);
    if (moved.size() > 6) names += ", ...";
    char metres[32];
    std::snprintf(metres, sizeof metres, "%.3g", largest);
    c.notes.push_back(file + ": joints moved away from their bind offsets by the animation (" +
                      names + "; up to " + metres +
                      " m): Marionette's joints only rotate, so they keep their bind offsets");
  }
  return out;
}

}  // namespace marionette::character
