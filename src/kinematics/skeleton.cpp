#include "marionette/kinematics/skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace marionette {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// An axis whose length is within this of 1 is unit already: normalising it again could change its
// last bits (and format_model's text would change when read back).
constexpr double kUnitAxisSlack = 1e-15;
// Lower bound of characteristic_length(), metres: keeps caps and framing sane for a point model.
constexpr double kMinCharacteristicLength = 1e-3;

Error joint_error(const std::string& joint, const std::string& what) {
  return make_error("joint '" + joint + "': " + what);
}

// Volume-weighted centroid and total volume of a link's shapes, in the body frame.
void geometry_mass_properties(const Link& link, double& volume, Vec3& centroid) {
  volume = 0.0;
  centroid = Vec3(0.0);
  for (const Shape& s : link.shapes) {
    const double v = s.volume();
    volume += v;
    centroid += v * s.body_from_shape.translation;
  }
  if (volume > 0.0) centroid /= volume;
}

// Farthest extent of a shape from its centre, for the size estimate.
double shape_radius(const Shape& s) {
  switch (s.type) {
    case ShapeType::kBox:
      return norm(s.half_size);
    case ShapeType::kSphere:
      return s.half_size.x;
    case ShapeType::kEllipsoid:
      return std::max({s.half_size.x, s.half_size.y, s.half_size.z});
    case ShapeType::kCylinder:
      return std::hypot(s.half_size.x, s.half_size.z);
    case ShapeType::kCapsule:
      return s.half_size.x + s.half_size.z;
  }
  return 0.0;
}

}  // namespace

int joint_dof_count(JointType type) {
  switch (type) {
    case JointType::kRevolute:
    case JointType::kPrismatic:
      return 1;
    case JointType::kSpherical:
      return 3;
    case JointType::kFree:
      return 6;
    case JointType::kFixed:
      return 0;
  }
  return 0;
}

const char* joint_type_name(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kSpherical:
      return "spherical";
    case JointType::kFree:
      return "free";
    case JointType::kFixed:
      return "fixed";
  }
  return "?";
}

bool parse_joint_type(std::string_view text, JointType& out) {
  for (JointType t : {JointType::kRevolute, JointType::kPrismatic, JointType::kSpherical,
                      JointType::kFree, JointType::kFixed})
    if (text == joint_type_name(t)) {
      out = t;
      return true;
    }
  return false;
}

const char* shape_type_name(ShapeType type) {
  switch (type) {
    case ShapeType::kBox:
      return "box";
    case ShapeType::kSphere:
      return "sphere";
    case ShapeType::kEllipsoid:
      return "ellipsoid";
    case ShapeType::kCylinder:
      return "cylinder";
    case ShapeType::kCapsule:
      return "capsule";
  }
  return "?";
}

double Shape::volume() const {
  const Vec3& h = half_size;
  switch (type) {
    case ShapeType::kBox:
      return 8.0 * h.x * h.y * h.z;
    case ShapeType::kSphere:
      return 4.0 / 3.0 * kPi * h.x * h.x * h.x;
    case ShapeType::kEllipsoid:
      return 4.0 / 3.0 * kPi * h.x * h.y * h.z;
    case ShapeType::kCylinder:
      return kPi * h.x * h.x * 2.0 * h.z;
    case ShapeType::kCapsule:
      return kPi * h.x * h.x * 2.0 * h.z + 4.0 / 3.0 * kPi * h.x * h.x * h.x;
  }
  return 0.0;
}

bool Skeleton::has_limits(int k) const {
  return std::isfinite(lower_[k]) || std::isfinite(upper_[k]);
}

std::string Skeleton::dof_name(int k) const {
  const int j = dof_joint_[k];
  const int local = k - dof_offset_[j];
  switch (type_[j]) {
    case JointType::kSpherical:
      return joint_name_[j] + "." + "xyz"[local];
    case JointType::kFree: {
      static const char* const kNames[] = {"tx", "ty", "tz", "rx", "ry", "rz"};
      return joint_name_[j] + "." + kNames[local];
    }
    default:
      return joint_name_[j];
  }
}

