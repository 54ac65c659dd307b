// .model joint blocks: the 'joint NAME TYPE' line that opens one, and the lines inside it (parent,
// center, axis, limit, weight, link, color, mass, com; the shape lines go on to
// model_file_shapes.cpp). Each may appear once per joint, colour excepted (it sets the colour of
// the shapes after it).
#include <limits>
#include <string>

#include "model_file_parser.hpp"

namespace marionette::model_format {
namespace {

// A file with more joints than this is rejected rather than built (no character needs it, and a
// runaway generator should get a clear answer instead of minutes of work).
constexpr int kMaxJoints = 100000;

}  // namespace

bool Parser::parse_joint_header() {
  if (tok_.size() != 3) return fail("expected 'joint NAME TYPE'");
  if (static_cast<int>(joints_.size()) >= kMaxJoints)
    return fail("too many joints (at most " + std::to_string(kMaxJoints) + ")");
  PendingJoint j;
  j.line = line_;
  if (!name_at(1, j.desc.name, "joint name")) return false;
  if (index_.count(j.desc.name)) return fail("duplicate joint name " + in_quotes(j.desc.name));
  if (!parse_joint_type(tok_[2], j.desc.type))
    return fail("unknown joint type " + in_quotes(tok_[2]) +
                " (expected revolute, prismatic, spherical, free or fixed)");
  j.desc.parent = joints_.empty() ? -1 : -2;  // -2: not given yet
  // DOF names as Skeleton::dof_name makes them: NAME, or NAME.x / NAME.tx for multi-DOF joints
  static const char* const kSpherical[] = {".x", ".y", ".z"};
  static const char* const kFree[] = {".tx", ".ty", ".tz", ".rx", ".ry", ".rz"};
  const int dofs = joint_dof_count(j.desc.type);
  for (int k = 0; k < dofs; ++k) {
    const std::string dof = j.desc.name + (j.desc.type == JointType::kSpherical ? kSpherical[k]
                                           : j.desc.type == JointType::kFree    ? kFree[k]
                                                                                : "");
    const auto [it, fresh] = dof_owner_.emplace(dof, static_cast<int>(joints_.size()));
    if (!fresh) {
      const PendingJoint& other = joints_[static_cast<std::size_t>(it->second)];
      return fail("DOF name " + in_quotes(dof) + " of joint " + in_quotes(j.desc.name) +
                  " is also a DOF of " + joint_type_name(other.desc.type) + " joint " +
                  in_quotes(other.desc.name) + " (line " + std::to_string(other.line) +
                  "): clips name DOFs, so no two may share a name");
    }
  }
  index_[j.desc.name] = static_cast<int>(joints_.size());
  joints_.push_back(std::move(j));
  return true;
}

bool Parser::rotational_dof(const JointDesc& d, int k) const {
  return d.type == JointType::kRevolute || d.type == JointType::kSpherical ||
         (d.type == JointType::kFree && k >= 3);
}

bool Parser::parse_joint_line(PendingJoint& j) {
  JointDesc& d = j.desc;
  const std::string_view key = tok_[0];
  const int dofs = joint_dof_count(d.type);
  const auto once = [&](bool& given) {
    if (given) return fail("duplicate " + in_quotes(key) + " for joint " + in_quotes(d.name));
    given = true;
    return true;
  };

  if (key == "parent") {
    if (!want_values(key, 1, "a parent joint name or 'none'")) return false;
    if (tok_[1] == "none") {
      if (joints_.size() > 1)
        return fail("only the first joint can be the root (it is " +
                    in_quotes(joints_.front().desc.name) + ")");
      return true;
    }
    if (joints_.size() == 1)
      return fail("the first joint is the root and cannot have a parent (use 'parent none')");
    if (tok_[1] == d.name) return fail("joint " + in_quotes(d.name) + " cannot be its own parent");
    const auto it = index_.find(std::string(tok_[1]));
    if (it == index_.end())
      return fail("parent " + in_quotes(tok_[1]) + " is not a joint defined above " +
                  in_quotes(d.name) + " (joints must come after their parent)");
    if (d.parent >= 0) return fail("duplicate 'parent' for joint " + in_quotes(d.name));
    d.parent = it->second;
    return true;
  }
  if (key == "center") {
    if (!once(j.center_given)) return false;
    if (!want_values(key, 3, "3 numbers x y z")) return false;
    return vec3_at(1, d.center, false, "a coordinate in metres");
  }
  if (key == "axis") {
    if (d.type != JointType::kRevolute && d.type != JointType::kPrismatic)
      return fail("a " + std::string(joint_type_name(d.type)) + " joint has no axis");
    if (!once(j.axis_given)) return false;
    if (!want_values(key, 3, "3 numbers x y z")) return false;
    if (!vec3_at(1, d.axis, false, "an axis component")) return false;
    if (norm(d.axis) < kMinAxisLength) return fail("axis has zero length");
    return true;
  }
  if (key == "limit") {
    if (dofs == 0) return fail("a fixed joint has no limits");
    if (!once(j.limit_given)) return false;
    const std::size_t want = 2 * static_cast<std::size_t>(dofs);
    if (!want_values(key, want,
                     dofs == 1 ? "2 numbers (lower upper)"
                               : (std::to_string(want) + " numbers (lower upper per DOF)").c_str()))
      return false;
    d.lower.resize(static_cast<std::size_t>(dofs));
    d.upper.resize(static_cast<std::size_t>(dofs));
    for (int k = 0; k < dofs; ++k) {
      const bool angle = rotational_dof(d, k);
      const char* what = angle ? "an angle (radians, or degrees as 30deg)" : "a length in metres";
      // "-inf" / "inf" leave one side of a DOF unlimited
      const std::size_t lo = 1 + 2 * static_cast<std::size_t>(k), hi = lo + 1;
      if (tok_[lo] == "-inf")
        d.lower[k] = -std::numeric_limits<double>::infinity();
      else if (!number_at(lo, d.lower[k], angle, what))
        return false;
      if (tok_[hi] == "inf")
        d.upper[k] = std::numeric_limits<double>::infinity();
      else if (!number_at(hi, d.upper[k], angle, what))
        return false;
      if (d.lower[k] > d.upper[k])
        return fail("lower limit " + in_quotes(tok_[1 + 2 * k]) + " is above upper limit " +
                    in_quotes(tok_[2 + 2 * k]));
    }
    return true;
  }
  if (key == "weight") {
    if (dofs == 0) return fail("a fixed joint has no weight");
    if (!once(j.weight_given)) return false;
    if (!want_values(key, static_cast<std::size_t>(dofs),
                     dofs == 1 ? "one number" : (std::to_string(dofs) + " numbers").c_str()))
      return false;
    d.weights.resize(static_cast<std::size_t>(dofs));
    for (int k = 0; k < dofs; ++k) {
      if (!number_at(1 + static_cast<std::size_t>(k), d.weights[k], false, "a positive weight"))
        return false;
      if (!(d.weights[k] > 0.0))
        return fail("weight must be positive, got " + in_quotes(tok_[1 + k]));
    }
    return true;
  }
  if (key == "link") {
    if (!once(j.link_given)) return false;
    if (!want_values(key, 1, "a link name")) return false;
    if (!name_at(1, d.link.name, "link name")) return false;
    for (const PendingJoint& other : joints_)
      if (&other != &j && other.desc.link.name == d.link.name)
        return fail("duplicate link name " + in_quotes(d.link.name));
    return true;
  }
  if (key == "color") {
    if (!want_values(key, 3, "3 numbers r g b in [0, 1]")) return false;
    if (!vec3_at(1, j.color, false, "a colour component in [0, 1]")) return false;
    return check_color(j.color);
  }
  if (key == "mass") {
    if (!once(d.mass_given)) return false;
    if (!want_values(key, 1, "the mass in kg")) return false;
    if (!number_at(1, d.link.mass, false, "a mass in kg")) return false;
    if (d.link.mass < 0.0) return fail("mass must not be negative, got " + in_quotes(tok_[1]));
    return true;
  }
  if (key == "com") {
    if (!once(d.com_given)) return false;
    if (!want_values(key, 3, "3 numbers x y z")) return false;
    return vec3_at(1, d.link.com_body, false, "a coordinate in metres");
  }
  ShapeType type;
  if (parse_shape_type(key, type)) return parse_shape(j, type);
  return fail("unknown keyword " + in_quotes(key));
}

bool Parser::check_color(const Vec3& c) {
  for (int k = 0; k < 3; ++k)
    if (c[k] < 0.0 || c[k] > 1.0) return fail("colour components must be in [0, 1]");
  return true;
}

}  // namespace marionette::model_format
