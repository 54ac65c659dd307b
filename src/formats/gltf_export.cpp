// glTF 2.0 export (gltf_export.hpp, which gives the layout and the coordinates): the mesh gathered
// from the skin and the rigid shapes, the nodes and the skin, the clip as an animation, then the
// document packed as .glb or .gltf and written atomically.
#include "marionette/formats/gltf_export.hpp"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "gltf_container.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/kinematics/pose.hpp"
#include "shape_mesh.hpp"

namespace marionette {
namespace {

using gltf::Buffer;

// p_gltf = G p: z-up to y-up, (x, y, z) -> (x, z, -y).
Vec3 to_gltf(const Vec3& p) {
  return {p.x, p.z, -p.y};
}
const Mat3 kToGltf(Vec3(1, 0, 0), Vec3(0, 0, -1), Vec3(0, 1, 0));  // columns: G e_x, G e_y, G e_z

// The exported vertices, in Marionette's world frame at rest.
struct Vertices {
  std::vector<Vec3> positions, normals, colors;  // colors sRGB
  std::vector<std::array<int, kSkinInfluences>> joints;
  std::vector<std::array<double, kSkinInfluences>> weights;
  std::vector<std::uint32_t> indices;
};

// The mesh: the given skin's triangles, then every rigid shape it does not cover (all shapes
// when there is no skin), each vertex on its link with weight 1, at the rest pose.
Vertices gather(const Skeleton& s, const SkinMesh* skin) {
  Vertices v;
  if (skin) {
    v.positions = skin->positions;
    v.normals = skin->normals;
    v.colors = skin->colors;
    v.joints = skin->bones;
    v.weights = skin->weights;
    v.indices = skin->indices;
  }
  for (int l = 0; l < s.link_count(); ++l) {
    const Link& link = s.link(l);
    for (int k = 0; k < static_cast<int>(link.shapes.size()); ++k) {
      if (skin && !is_rigid_shape(*skin, l, k)) continue;
      ShapeTriangles t;
      append_shape_triangles(link.shapes[static_cast<std::size_t>(k)], t);
      const std::uint32_t base = static_cast<std::uint32_t>(v.positions.size());
      for (std::size_t i = 0; i < t.positions.size(); ++i) {
        v.positions.push_back(s.center(l) + t.positions[i]);  // rest body frame = translate(c)
        v.normals.push_back(t.normals[i]);
        v.colors.push_back(link.shapes[static_cast<std::size_t>(k)].color);
        v.joints.push_back({l, 0, 0, 0});
        v.weights.push_back({1.0, 0.0, 0.0, 0.0});
      }
      for (const std::uint32_t i : t.indices) v.indices.push_back(base + i);
    }
  }
  return v;
}

double linear(double srgb) {
  srgb = std::clamp(srgb, 0.0, 1.0);
  return srgb <= 0.04045 ? srgb / 12.92 : std::pow((srgb + 0.055) / 1.055, 2.4);
}

// The accessors of the mesh's one primitive, written as its "attributes" and "indices".
void write_mesh(const Vertices& v, Buffer& buffer, JsonWriter& json) {
  std::vector<float> position, normal, color, weight;
  std::vector<std::uint32_t> joint;
  for (std::size_t i = 0; i < v.positions.size(); ++i) {
    const Vec3 p = to_gltf(v.positions[i]);
    Vec3 n = to_gltf(v.normals[i]);
    n = norm(n) > 0.0 ? n / norm(n) : Vec3(0, 1, 0);
    for (int c = 0; c < 3; ++c) {
      position.push_back(static_cast<float>(p[c]));
      normal.push_back(static_cast<float>(n[c]));
      color.push_back(static_cast<float>(linear(v.colors[i][c])));
    }
    // weights renormalised in float, unused slots on joint 0 with weight 0
    float w[kSkinInfluences], total = 0.0f;
    for (int k = 0; k < kSkinInfluences; ++k)
      total += w[k] = static_cast<float>(v.weights[i][static_cast<std::size_t>(k)]);
    for (int k = 0; k < kSkinInfluences; ++k) {
      const bool used = w[k] > 0.0f;
      weight.push_back(used ? w[k] / total : 0.0f);
      joint.push_back(used ? static_cast<std::uint32_t>(v.joints[i][static_cast<std::size_t>(k)])
                           : 0u);
    }
  }
  const int a_position = buffer.add_floats(position, 3, "VEC3", gltf::kArrayBuffer, true);
  const int a_normal = buffer.add_floats(normal, 3, "VEC3", gltf::kArrayBuffer, false);
  const int a_color = buffer.add_floats(color, 3, "VEC3", gltf::kArrayBuffer, false);
  const int a_joints = buffer.add_indices(joint, gltf::kArrayBuffer, 4, "VEC4", true);
  const int a_weights = buffer.add_floats(weight, 4, "VEC4", gltf::kArrayBuffer, false);
  const int a_indices =
      buffer.add_indices(v.indices, gltf::kElementArrayBuffer, 1, "SCALAR", false);
  json.key("meshes").begin_array().begin_object().key("primitives").begin_array().begin_object();
  json.key("attributes").begin_object();
  json.key("POSITION").value(a_position).key("NORMAL").value(a_normal);
  json.key("COLOR_0").value(a_color).key("JOINTS_0").value(a_joints);
  json.key("WEIGHTS_0").value(a_weights).end_object();
  json.key("indices").value(a_indices).key("material").value(0).end_object();
  json.end_array().end_object().end_array();
}

// A joint's node transform at joint values q: translation (rest offset plus its own) and
// rotation relative to rest, both in its parent's frame, turned into glTF's axes.
void local_transform(const Skeleton& s, int j, const std::vector<double>& q, Vec3& t,
                     glm::dquat& r) {
  const double* v = q.data() + s.dof_offset(j);
  Vec3 translation = s.offset_in_parent(j);
  Mat3 rotation(1.0);
  switch (s.joint_type(j)) {
    case JointType::kRevolute:
      rotation = rotation_about_axis(s.axis(j), v[0]);
      break;
    case JointType::kPrismatic:
      translation += v[0] * s.axis(j);
      break;
    case JointType::kSpherical:
      rotation = exp_so3({v[0], v[1], v[2]});
      break;
    case JointType::kFree:
      translation += Vec3(v[0], v[1], v[2]);
      rotation = exp_so3({v[3], v[4], v[5]});
      break;
    case JointType::kFixed:
      break;
  }
  t = to_gltf(translation);
  r = glm::normalize(glm::quat_cast(kToGltf * rotation * glm::transpose(kToGltf)));
}

// The largest rotation between two joint-value vectors over the rotating joints.
double largest_turn(const Skeleton& s, const std::vector<double>& a, const std::vector<double>& b) {
  double turn = 0.0;
  for (int j = 0; j < s.joint_count(); ++j) {
    Vec3 ta, tb;
    glm::dquat ra, rb;
    local_transform(s, j, a, ta, ra);
    local_transform(s, j, b, tb, rb);
    turn = std::max(turn, 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(ra, rb)))));
  }
  return turn;
}