int Skeleton::find_joint(std::string_view name) const {
  for (int i = 0; i < joint_count(); ++i)
    if (joint_name_[i] == name) return i;
  return -1;
}

int Skeleton::find_link(std::string_view name) const {
  for (int i = 0; i < link_count(); ++i)
    if (link_[i].name == name) return i;
  return -1;
}

bool Skeleton::is_ancestor(int a, int b) const {
  while (b > a) b = parent_[b];
  return b == a;
}

namespace {

// Fills a shape's derived frame and half sizes; false (with `why`) if its numbers are invalid.
bool derive_shape(Shape& s, std::string& why) {
  if (!is_finite(s.center) || !is_finite(s.rpy) || !is_finite(s.from) || !is_finite(s.to) ||
      !is_finite(s.size) || !is_finite(s.color)) {
    why = std::string(shape_type_name(s.type)) + " has a number that is not finite";
    return false;
  }
  const bool segment = s.type == ShapeType::kCylinder || s.type == ShapeType::kCapsule;
  const bool uses_xyz = s.type == ShapeType::kBox || s.type == ShapeType::kEllipsoid;
  if (!(s.size.x > 0.0) || (uses_xyz && !(s.size.y > 0.0 && s.size.z > 0.0))) {
    why = std::string(shape_type_name(s.type)) + (uses_xyz ? " sizes" : " radius") +
          " must be positive";
    return false;
  }
  if (segment) {
    const Vec3 d = s.to - s.from;
    const double len = norm(d);
    if (s.type == ShapeType::kCylinder && !(len > 0.0)) {
      why = "cylinder needs two different end points";
      return false;
    }
    // minimal rotation taking e_z to the segment direction
    Mat3 rot(1.0);
    if (len > 0.0) {
      const Vec3 dir = d / len;
      const Vec3 axis = cross(Vec3(0, 0, 1), dir);
      const double sin_a = norm(axis);
      const double angle = std::atan2(sin_a, dir.z);
      if (sin_a > 1e-12)
        rot = rotation_about_axis(axis / sin_a, angle);
      else if (dir.z < 0.0)
        rot = rotation_about_axis({1, 0, 0}, kPi);
    }
    s.body_from_shape = {rot, 0.5 * (s.from + s.to)};
    s.half_size = Vec3(s.size.x, s.size.x, 0.5 * len);
  } else {
    s.body_from_shape = {rotation_from_rpy(s.rpy), s.center};
    switch (s.type) {
      case ShapeType::kBox:
        s.half_size = 0.5 * s.size;
        break;
      case ShapeType::kSphere:
        s.half_size = Vec3(s.size.x);
        break;
      default:
        s.half_size = s.size;
        break;
    }
  }
  return true;
}

}  // namespace

