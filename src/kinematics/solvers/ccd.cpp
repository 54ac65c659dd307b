// Cyclic coordinate descent [WC91, Wel93]: one step is one sweep over the joints from the last to
// the first (tip to root on every branch), each moved on its own to the value that best brings the
// pinned points it carries to their targets, with forward kinematics redone after each.
// For joint j with origin o and the pins l it carries, x_l = p_l - o, y_l = t_l - o:
//   revolute   theta = atan2(sum_l a . (x_l' x y_l'), sum_l x_l' . y_l')   (x' = x without its
//              component along the axis a): the exact minimiser of sum_l |t_l - p_l|^2
//   prismatic  d = mean_l a . (t_l - p_l) (weighted by w_l^2), also exact
//   spherical  one pin: the smallest rotation turning x onto y (exact); several pins: the
//              rotation minimising sum_l |R x_l - y_l|^2 (Wahba's problem) approached by
//              kBallPasses passes of the revolute rule about the world x, y and z axes in turn
//   free       the translation first (mean of t_l - p_l along the parent's axes), then as spherical
// Multiple pins: each joint minimises the summed squared distance of all the pins it moves, each
// times its weight squared (constraints.hpp; x_l and y_l are scaled by the weight), so a joint
// shared by two pins (a spine carrying both hands) compromises between them; pins on other
// branches are left to their own joints.
// Weights: a DOF of weight w takes the fraction min_w / w of its optimal update (stiffness, the
// usual CCD heuristic), so heavier joints move less but the method stays a descent. Limits: each
// update is clamped (componentwise on a rotation vector); a clamped 1-DOF update still lowers
// the error since the error is unimodal in the angle between the old and new values.
// Damping: each joint turns (or slides) at most max_joint_step per sweep, kDefaultMaxJointStep
// unless set. Undamped, the joints near the tip turn all the way at once and curl into their
// limits: from a bent start, chain10 reached 122 of 200 random reachable targets undamped and
// 193 of 200 with this cap (arm2: 200 of 200 both ways).
// Cannot: hold the centre of mass (it is not a point any one joint turns toward a target) or a
// link's orientation, so those constraints are refused (unsupported()). Has fixed points that are
// not solutions: a straight chain whose target lies on its own line (inside its reach) never folds,
// since every joint already points at the target.
#include <algorithm>
#include <cmath>

#include "solver_internal.hpp"

namespace marionette::solvers {
namespace {

// Passes of per-axis updates approximating the best rotation of a ball joint for several pins.
constexpr int kBallPasses = 2;
// Radians (or metres) one joint may move per sweep unless settings().max_joint_step says.
constexpr double kDefaultMaxJointStep = 0.2;

class CcdSolver final : public Solver {
 public:
  using Solver::Solver;
  const char* name() const override { return "ccd"; }

  std::string unsupported() const override {
    if (constraints_.com.enabled)
      return "ccd: cannot hold the centre of mass (it turns joints toward pinned points only)";
    if (!constraints_.orientations.empty())
      return "ccd: cannot hold a link's orientation (it turns joints toward pinned points only)";
    return {};
  }