// The keys written: the clip's own (time and q), with samples between two keys where a joint
// turns more than kMaxTurnPerKey (sample_clip, so glTF's slerp follows the clip's blend).
std::vector<ClipKey> keys_to_write(const Skeleton& s, const Clip& clip) {
  std::vector<ClipKey> keys;
  for (std::size_t k = 0; k < clip.keys.size(); ++k) {
    if (k > 0) {
      const double turn = largest_turn(s, clip.keys[k - 1].q, clip.keys[k].q);
      const int parts = static_cast<int>(std::ceil(turn / kMaxTurnPerKey));
      const double t0 = clip.keys[k - 1].time, t1 = clip.keys[k].time;
      for (int p = 1; p < parts; ++p) {
        ClipKey between{t0 + (t1 - t0) * p / parts, {}};
        sample_clip(s, clip, between.time, between.q);
        keys.push_back(std::move(between));
      }
    }
    // the key itself, not sampled: a looping clip sampled at its last key gives its first
    keys.push_back(clip.keys[k]);
  }
  return keys;
}

void write_animation(const GltfExport& what, Buffer& buffer, JsonWriter& json,
                     GltfSummary& summary) {
  const Skeleton& s = what.model->skeleton;
  const Clip& clip = *what.clip;
  const std::vector<ClipKey> keys = keys_to_write(s, clip);
  summary.keys = static_cast<int>(keys.size());
  summary.time_shift = keys.front().time < 0.0 ? -keys.front().time : 0.0;
  std::vector<float> input;
  for (const ClipKey& key : keys)
    input.push_back(static_cast<float>(key.time + summary.time_shift));
  const int a_input = buffer.add_floats(input, 1, "SCALAR", gltf::kNoTarget, true);
  // per joint, the rotation and translation tracks
  const int n = s.joint_count();
  std::vector<std::vector<float>> rotation(static_cast<std::size_t>(n)),
      translation(static_cast<std::size_t>(n));
  std::vector<glm::dquat> previous(static_cast<std::size_t>(n), glm::dquat(1, 0, 0, 0));
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::vector<double>& q = keys[k].q;
    for (int j = 0; j < n; ++j) {
      Vec3 t;
      glm::dquat r;
      local_transform(s, j, q, t, r);
      // the same rotation as the previous key's sign, so slerp takes the shorter way
      if (k > 0 && glm::dot(r, previous[static_cast<std::size_t>(j)]) < 0.0) r = -r;
      previous[static_cast<std::size_t>(j)] = r;
      auto& rv = rotation[static_cast<std::size_t>(j)];
      rv.insert(rv.end(), {float(r.x), float(r.y), float(r.z), float(r.w)});
      auto& tv = translation[static_cast<std::size_t>(j)];
      tv.insert(tv.end(), {float(t.x), float(t.y), float(t.z)});
    }
  }
  struct Channel {
    int node;
    const char* path;
    int output;
  };
  std::vector<Channel> channels;
  for (int j = 0; j < n; ++j) {
    const JointType type = s.joint_type(j);
    if (type == JointType::kRevolute || type == JointType::kSpherical || type == JointType::kFree)
      channels.push_back({j, "rotation",
                          buffer.add_floats(rotation[static_cast<std::size_t>(j)], 4, "VEC4",
                                            gltf::kNoTarget, false)});
    if (type == JointType::kPrismatic || type == JointType::kFree)
      channels.push_back({j, "translation",
                          buffer.add_floats(translation[static_cast<std::size_t>(j)], 3, "VEC3",
                                            gltf::kNoTarget, false)});
  }
  if (channels.empty()) return;
  json.key("animations").begin_array().begin_object();
  json.key("name").value(what.clip_name.empty() ? std::string("clip") : what.clip_name);
  json.key("samplers").begin_array();
  for (const Channel& c : channels)
    json.begin_object()
        .key("input")
        .value(a_input)
        .key("interpolation")
        .value("LINEAR")
        .key("output")
        .value(c.output)
        .end_object();
  json.end_array().key("channels").begin_array();
  for (std::size_t i = 0; i < channels.size(); ++i) {
    json.begin_object().key("sampler").value(static_cast<int>(i)).key("target").begin_object();
    json.key("node").value(channels[i].node).key("path").value(channels[i].path);
    json.end_object().end_object();
  }
  json.end_array().end_object().end_array();
}

}  // namespace

