// Capsules between joints for skeletons without geometry; see bone_geometry.hpp.
#include "marionette/formats/bone_geometry.hpp"

#include <algorithm>
#include <limits>

namespace marionette {
namespace {

// Children closer than this to their parent's centre (a fraction of the skeleton's size) get no
// bone: a zero-length capsule would be a sphere hidden inside the parent's.
constexpr double kMinBoneLengthFraction = 1e-6;

// The diagonal of the box around the rest joint centres, metres (at least BoneStyle::kMinSize).
double skeleton_size(std::span<const JointDesc> joints) {
  const double inf = std::numeric_limits<double>::infinity();
  Vec3 lo(inf), hi(-inf);
  for (const JointDesc& d : joints) {
    lo = glm::min(lo, d.center);
    hi = glm::max(hi, d.center);
  }
  return joints.empty() ? BoneStyle::kMinSize : std::max(norm(hi - lo), BoneStyle::kMinSize);
}

}  // namespace

double bone_radius(std::span<const JointDesc> joints, const BoneStyle& style) {
  return style.radius_fraction * skeleton_size(joints);
}

int add_bone_geometry(std::vector<JointDesc>& joints, std::span<const int> links,
                      const BoneStyle& style) {
  const double radius = bone_radius(joints, style);
  const double min_length = kMinBoneLengthFraction * skeleton_size(joints);
  const int n = static_cast<int>(joints.size());
  int added = 0;
  for (const int i : links) {
    JointDesc& d = joints[static_cast<std::size_t>(i)];
    // one capsule per child, thinner for short bones
    bool has_child = false;
    for (int c = i + 1; c < n; ++c) {
      if (joints[static_cast<std::size_t>(c)].parent != i) continue;
      has_child = true;
      const Vec3 to = joints[static_cast<std::size_t>(c)].center - d.center;
      const double length = norm(to);
      if (length < min_length) continue;
      Shape s;
      s.type = ShapeType::kCapsule;
      s.from = Vec3(0.0);
      s.to = to;
      s.size = Vec3(std::min(radius, BoneStyle::kMaxRadiusPerLength * length));
      s.color = style.color;
      d.link.shapes.push_back(s);
      ++added;
    }
    // a leaf: a ball at the joint, as thick as the bone that leads to it
    if (!has_child) {
      double r = radius;
      if (d.parent >= 0) {
        const double length = norm(d.center - joints[static_cast<std::size_t>(d.parent)].center);
        if (length >= min_length) r = std::min(radius, BoneStyle::kMaxRadiusPerLength * length);
      }
      Shape s;
      s.type = ShapeType::kSphere;
      s.center = Vec3(0.0);
      s.size = Vec3(r);
      s.color = style.color;
      d.link.shapes.push_back(s);
      ++added;
    }
  }
  return added;
}

int add_bone_geometry(std::vector<JointDesc>& joints, const BoneStyle& style) {
  std::vector<int> empty;
  for (int i = 0; i < static_cast<int>(joints.size()); ++i)
    if (joints[static_cast<std::size_t>(i)].link.shapes.empty()) empty.push_back(i);
  return add_bone_geometry(joints, empty, style);
}

}  // namespace marionette
