// URDF's rotated link frames baked into Marionette's world-aligned rest frames.
//
// Rest world transform of every link, root to tip, with the URDF joint origin o_j = (xyz, rpy):
//   T_root = identity,  T_child = T_parent * [Rz(yaw) Ry(pitch) Rx(roll) | xyz]
// Marionette joint j (moving the child link): centre c_j = T_child.translation, axis
// u_j = T_child.rotation * axis_j (URDF axes are in the joint frame, which is the child's frame).
// A point p_link in a URDF link frame is p_body = R_link * p_link in Marionette's world-aligned
// body frame, and a shape rotated by R_visual in the link frame is rotated by R_link * R_visual.
#include <cmath>
#include <string>
#include <vector>

#include "marionette/formats/bone_geometry.hpp"
#include "urdf_parser.hpp"

namespace marionette::urdf {
namespace {

// Below this, cos(pitch) is treated as 0 when turning a rotation back into roll-pitch-yaw.
constexpr double kGimbalLockCosine = 1e-9;
// Normalisation rounds for stable_unit (it settles in at most three in practice).
constexpr int kNormaliseRounds = 6;

// The unit vector along v that normalising again leaves bit for bit unchanged (two or three
// rounds), so an imported axis survives a save to .model and a load back exactly.
Vec3 stable_unit(Vec3 v) {
  for (int round = 0; round < kNormaliseRounds; ++round) {
    const Vec3 u = v / norm(v);
    if (u == v) break;
    v = u;
  }
  return v;
}

}  // namespace

Vec3 rpy_from_rotation(const Mat3& r) {
  // glm is column-major: r[c][k] is row k of column c
  const double r00 = r[0][0], r10 = r[0][1], r20 = r[0][2];
  const double r21 = r[1][2], r22 = r[2][2], r01 = r[1][0], r11 = r[1][1];
  const double cos_pitch = std::hypot(r00, r10);
  const double pitch = std::atan2(-r20, cos_pitch);
  if (cos_pitch < kGimbalLockCosine) return {0.0, pitch, std::atan2(-r01, r11)};
  return {std::atan2(r21, r22), pitch, std::atan2(r10, r00)};
}

BakedJoints UrdfParser::bake_frames(const std::vector<int>& order) const {
  const int n = static_cast<int>(links_.size());
  BakedJoints out;
  out.index_of.resize(static_cast<std::size_t>(n));
  out.descs.resize(static_cast<std::size_t>(n));
  out.lines.resize(static_cast<std::size_t>(n));
  std::vector<Rigid> world_from_link(static_cast<std::size_t>(n));
  std::vector<int> mesh_only;
  std::vector<Vec3> mesh_color(static_cast<std::size_t>(n), BoneStyle().color);
  out.mesh_only.assign(static_cast<std::size_t>(n), 0);
  out.world_from_link.resize(static_cast<std::size_t>(n));

  for (int i = 0; i < n; ++i) {
    const int l = order[i];
    const UrdfLink& link = links_[l];
    out.index_of[l] = i;
    JointDesc& d = out.descs[i];
    d.link.name = link.name;
    if (link.parent_joint < 0) {
      // the root link: a fixed joint named after it (made unique among the URDF joint names)
      d.name = link.name;
      while (joint_index_.count(d.name)) d.name += "_root";
      d.type = JointType::kFixed;
      d.parent = -1;
      out.lines[i] = link.line;
      world_from_link[l] = Rigid();
    } else {
      const UrdfJoint& j = joints_[link.parent_joint];
      d.name = j.name;
      d.type = j.type;
      d.parent = out.index_of[j.parent];
      out.lines[i] = j.line;
      world_from_link[l] = world_from_link[j.parent] * j.parent_from_joint;
      d.axis = stable_unit(world_from_link[l].rotation * j.axis);
      if (j.limited) {
        d.lower = {j.lower};
        d.upper = {j.upper};
      }
      if (j.mimic) out.mimic_joints += (out.mimic_joints.empty() ? "" : ", ") + in_quotes(j.name);
    }
    const Rigid& world = world_from_link[l];
    d.center = world.translation;
    out.world_from_link[i] = world.rotation;

    // shapes, rotated into the world-aligned body frame
    bool has_mesh = false;
    for (const Visual& v : link.visuals) {
      const Mat3 rotation = world.rotation * v.link_from_visual.rotation;
      const Vec3 center = world.rotation * v.link_from_visual.translation;
      Shape s;
      s.color = v.color;
      switch (v.geometry) {
        case Geometry::kBox:
          s.type = ShapeType::kBox;
          s.center = center;
          s.size = v.size;
          s.rpy = rpy_from_rotation(rotation);
          break;
        case Geometry::kSphere:
          s.type = ShapeType::kSphere;
          s.center = center;
          s.size = Vec3(v.radius);
          break;
        case Geometry::kCylinder: {
          // URDF cylinders are centred on their origin, along its z axis
          const Vec3 half = 0.5 * v.length * rotation[2];
          s.type = ShapeType::kCylinder;
          s.from = center - half;
          s.to = center + half;
          s.size = Vec3(v.radius);
          break;
        }
        case Geometry::kMesh:
          has_mesh = true;
          ++out.mesh_count;
          if (v.has_color) mesh_color[i] = v.color;
          out.meshes.push_back(
              {i, v.line, world * v.link_from_visual, v.mesh_file, v.mesh_scale, v.color});
          continue;
      }
      d.link.shapes.push_back(s);
    }
    if (has_mesh && d.link.shapes.empty()) {
      mesh_only.push_back(i);
      out.mesh_only[static_cast<std::size_t>(i)] = 1;
    }

    // mass and centre of mass from <inertial>, else from the geometry
    d.mass_given = link.has_mass;
    d.link.mass = link.mass;
    d.com_given = link.has_com;
    d.link.com_body = world.rotation * link.com_link;
  }

  // meshes stand in as bones, in the mesh's colour when it has one
  for (const int i : mesh_only) {
    BoneStyle style;
    style.color = mesh_color[i];
    const int one[] = {i};
    add_bone_geometry(out.descs, one, style);
  }
  return out;
}

}  // namespace marionette::urdf