  double step(Pose& pose) override {
    last_joint_step_ = 0.0;
    if (!constraint_problem(skeleton_, constraints_).empty()) return INFINITY;  // refused
    if (!unsupported().empty() || constraints_.pins.empty()) return residual(pose);
    const int n = skeleton_.dof_count();
    q_before_.assign(pose.q.begin(), pose.q.end());
    const double w_min = n > 0 ? *std::min_element(weights_.begin(), weights_.end()) : 1.0;
    const double cap = joint_step_cap();
    const bool limits = settings_.respect_limits;

    for (int j = skeleton_.joint_count() - 1; j >= 0; --j) {
      const JointType type = skeleton_.joint_type(j);
      if (type == JointType::kFixed) continue;
      const int k = skeleton_.dof_offset(j);
      // a joint with a held DOF stays as it is (constraints.hpp)
      bool held = false;
      for (int d = 0; d < skeleton_.dof_count(j); ++d) held = held || constraints_.is_held(k + d);
      if (held) continue;
      if (!gather(pose, j)) continue;
      const int count = static_cast<int>(x_.size());

      if (type == JointType::kFree) {
        // translation along the parent's axes (orthonormal): the mean error
        for (int a = 0; a < 3; ++a) {
          const Vec3& axis = pose.dof_axis_world[k + a];
          move_dof(pose, k + a, slide(axis) * w_min / weights_[k + a], cap, limits);
        }
        forward_kinematics(skeleton_, pose);
        if (!gather(pose, j)) continue;
      }
      switch (type) {
        case JointType::kRevolute: {
          const double theta =
              best_angle_about(pose.dof_axis_world[k], x_.data(), y_.data(), count);
          move_dof(pose, k, theta * w_min / weights_[k], cap, limits);
          break;
        }
        case JointType::kPrismatic: {
          move_dof(pose, k, slide(pose.dof_axis_world[k]) * w_min / weights_[k], cap, limits);
          break;
        }
        case JointType::kSpherical:
        case JointType::kFree: {
          const int kr = type == JointType::kFree ? k + 3 : k;
          const double w = (weights_[kr] + weights_[kr + 1] + weights_[kr + 2]) / 3.0;
          rotate_ball_joint(skeleton_, pose, j, scale_rotation(best_rotation(), w_min / w, cap),
                            limits);
          break;
        }
        case JointType::kFixed:
          break;
      }
      forward_kinematics(skeleton_, pose);
    }

    // nothing non-finite is kept
    for (int k = 0; k < n; ++k)
      if (!std::isfinite(pose.q[k])) {
        std::copy(q_before_.begin(), q_before_.end(), pose.q.begin());
        forward_kinematics(skeleton_, pose);
        return residual(pose);
      }
    recentre_rotations(skeleton_, pose.q);
    forward_kinematics(skeleton_, pose);
    for (int k = 0; k < n; ++k)
      last_joint_step_ = std::max(last_joint_step_, std::abs(pose.q[k] - q_before_[k]));
    return residual(pose);
  }

 private:
  double default_max_joint_step() const override { return kDefaultMaxJointStep; }
  // w_l (p_l - o) and w_l (t_l - o) for the pins joint j carries (w_l their weights); false if
  // none
  bool gather(const Pose& pose, int j) {
    x_.clear();
    y_.clear();
    w_.clear();
    const Vec3 o = pose.world_from_body[j].translation;
    for (const Pin& pin : constraints_.pins) {
      if (!skeleton_.is_ancestor(j, pin.link)) continue;
      x_.push_back(pin.weight * (point_world(pose, pin.link, pin.p_body) - o));
      y_.push_back(pin.weight * (pin.target - o));
      w_.push_back(pin.weight);
    }
    return !x_.empty();
  }

  // the slide along `axis` minimising sum_l w_l^2 |t_l - p_l - d axis|^2
  double slide(const Vec3& axis) const {
    double num = 0.0, den = 0.0;
    for (std::size_t l = 0; l < x_.size(); ++l) {
      num += w_[l] * dot(axis, y_[l] - x_[l]);
      den += w_[l] * w_[l];
    }
    return den > 0.0 ? num / den : 0.0;
  }

  // q_k += delta, capped and clamped; non-finite updates are dropped
  void move_dof(Pose& pose, int k, double delta, double cap, bool limits) const {
    if (!std::isfinite(delta)) return;
    if (cap > 0.0) delta = std::clamp(delta, -cap, cap);
    double v = pose.q[k] + delta;
    if (limits) v = std::clamp(v, skeleton_.lower(k), skeleton_.upper(k));
    pose.q[k] = v;
  }

  // the world rotation about the joint origin that best turns x_ onto y_
  Mat3 best_rotation() {
    if (x_.size() == 1) return minimal_rotation(x_[0], y_[0]);
    Mat3 total(1.0);
    const int count = static_cast<int>(x_.size());
    for (int pass = 0; pass < kBallPasses; ++pass)
      for (int a = 0; a < 3; ++a) {
        Vec3 axis(0.0);
        axis[a] = 1.0;
        const Mat3 r =
            rotation_about_axis(axis, best_angle_about(axis, x_.data(), y_.data(), count));
        for (Vec3& x : x_) x = r * x;
        total = r * total;
      }
    return total;
  }

  std::vector<Vec3> x_, y_;
  std::vector<double> w_;
  std::vector<double> q_before_;
};

}  // namespace

std::unique_ptr<Solver> make_ccd(const Skeleton& skeleton) {
  return std::make_unique<CcdSolver>(skeleton);
}

}  // namespace marionette::solvers
