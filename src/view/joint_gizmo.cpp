// The joints' rings, the selected joint's limit marks and the joints at a limit (joint_gizmo.hpp).
#include "marionette/view/joint_gizmo.hpp"

#include <algorithm>
#include <cmath>

#include "marionette/view/markers.hpp"

namespace marionette {
namespace {

// An arc seen more edge-on than this (|cos| of the angle between its axis and the line of sight)
// is not grabbed: the cursor's angle about it would be ill-defined.
constexpr double kMinArcFacing = 0.2;
// A bone shorter than this fraction of the character's size has no direction of its own.
constexpr double kMinBoneFraction = 1e-6;

// A unit vector square to unit `u`.
Vec3 any_perpendicular(const Vec3& u) {
  const Vec3 e = std::abs(u.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 p = cross(u, e);
  return p / norm(p);
}

// `v` without its component along unit `u`, unit; `fallback` if nothing is left.
Vec3 square_to(const Vec3& v, const Vec3& u, const Vec3& fallback) {
  const Vec3 p = v - dot(v, u) * u;
  const double n = norm(p);
  return n > 1e-9 ? p / n : fallback;
}

}  // namespace

Vec3 JointLimitMark::arc_point(double a) const {
  return center + radius * (rotation_about_axis(axis, a) * zero);
}

bool has_ring(const Skeleton& skeleton, int joint) {
  return skeleton.joint_type(joint) != JointType::kFixed;
}

Vec3 bone_direction(const Skeleton& skeleton, const Pose& pose, int joint) {
  // toward the children's joints, else the centre of mass, in the body frame (world-aligned at
  // rest, so a child's rest offset is its body-frame offset)
  Vec3 tip(0.0);
  const auto children = skeleton.children(joint);
  for (int c : children) tip += skeleton.offset_in_parent(c);
  if (!children.empty()) tip /= static_cast<double>(children.size());
  if (norm(tip) < kMinBoneFraction * skeleton.characteristic_length())
    tip = skeleton.link(joint).com_body;
  const Mat3& rotation = pose.world_from_body[joint].rotation;
  if (norm(tip) < kMinBoneFraction * skeleton.characteristic_length()) {
    const Vec3 axis = skeleton.joint_type(joint) == JointType::kRevolute ||
                              skeleton.joint_type(joint) == JointType::kPrismatic
                          ? skeleton.axis(joint)
                          : Vec3(0, 0, 1);
    return rotation * any_perpendicular(axis);
  }
  const Vec3 d = rotation * tip;
  return d / norm(d);
}

std::vector<JointLimitMark> joint_limit_marks(const Skeleton& skeleton, const Pose& pose,
                                              const OrbitCamera& camera, const Viewport& viewport,
                                              int joint) {
  std::vector<JointLimitMark> marks;
  if (joint < 0 || joint >= skeleton.joint_count()) return marks;
  const JointType type = skeleton.joint_type(joint);
  if (type == JointType::kFixed) return marks;
  const Vec3 c = pose.world_from_body[joint].translation;
  const int parent = skeleton.parent(joint);
  const Mat3 parent_rotation = parent >= 0 ? pose.world_from_body[parent].rotation : Mat3(1.0);
  const Projection at = world_to_pixel(camera, viewport, c);
  const double radius =
      markers::kLimitArcRadius * world_per_pixel(camera, viewport, at.in_front ? at.depth : 1.0);
  const Vec3 bone = bone_direction(skeleton, pose, joint);
  const int first = skeleton.dof_offset(joint);

  auto add_arc = [&](int k, const Vec3& axis, double value) {
    JointLimitMark m;
    m.dof = k;
    m.center = c;
    m.axis = axis / norm(axis);
    m.value = value;
    const Vec3 needle = square_to(bone, m.axis, any_perpendicular(m.axis));
    m.zero = rotation_about_axis(m.axis, -value) * needle;
    m.radius = radius;
    m.limited = std::isfinite(skeleton.lower(k)) && std::isfinite(skeleton.upper(k));
    m.lower = m.limited ? skeleton.lower(k) : value - kPi;
    m.upper = m.limited ? skeleton.upper(k) : value + kPi;
    marks.push_back(m);
  };
  switch (type) {
    case JointType::kRevolute:
      add_arc(first, parent_rotation * skeleton.axis(joint), pose.q[first]);
      break;
    case JointType::kPrismatic: {
      JointLimitMark m;
      m.dof = first;
      m.rotation = false;
      m.axis = parent_rotation * skeleton.axis(joint);
      m.value = pose.q[first];
      m.center = c - m.value * m.axis;
      m.limited = std::isfinite(skeleton.lower(first)) && std::isfinite(skeleton.upper(first));
      // an unlimited slide: a guide as long as the arcs' diameter, either side
      m.lower = m.limited ? skeleton.lower(first) : m.value - 2.0 * radius;
      m.upper = m.limited ? skeleton.upper(first) : m.value + 2.0 * radius;
      marks.push_back(m);
      break;
    }
    case JointType::kSpherical:
    case JointType::kFree: {
      const int k = type == JointType::kFree ? first + 3 : first;
      for (int a = 0; a < 3; ++a) add_arc(k + a, parent_rotation[a], pose.q[k + a]);
      break;
    }
    case JointType::kFixed:
      break;
  }
  return marks;
}

bool joint_at_limit(const Skeleton& skeleton, const std::vector<double>& q, int joint) {
  for (int k = skeleton.dof_offset(joint); k < skeleton.dof_offset(joint + 1); ++k) {
    if (std::isfinite(skeleton.lower(k)) && q[k] <= skeleton.lower(k) + kAtLimit) return true;
    if (std::isfinite(skeleton.upper(k)) && q[k] >= skeleton.upper(k) - kAtLimit) return true;
  }
  return false;
}

int joint_near_pixel(const Skeleton& skeleton, const Pose& pose, const OrbitCamera& camera,
                     const Viewport& viewport, const Vec2& pixel, double radius) {
  int best = -1;
  double best_distance = radius;
  for (int i = 0; i < skeleton.joint_count(); ++i) {
    if (!has_ring(skeleton, i)) continue;
    const Projection p = world_to_pixel(camera, viewport, pose.world_from_body[i].translation);
    if (!p.in_front) continue;
    const double d = glm::length(p.pixel - pixel);
    if (d <= best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return best;
}

int arc_near_pixel(const std::vector<JointLimitMark>& marks, const OrbitCamera& camera,
                   const Viewport& viewport, const Vec2& pixel) {
  const Ray ray = pixel_ray(camera, viewport, pixel);
  int best = -1;
  double best_gap = markers::kLimitArcGrabHalfWidth;
  for (int i = 0; i < static_cast<int>(marks.size()); ++i) {
    const JointLimitMark& m = marks[static_cast<std::size_t>(i)];
    if (!m.rotation) continue;
    const Vec3 to_joint = m.center - camera.eye();
    if (std::abs(dot(m.axis, to_joint / norm(to_joint))) < kMinArcFacing) continue;
    Vec3 hit;
    if (!intersect_plane(ray, m.center, m.axis, hit)) continue;
    // the gap to the circle, in pixels at the joint's depth
    const Projection at = world_to_pixel(camera, viewport, m.center);
    if (!at.in_front) continue;
    const double gap =
        std::abs(norm(hit - m.center) - m.radius) / world_per_pixel(camera, viewport, at.depth);
    if (gap <= best_gap) {
      best_gap = gap;
      best = i;
    }
  }
  return best;
}

}  // namespace marionette
