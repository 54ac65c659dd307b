// Skeleton: the immutable description of an articulated character.
//
// Joints and links are one-to-one: joint i moves link i relative to link parent(i). They are stored
// in flat arrays in topological order, parent(i) < i, parent(0) == -1 (the single root), so forward
// kinematics is one loop and Jacobians walk ancestors backwards (the assignment's mu is parent(),
// its lambda is children()).
//
// Rest pose (q = 0): every body frame is aligned with the world axes and sits at its joint centre
// c_i, so world_from_body_i = translate(c_i) at rest, the joint is at the body origin, and a joint
// axis u_i is the same vector in the world and in the parent's body frame. Link geometry is given
// in the body frame. Importers from formats with rotated frames (URDF) bake the rotation into the
// geometry.
//
// Degrees of freedom (q is one vector, each joint owns dof_count(i) entries from dof_offset(i)):
//   revolute   1: angle about u_i (radians)
//   prismatic  1: displacement along u_i (metres)
//   spherical  3: rotation vector r (exponential map) of the body relative to its rest orientation
//   free       6: translation (x, y, z in the parent frame), then a rotation vector as spherical
//   fixed      0
#pragma once

#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/numerics/math.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

enum class JointType { kRevolute, kPrismatic, kSpherical, kFree, kFixed };

// DOF owned by a joint of this type.
int joint_dof_count(JointType type);
const char* joint_type_name(JointType type);
// Parses "revolute", "prismatic", "spherical", "free", "fixed"; false if unknown.
bool parse_joint_type(std::string_view text, JointType& out);

// A vector shorter than this (unitless, or metres) has no direction: a joint or arc axis that
// short is zero, and two unit axes whose cross product is that short are parallel.
constexpr double kMinAxisLength = 1e-9;

// The colour of a shape whose model gives none: light grey, RGB in [0, 1].
constexpr Vec3 kDefaultShapeColor{0.7, 0.7, 0.7};

enum class ShapeType { kBox, kSphere, kEllipsoid, kCylinder, kCapsule };
const char* shape_type_name(ShapeType type);

// A primitive in its link's body frame, described by the numbers a model file holds (so a file
// round-trips exactly); Skeleton::create derives body_from_shape and half_size from them.
struct Shape {
  ShapeType type = ShapeType::kBox;
  Vec3 center{0.0};  // box, sphere, ellipsoid: centre in the body frame
  Vec3 rpy{0.0};     // box, ellipsoid: orientation, roll-pitch-yaw (R = Rz Ry Rx), radians
  Vec3 from{0.0};    // cylinder, capsule: the ends of the axis segment in the body frame
  Vec3 to{0.0};
  Vec3 size{0.1};  // box: full extents; ellipsoid: semi-axes; sphere, cylinder, capsule: x = radius
  Vec3 color = kDefaultShapeColor;  // RGB in [0, 1]

  // derived: the shape frame is centred on the primitive, cylinders and capsules along its z axis
  Rigid body_from_shape;
  Vec3 half_size{0.0};  // box: half extents; ellipsoid: semi-axes; sphere: (r, r, r);
                        // cylinder, capsule: (r, r, half the segment length)

  double volume() const;
};

struct Link {
  std::string name;
  std::vector<Shape> shapes;
  double mass = 0.0;   // kilograms
  Vec3 com_body{0.0};  // centre of mass in the body frame
};

// The building description of one joint and the link it moves; see Skeleton::create.
struct JointDesc {
  std::string name;
  JointType type = JointType::kRevolute;
  int parent = -1;                   // index of the parent joint, -1 for the root
  Vec3 center{0.0};                  // c_i, world position at rest
  Vec3 axis{0, 0, 1};                // u_i, unit (revolute, prismatic)
  std::vector<double> lower, upper;  // per DOF; empty = unlimited
  std::vector<double> weights;       // per DOF; empty = 1
  Link link;
  bool mass_given = false;  // when false, the mass is the geometry's volume times the density
  bool com_given = false;   // when false, com_body is the volume-weighted centroid of the geometry
};

class Skeleton {
 public:
  // Default density for links without a given mass (kg/m^3, about that of the human body).
  static constexpr double kDefaultDensity = 1000.0;

  // Validates and builds: names unique and non-empty, parent(i) < i with exactly one root at 0,
  // axes non-zero (normalised here), lower <= upper, weights > 0, finite numbers, sizes > 0.
  // Errors name the joint: "joint 'elbow': axis has zero length".
  // If failed_joint is given, it receives the index of the joint an error is about (-1 if none).
  static Result<Skeleton> create(std::string name, std::vector<JointDesc> joints,
                                 double density = kDefaultDensity, int* failed_joint = nullptr);

  const std::string& name() const { return name_; }
  int joint_count() const { return static_cast<int>(parent_.size()); }
  int link_count() const { return joint_count(); }
  int dof_count() const { return dof_total_; }

