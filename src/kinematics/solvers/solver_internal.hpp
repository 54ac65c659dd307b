// Inside the solvers: the factories make_solver dispatches to (dls is built in solver.cpp), and
// the step the Jacobian methods (transpose, pinv, sdls) share. See solvers.hpp for what each
// honours.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "marionette/kinematics/solvers.hpp"
#include "marionette/numerics/svd.hpp"

namespace marionette::solvers {

std::unique_ptr<Solver> make_transpose(const Skeleton& skeleton);
std::unique_ptr<Solver> make_pinv(const Skeleton& skeleton);
std::unique_ptr<Solver> make_sdls(const Skeleton& skeleton);
std::unique_ptr<Solver> make_ccd(const Skeleton& skeleton);
// An error message if FABRIK does not apply to the skeleton.
Result<std::unique_ptr<Solver>> make_fabrik(const Skeleton& skeleton);

// Geometry shared by the point-moving methods (ccd, fabrik).
//
// The angle about the unit `axis` that best turns the vectors x_l onto y_l (all from a point on
// the axis): the minimiser of sum_l |R(axis, theta) x_l - y_l|^2, which is
//   theta = atan2(sum_l axis . (x_l' x y_l'), sum_l x_l' . y_l'),  x' = x - (axis . x) axis.
// 0 when every x_l' or y_l' vanishes (nothing to turn).
double best_angle_about(const Vec3& axis, const Vec3* x, const Vec3* y, int count);
// The smallest rotation turning direction x onto direction y (identity if either vanishes; a half
// turn about a perpendicular axis if they are opposite).
Mat3 minimal_rotation(const Vec3& x, const Vec3& y);
// The rotation vector of `rotation` scaled by `fraction` and capped to `max_angle` (0 = no cap).
Mat3 scale_rotation(const Mat3& rotation, double fraction, double max_angle);
// Turns spherical (or free) joint i's body by the world rotation delta about its origin:
//   exp(r') = R_parent^T delta R_parent exp(r),
// then clamps r' componentwise into its limits (an approximation of the nearest allowed
// rotation) when `limits`. Leaves q alone if the result is not finite. Does not redo FK.
void rotate_ball_joint(const Skeleton& skeleton, Pose& pose, int joint, const Mat3& delta,
                       bool limits);

// The shared step of the Jacobian methods (solvers.hpp describes it): a subclass only says how
// it turns the scaled Jacobian J' = J W^(-1/2) and the clamped error e into phi = W^(1/2) dtheta.
class JacobianMethod : public Solver {
 public:
  using Solver::Solver;
  double step(Pose& pose) final;

 protected:
  // Writes phi (nf values) for the m x nf row-major J' and the m errors e; false if it cannot
  // (the step is then not taken). blocks() gives the rows of each constraint.
  virtual bool direction(const double* jp, int m, int nf, const double* e, double* phi) = 0;
  // Constraint c owns rows [blocks()[c], blocks()[c + 1]).
  const std::vector<int>& blocks() const { return blocks_; }

 private:
  std::vector<int> blocks_;
  std::vector<double> error_, dp_, jacobian_, scaled_, phi_, dtheta_, q_before_, inv_sqrt_w_,
      row_weights_;
  std::vector<int> free_;
  std::vector<char> locked_;
  ComScratch com_scratch_;
};

}  // namespace marionette::solvers