Result<std::string> format_gltf(const GltfExport& what, bool binary, GltfSummary* summary_out) {
  if (!what.model) return make_error("glTF export: no model");
  const Skeleton& s = what.model->skeleton;
  if (s.joint_count() > kMaxSkinBones)
    return make_error("glTF export: " + std::to_string(s.joint_count()) + " joints, at most " +
                      std::to_string(kMaxSkinBones) + " in a skin");
  if (what.clip) {
    if (Result<void> fits = check_clip(*what.clip, s); !fits) return make_error(fits.error());
    if (what.clip->keys.empty()) return make_error("glTF export: the clip has no keys");
  }
  const Vertices v = gather(s, what.mesh);
  if (v.indices.empty())
    return make_error("glTF export: the model has no shapes and no mesh to write");
  GltfSummary summary;
  summary.joints = s.joint_count();
  summary.vertices = v.positions.size();
  summary.triangles = v.indices.size() / 3;

  Buffer buffer;
  JsonWriter json;
  json.begin_object();
  json.key("asset").begin_object().key("version").value("2.0");
  json.key("generator").value("Marionette").end_object();
  json.key("scene").value(0).key("scenes").begin_array().begin_object().key("nodes").begin_array();
  json.value(0).value(s.joint_count()).end_array().end_object().end_array();
  // the joints' nodes at rest, then the mesh's
  json.key("nodes").begin_array();
  for (int j = 0; j < s.joint_count(); ++j) {
    json.begin_object().key("name").value(s.joint_name(j));
    const Vec3 t = to_gltf(s.offset_in_parent(j));
    const double translation[3] = {t.x, t.y, t.z};
    json.key("translation").numbers(translation);
    if (!s.children(j).empty()) {
      json.key("children").begin_array();
      for (const int c : s.children(j)) json.value(c);
      json.end_array();
    }
    json.end_object();
  }
  json.begin_object().key("name").value(s.name() + " mesh").key("mesh").value(0);
  json.key("skin").value(0).end_object().end_array();
  // the skin: inverse(world_from_body(rest)) = translate(-c), in glTF's axes
  std::vector<float> inverse_bind;
  for (int j = 0; j < s.joint_count(); ++j) {
    const Vec3 c = to_gltf(s.center(j));
    const float m[16] = {1, 0, 0, 0, 0,           1,           0,           0,
                         0, 0, 1, 0, float(-c.x), float(-c.y), float(-c.z), 1};
    inverse_bind.insert(inverse_bind.end(), m, m + 16);
  }
  const int a_inverse_bind = buffer.add_floats(inverse_bind, 16, "MAT4", gltf::kNoTarget, false);
  json.key("skins").begin_array().begin_object().key("inverseBindMatrices").value(a_inverse_bind);
  json.key("skeleton").value(0).key("joints").begin_array();
  for (int j = 0; j < s.joint_count(); ++j) json.value(j);
  json.end_array().end_object().end_array();
  write_mesh(v, buffer, json);
  json.key("materials").begin_array().begin_object().key("name").value("vertex colours");
  const double white[4] = {1, 1, 1, 1};
  json.key("pbrMetallicRoughness").begin_object().key("baseColorFactor").numbers(white);
  json.key("metallicFactor").value(0.0).key("roughnessFactor").value(0.6).end_object();
  json.end_object().end_array();
  if (what.clip) write_animation(what, buffer, json, summary);
  // the buffer: the .glb's BIN chunk, or a data: URI
  json.key("buffers").begin_array().begin_object();
  json.key("byteLength").value(static_cast<double>(buffer.bytes().size()));
  if (!binary) json.key("uri").value(gltf::data_uri(buffer.bytes()));
  json.end_object().end_array();
  buffer.write_views_and_accessors(json);
  json.end_object();
  if (summary_out) *summary_out = summary;
  return binary ? gltf::pack_glb(json.str(), buffer.bytes()) : json.str() + "\n";
}

std::optional<Clip> model_motion_clip(const Model& model) {
  if (model.clip) return model.clip;
  double period = 0.0;
  for (const SineTerm& t : model.animation) period = std::max(period, t.period);
  if (!(period > 0.0)) return std::nullopt;
  Clip clip = make_clip(model.skeleton);
  clip.end = ClipEnd::kLoop;
  const int frames = std::max(2, static_cast<int>(std::ceil(period * kSineClipFps)));
  std::vector<double> q;
  for (int k = 0; k <= frames; ++k) {
    const double t = period * k / frames;
    sample_animation(model, t, q);
    set_key(clip, t, q);
  }
  return clip;
}

Result<GltfSummary> save_gltf(const GltfExport& what, const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  GltfSummary summary;
  Result<std::string> bytes = format_gltf(what, ext == ".glb", &summary);
  if (!bytes) return make_error(bytes.error());
  if (Result<void> written = write_file_atomic(path, *bytes); !written)
    return make_error(written.error());
  return summary;
}

}  // namespace marionette
