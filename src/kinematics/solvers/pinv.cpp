// Pseudoinverse [Bus04 section 5], by the SVD J' = U diag(s) V^T (svd.hpp), with a threshold:
//   phi = sum over s_i > singular_threshold * s_max of (u_i . e / s_i) v_i
// (J' = J W^(-1/2), so dtheta = W^(-1/2) J'^+ e is the least-squares step of least |W^(1/2)
// dtheta|), then at most 5deg per DOF (Buss's MaxAnglePseudoinverse). Dropping small singular
// values keeps the step bounded at a singularity, but near one (s_i just above the threshold) the
// step is large and changes abruptly as s_i crosses it: the jitter the comparison measures. The
// threshold is relative, so a constraint whose rows are small next to the others' (the COM's next
// to a hand's) can have its directions dropped and stall; and a pose that is exactly singular
// (a straight chain) is never left along the singular direction. Lower singular_threshold then.
// Honours pins, orientation pins, the COM, weights and limits (jacobian_method.cpp).
#include <cmath>

#include "solver_internal.hpp"

namespace marionette::solvers {
namespace {

constexpr double kMaxJointStep = 5.0 * kPi / 180.0;  // radians per DOF per step [Bus04 demo]

class PinvSolver final : public JacobianMethod {
 public:
  using JacobianMethod::JacobianMethod;
  const char* name() const override { return "pinv"; }

 protected:
  double default_max_joint_step() const override { return kMaxJointStep; }

  bool direction(const double* jp, int m, int nf, const double* e, double* phi) override {
    svd(jp, m, nf, svd_);
    for (int i = 0; i < nf; ++i) phi[i] = 0.0;
    const int k = svd_.k;
    if (k == 0 || !(svd_.s[0] > 0.0)) return true;  // J' = 0: nothing moves the constraints
    const double threshold = settings_.singular_threshold * svd_.s[0];
    for (int j = 0; j < k; ++j) {
      const double sigma = svd_.s[j];
      if (!(sigma > threshold)) break;  // descending
      double ue = 0.0;
      for (int r = 0; r < m; ++r) ue += svd_.u[static_cast<std::size_t>(r) * k + j] * e[r];
      const double c = ue / sigma;
      for (int i = 0; i < nf; ++i) phi[i] += c * svd_.v[static_cast<std::size_t>(i) * k + j];
    }
    return true;
  }

 private:
  Svd svd_;
};

}  // namespace

std::unique_ptr<Solver> make_pinv(const Skeleton& skeleton) {
  return std::make_unique<PinvSolver>(skeleton);
}

}  // namespace marionette::solvers