Result<Skeleton> Skeleton::create(std::string name, std::vector<JointDesc> joints, double density,
                                  int* failed_joint) {
  if (failed_joint) *failed_joint = -1;
  if (joints.empty()) return make_error("a skeleton needs at least one joint");
  if (!(density > 0.0) || !std::isfinite(density))
    return make_error("density must be a positive number");

  Skeleton s;
  s.name_ = std::move(name);
  s.density_ = density;
  const int n = static_cast<int>(joints.size());
  std::set<std::string, std::less<>> joint_names, link_names;

  s.dof_offset_.push_back(0);
  for (int i = 0; i < n; ++i) {
    if (failed_joint) *failed_joint = i;
    JointDesc& d = joints[static_cast<std::size_t>(i)];
    // names and tree order
    if (d.name.empty()) return make_error("joint " + std::to_string(i) + " has no name");
    if (d.link.name.empty()) d.link.name = d.name;
    if (!joint_names.insert(d.name).second) return joint_error(d.name, "duplicate joint name");
    if (!link_names.insert(d.link.name).second)
      return joint_error(d.name, "duplicate link name '" + d.link.name + "'");
    if (i == 0 && d.parent != -1) return joint_error(d.name, "the first joint must be the root");
    if (i > 0 && d.parent == -1)
      return joint_error(d.name,
                         "only one root is allowed (first root is '" + joints[0].name + "')");
    if (i > 0 && (d.parent < 0 || d.parent >= i))
      return joint_error(d.name, "parent must come before its child");

    // geometry of the joint
    if (!is_finite(d.center)) return joint_error(d.name, "center is not finite");
    const int dofs = joint_dof_count(d.type);
    if (d.type == JointType::kRevolute || d.type == JointType::kPrismatic) {
      const double len = norm(d.axis);
      if (!std::isfinite(len)) return joint_error(d.name, "axis is not finite");
      if (len < kMinAxisLength) return joint_error(d.name, "axis has zero length");
      // a unit axis (to rounding) is kept as given, so a model written and read back is the same
      if (std::abs(len - 1.0) > kUnitAxisSlack) d.axis /= len;
    } else {
      d.axis = Vec3(0.0);
    }

    // per-DOF limits and weights
    if (!d.lower.empty() || !d.upper.empty()) {
      if (static_cast<int>(d.lower.size()) != dofs || static_cast<int>(d.upper.size()) != dofs)
        return joint_error(d.name, "expected " + std::to_string(dofs) + " limit pair(s) for a " +
                                       joint_type_name(d.type) + " joint");
    }
    if (!d.weights.empty() && static_cast<int>(d.weights.size()) != dofs)
      return joint_error(d.name, "expected " + std::to_string(dofs) + " weight(s) for a " +
                                     joint_type_name(d.type) + " joint");
    for (int k = 0; k < dofs; ++k) {
      const double lo = d.lower.empty() ? -kInf : d.lower[k];
      const double hi = d.upper.empty() ? kInf : d.upper[k];
      if (std::isnan(lo) || std::isnan(hi)) return joint_error(d.name, "limit is not a number");
      if (lo > hi) return joint_error(d.name, "lower limit is above upper limit");
      const double w = d.weights.empty() ? 1.0 : d.weights[k];
      if (!(w > 0.0) || !std::isfinite(w)) return joint_error(d.name, "weights must be positive");
      s.lower_.push_back(lo);
      s.upper_.push_back(hi);
      s.weight_.push_back(w);
      s.dof_joint_.push_back(i);
      const bool translation =
          d.type == JointType::kPrismatic || (d.type == JointType::kFree && k < 3);
      s.dof_rotation_.push_back(translation ? 0 : 1);
    }

    // link geometry and mass
    for (Shape& sh : d.link.shapes) {
      std::string why;
      if (!derive_shape(sh, why)) return joint_error(d.name, why);
    }
    double volume;
    Vec3 centroid;
    geometry_mass_properties(d.link, volume, centroid);
    if (d.mass_given) {
      if (!(d.link.mass >= 0.0) || !std::isfinite(d.link.mass))
        return joint_error(d.name, "mass must be a non-negative number");
    } else {
      d.link.mass = density * volume;
    }
    if (d.com_given) {
      if (!is_finite(d.link.com_body)) return joint_error(d.name, "com is not finite");
    } else {
      d.link.com_body = centroid;
    }

    s.joint_name_.push_back(d.name);
    s.type_.push_back(d.type);
    s.parent_.push_back(d.parent);
    s.center_.push_back(d.center);
    s.axis_.push_back(d.axis);
    s.offset_.push_back(d.parent < 0 ? d.center : d.center - joints[d.parent].center);
    s.dof_offset_.push_back(s.dof_offset_.back() + dofs);
    signed char aligned = 0;
    for (int a = 0; a < 3 && dofs == 1; ++a)
      if (std::abs(d.axis[a]) == 1.0 && d.axis[(a + 1) % 3] == 0.0 && d.axis[(a + 2) % 3] == 0.0)
        aligned = static_cast<signed char>((a + 1) * (d.axis[a] > 0 ? 1 : -1));
    s.aligned_axis_.push_back(aligned);
    const Vec3& o = s.offset_.back();
    signed char offset_axis = o == Vec3(0.0) ? 0 : -1;
    for (int a = 0; a < 3; ++a)
      if (o[a] != 0.0 && o[(a + 1) % 3] == 0.0 && o[(a + 2) % 3] == 0.0)
        offset_axis = static_cast<signed char>(a + 1);
    s.offset_axis_.push_back(offset_axis);
    s.serial_up_to_.push_back(i == 0 || (d.parent == i - 1 && s.serial_up_to_.back()));
    if (d.type == JointType::kSpherical || d.type == JointType::kFree)
      s.rotation_vector_joints_.push_back(i);
    s.given_.push_back(static_cast<char>((d.mass_given ? 1 : 0) | (d.com_given ? 2 : 0)));
    s.total_mass_ += d.link.mass;
    s.link_.push_back(std::move(d.link));
  }
  s.dof_total_ = s.dof_offset_.back();
  for (int k = 0; k < s.dof_total_; ++k)
    if (s.has_limits(k)) s.limited_dofs_.push_back(k);
  if (failed_joint) *failed_joint = -1;

  // children in CSR form, in joint order
  s.child_begin_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 1; i < n; ++i) ++s.child_begin_[s.parent_[i] + 1];
  for (int i = 0; i < n; ++i) s.child_begin_[i + 1] += s.child_begin_[i];
  s.child_index_.assign(static_cast<std::size_t>(std::max(n - 1, 0)), 0);
  std::vector<int> fill(s.child_begin_.begin(), s.child_begin_.end() - 1);
  for (int i = 1; i < n; ++i) s.child_index_[fill[s.parent_[i]]++] = i;

  // size: the extent of the rest-pose joint centres and shapes
  Vec3 lo(kInf), hi(-kInf);
  for (int i = 0; i < n; ++i) {
    lo = glm::min(lo, s.center_[i]);
    hi = glm::max(hi, s.center_[i]);
    for (const Shape& sh : s.link_[i].shapes) {
      const Vec3 c = s.center_[i] + sh.body_from_shape.translation;
      const double r = shape_radius(sh);
      lo = glm::min(lo, c - Vec3(r));
      hi = glm::max(hi, c + Vec3(r));
    }
  }
  s.characteristic_length_ = std::max(norm(hi - lo), kMinCharacteristicLength);
  return s;
}