  // per joint
  const std::string& joint_name(int i) const { return joint_name_[i]; }
  JointType joint_type(int i) const { return type_[i]; }
  int parent(int i) const { return parent_[i]; }
  std::span<const int> parents() const { return parent_; }
  std::span<const int> children(int i) const {
    return {child_index_.data() + child_begin_[i], child_index_.data() + child_begin_[i + 1]};
  }
  const Vec3& center(int i) const { return center_[i]; }
  const Vec3& axis(int i) const { return axis_[i]; }
  // c_i - c_parent (c_i for the root): the joint's rest offset in its parent's body frame
  const Vec3& offset_in_parent(int i) const { return offset_[i]; }
  int dof_offset(int i) const { return dof_offset_[i]; }
  int dof_count(int i) const { return dof_offset_[i + 1] - dof_offset_[i]; }
  // For a revolute or prismatic joint whose axis is +-x, +-y or +-z: +-(1 + index of the axis);
  // 0 for any other axis. Forward kinematics takes a cheaper path for aligned axes.
  int aligned_axis(int i) const { return aligned_axis_[i]; }
  // 0 if offset_in_parent(i) is zero, 1 + a if it lies along e_a, -1 otherwise (forward kinematics
  // skips the rotation of a zero offset and takes one column for an aligned one)
  int offset_axis(int i) const { return offset_axis_[i]; }
  // whether the ancestors of joint i are the joints 0 .. i (a serial chain up to it)
  bool serial_up_to(int i) const { return serial_up_to_[i] != 0; }
  // the per-joint arrays behind the accessors above, for hot loops (forward kinematics)
  std::span<const JointType> joint_types() const { return type_; }
  std::span<const Vec3> offsets_in_parent() const { return offset_; }
  std::span<const int> dof_offsets() const { return dof_offset_; }  // joint_count() + 1 entries
  std::span<const signed char> aligned_axes() const { return aligned_axis_; }
  std::span<const signed char> offset_axes() const { return offset_axis_; }

  // per DOF
  int dof_joint(int k) const { return dof_joint_[k]; }
  // true if DOF k rotates about its axis, false if it translates along it
  bool dof_is_rotation(int k) const { return dof_rotation_[k] != 0; }
  double lower(int k) const { return lower_[k]; }
  double upper(int k) const { return upper_[k]; }
  bool has_limits(int k) const;
  // the DOF with at least one finite limit, in order
  std::span<const int> limited_dofs() const { return limited_dofs_; }
  // the spherical and free joints (whose rotation vectors may need re-centring)
  std::span<const int> rotation_vector_joints() const { return rotation_vector_joints_; }
  double weight(int k) const { return weight_[k]; }
  std::span<const double> lower_limits() const { return lower_; }
  std::span<const double> upper_limits() const { return upper_; }
  std::span<const double> weights() const { return weight_; }
  // "elbow" for 1-DOF joints, "shoulder.x" / ".y" / ".z" (and "root.tx"...) for multi-DOF ones
  std::string dof_name(int k) const;

  // per link
  const Link& link(int i) const { return link_[i]; }
  double total_mass() const { return total_mass_; }
  // whether link i's mass / com was given (else derived from geometry)
  bool mass_given(int i) const { return (given_[i] & 1) != 0; }
  bool com_given(int i) const { return (given_[i] & 2) != 0; }
  double density() const { return density_; }

  // -1 if there is no joint / link of that name
  int find_joint(std::string_view name) const;
  int find_link(std::string_view name) const;

  // A length that stands for the character's size: the largest distance between any two joint
  // centres or geometry extents at rest (at least 1e-3 m). Solver caps and camera framing scale
  // with it.
  double characteristic_length() const { return characteristic_length_; }

  // Whether `a` is an ancestor of `b` (or the same joint).
  bool is_ancestor(int a, int b) const;

 private:
  Skeleton() = default;

  std::string name_;
  std::vector<std::string> joint_name_;
  std::vector<JointType> type_;
  std::vector<int> parent_;
  std::vector<int> child_begin_;  // CSR: children of i are child_index_[child_begin_[i] .. [i+1])
  std::vector<int> child_index_;
  std::vector<Vec3> center_, axis_, offset_;
  std::vector<int> dof_offset_;  // size joint_count + 1
  std::vector<signed char> aligned_axis_, offset_axis_;
  std::vector<int> limited_dofs_, rotation_vector_joints_;
  std::vector<int> dof_joint_;
  std::vector<char> dof_rotation_, serial_up_to_;
  std::vector<double> lower_, upper_, weight_;
  std::vector<Link> link_;
  std::vector<char> given_;  // bit 0: mass given, bit 1: com given
  double total_mass_ = 0.0;
  double density_ = kDefaultDensity;
  double characteristic_length_ = 1.0;
  int dof_total_ = 0;
};

// Whether the skeleton is a planar mechanism: no spherical or free joint, every revolute axis
// parallel to one direction and every prismatic axis perpendicular to it, so that every body
// point moves in a plane with that normal. Writes the unit normal (the first revolute axis, or the
// prismatic axes' common normal); false without a moving joint or when the axes disagree.
bool planar_normal(const Skeleton& skeleton, Vec3& normal);

}  // namespace marionette
