// FABRIK, forward and backward reaching IK [AL11], for one pin on a serial chain, mapped back to
// joint values. With the chain's moving joints o_0..o_{m-1} (root to tip, those carrying the
// pinned link), the pinned point as node m, d_i = |P_{i+1} - P_i| and target t, one step is:
//   |t - P_0| >= sum_i d_i (out of reach): P_{i+1} = P_i + d_i (t - P_i) / |t - P_i|, i = 0..m-1
//   otherwise one iteration: backward  P_m = t,   P_i = P_{i+1} + d_i (P_i - P_{i+1}) / |.|
//                            forward   P_0 = o_0, P_{i+1} = P_i + d_i (P_{i+1} - P_i) / |.|
// then, root to tip, joint i is turned so that the next node (its current position, after the
// joints before it have turned) points from o_i toward P_{i+1}: about its axis (best_angle_about)
// for a revolute joint, by the smallest rotation for a spherical one, clamped into its limits,
// with forward kinematics after each.
// Where this is well defined, and so where make_fabrik accepts a skeleton: a serial chain (no
// joint has two children) whose moving joints are either all spherical, or all revolute with
// parallel axes (a planar chain: every node then moves in a plane normal to the axis, so the
// positions are computed in that plane and the mapping reproduces them exactly when no limit
// binds). Fixed joints may sit anywhere. Prismatic and free joints, trees and non-parallel hinges
// are refused: FABRIK's positions could not be met by such joints.
// Cannot: more than one pin, orientation pins or the centre of mass (unsupported()); joint weights
// (ignored); limits only by clamping during the mapping, not Aristidou's cone constraints, so a
// chain held by its limits converges like CCD rather than like FABRIK. A spherical joint's twist
// about the segment is left as it was.
#include <algorithm>
#include <cmath>
#include <string>

#include "solver_internal.hpp"

namespace marionette::solvers {
namespace {

// Segments shorter than this (metres) have no direction.
constexpr double kTinySegment = 1e-12;

class FabrikSolver final : public Solver {
 public:
  FabrikSolver(const Skeleton& skeleton, bool planar, const Vec3& axis)
      : Solver(skeleton), planar_(planar), axis_(axis) {}
  const char* name() const override { return "fabrik"; }

  std::string unsupported() const override {
    if (constraints_.com.enabled) return "fabrik: cannot hold the centre of mass";
    if (!constraints_.orientations.empty()) return "fabrik: cannot hold a link's orientation";
    if (constraints_.pins.size() != 1)
      return "fabrik: needs exactly one pin (" + std::to_string(constraints_.pins.size()) +
             " given)";
    for (int k = 0; k < skeleton_.dof_count(); ++k)
      if (constraints_.is_held(k))
        return "fabrik: cannot hold DOF still (it moves the whole chain to the pin)";
    return {};
  }