bool planar_normal(const Skeleton& skeleton, Vec3& normal) {
  // rest axes are world axes (skeleton.hpp), and turning about parallel axes keeps them parallel
  Vec3 n(0.0);
  std::vector<Vec3> slides;
  for (int i = 0; i < skeleton.joint_count(); ++i) {
    switch (skeleton.joint_type(i)) {
      case JointType::kFixed:
        break;
      case JointType::kSpherical:
      case JointType::kFree:
        return false;
      case JointType::kPrismatic:
        slides.push_back(skeleton.axis(i));
        break;
      case JointType::kRevolute:
        if (norm(n) == 0.0)
          n = skeleton.axis(i);
        else if (norm(cross(n, skeleton.axis(i))) > kMinAxisLength)
          return false;
        break;
    }
  }
  if (norm(n) == 0.0) {
    // slides only: they must span a plane (two that are not parallel), and all lie in it
    for (std::size_t a = 1; a < slides.size() && norm(n) == 0.0; ++a)
      if (norm(cross(slides[0], slides[a])) > kMinAxisLength)
        n = cross(slides[0], slides[a]) / norm(cross(slides[0], slides[a]));
    if (norm(n) == 0.0) return false;
  }
  for (const Vec3& s : slides)
    if (std::abs(dot(n, s)) > kMinAxisLength) return false;
  normal = n;
  return true;
}

}  // namespace marionette