  double step(Pose& pose) override {
    last_joint_step_ = 0.0;
    if (!constraint_problem(skeleton_, constraints_).empty()) return INFINITY;  // refused
    if (!unsupported().empty()) return residual(pose);
    const Pin& pin = constraints_.pins[0];
    chain_.clear();
    for (int j = 0; j < skeleton_.joint_count(); ++j)
      if (skeleton_.joint_type(j) != JointType::kFixed && skeleton_.is_ancestor(j, pin.link))
        chain_.push_back(j);
    const int m = static_cast<int>(chain_.size());
    if (m == 0) return residual(pose);
    q_before_.assign(pose.q.begin(), pose.q.end());

    // nodes (projected into the chain's plane when planar) and segment lengths
    nodes_.resize(static_cast<std::size_t>(m) + 1);
    lengths_.resize(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) nodes_[i] = project(pose.world_from_body[chain_[i]].translation);
    nodes_[m] = project(point_world(pose, pin.link, pin.p_body));
    double reach = 0.0;
    for (int i = 0; i < m; ++i) reach += lengths_[i] = norm(nodes_[i + 1] - nodes_[i]);
    const Vec3 target = project(pin.target);
    const Vec3 base = nodes_[0];

    if (norm(target - base) >= reach) {
      // out of reach: the chain straightened toward the target
      for (int i = 0; i < m; ++i) nodes_[i + 1] = toward(nodes_[i], target, lengths_[i]);
    } else {
      nodes_[m] = target;
      for (int i = m - 1; i >= 0; --i) nodes_[i] = toward(nodes_[i + 1], nodes_[i], lengths_[i]);
      nodes_[0] = base;
      for (int i = 0; i < m; ++i) nodes_[i + 1] = toward(nodes_[i], nodes_[i + 1], lengths_[i]);
    }

    // map back: each joint turns its next node toward the new position
    for (int i = 0; i < m; ++i) {
      const int j = chain_[i];
      const Vec3 o = pose.world_from_body[j].translation;
      const Vec3 next = i + 1 < m ? pose.world_from_body[chain_[i + 1]].translation
                                  : point_world(pose, pin.link, pin.p_body);
      const Vec3 x = project(next) - project(o);
      const Vec3 y = nodes_[i + 1] - project(o);
      if (norm(x) < kTinySegment || norm(y) < kTinySegment) continue;
      if (skeleton_.joint_type(j) == JointType::kRevolute) {
        const int k = skeleton_.dof_offset(j);
        const double theta = best_angle_about(pose.dof_axis_world[k], &x, &y, 1);
        double v = pose.q[k] + theta;
        if (settings_.respect_limits) v = std::clamp(v, skeleton_.lower(k), skeleton_.upper(k));
        if (std::isfinite(v)) pose.q[k] = v;
      } else {
        rotate_ball_joint(skeleton_, pose, j, minimal_rotation(x, y), settings_.respect_limits);
      }
      forward_kinematics(skeleton_, pose);
    }

    // nothing non-finite is kept
    for (double v : pose.q)
      if (!std::isfinite(v)) {
        std::copy(q_before_.begin(), q_before_.end(), pose.q.begin());
        forward_kinematics(skeleton_, pose);
        return residual(pose);
      }
    recentre_rotations(skeleton_, pose.q);
    forward_kinematics(skeleton_, pose);
    for (std::size_t k = 0; k < pose.q.size(); ++k)
      last_joint_step_ = std::max(last_joint_step_, std::abs(pose.q[k] - q_before_[k]));
    return residual(pose);
  }

 private:
  double default_max_joint_step() const override { return 0.0; }  // none: it is not used
  // p without its component along the chain's axis (planar chains); p itself otherwise
  Vec3 project(const Vec3& p) const { return planar_ ? p - dot(axis_, p) * axis_ : p; }

  // the point at distance d from `from` toward `to` (`to` itself if they coincide)
  static Vec3 toward(const Vec3& from, const Vec3& to, double d) {
    const Vec3 v = to - from;
    const double len = norm(v);
    return len > kTinySegment ? from + v * (d / len) : to;
  }

  bool planar_;
  Vec3 axis_;
  std::vector<int> chain_;
  std::vector<Vec3> nodes_;
  std::vector<double> lengths_;
  std::vector<double> q_before_;
};

}  // namespace

Result<std::unique_ptr<Solver>> make_fabrik(const Skeleton& skeleton) {
  int revolute = 0, spherical = 0;
  Vec3 axis(0.0);
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    const std::string who = "fabrik: joint '" + skeleton.joint_name(j) + "'";
    if (skeleton.children(j).size() > 1)
      return make_error(who + " has " + std::to_string(skeleton.children(j).size()) +
                        " children; fabrik needs a serial chain");
    switch (skeleton.joint_type(j)) {
      case JointType::kFixed:
        break;
      case JointType::kSpherical:
        ++spherical;
        break;
      case JointType::kRevolute:
        // at rest every frame is aligned with the world, and parallel hinges stay parallel
        if (revolute++ == 0)
          axis = skeleton.axis(j);
        else if (norm(cross(axis, skeleton.axis(j))) > kMinAxisLength)  // not parallel
          return make_error(who + ": revolute axes are not all parallel; fabrik needs a planar " +
                            "chain of hinges (or only spherical joints)");
        break;
      case JointType::kPrismatic:
      case JointType::kFree:
        return make_error(who + " is " + joint_type_name(skeleton.joint_type(j)) +
                          "; fabrik handles revolute and spherical joints only");
    }
  }
  if (revolute > 0 && spherical > 0)
    return make_error(
        "fabrik: the chain mixes revolute and spherical joints; fabrik needs all hinges "
        "parallel or all spherical");
  if (revolute + spherical == 0) return make_error("fabrik: the skeleton has no moving joint");
  return std::unique_ptr<Solver>(std::make_unique<FabrikSolver>(skeleton, revolute > 0, axis));
}

}  // namespace marionette::solvers
