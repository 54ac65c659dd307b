// Jacobian transpose [Bus04 section 4], with Buss's greedy step length:
//   phi   = J'^T e                       (J' = J W^(-1/2), so dtheta = W^-1 J^T e)
//   alpha = <e, J' phi> / <J' phi, J' phi>   the step along phi that minimises |e - alpha J' phi|
//                                            for the linearised model
//   phi  <- alpha phi, then at most 30deg per DOF (Buss's MaxAngleJtranspose)
// alpha is undefined when J' phi = 0 (e is orthogonal to every column of J'): no step then.
// Honours pins, the COM, weights and limits (jacobian_method.cpp). Converges only linearly, with a
// rate set by the condition number of J J^T: slow on long chains, in exchange for being cheap.
#include <cmath>

#include "solver_internal.hpp"

namespace marionette::solvers {
namespace {

constexpr double kMaxJointStep = 30.0 * kPi / 180.0;  // radians per DOF per step [Bus04 demo]

class TransposeSolver final : public JacobianMethod {
 public:
  using JacobianMethod::JacobianMethod;
  const char* name() const override { return "transpose"; }

 protected:
  double default_max_joint_step() const override { return kMaxJointStep; }

  bool direction(const double* jp, int m, int nf, const double* e, double* phi) override {
    // phi = J'^T e, then J' phi
    for (int i = 0; i < nf; ++i) phi[i] = 0.0;
    for (int r = 0; r < m; ++r)
      for (int i = 0; i < nf; ++i) phi[i] += jp[r * nf + i] * e[r];
    double e_dot_jphi = 0.0, jphi2 = 0.0;
    for (int r = 0; r < m; ++r) {
      double s = 0.0;
      for (int i = 0; i < nf; ++i) s += jp[r * nf + i] * phi[i];
      e_dot_jphi += e[r] * s;
      jphi2 += s * s;
    }
    if (!(jphi2 > 0.0) || !std::isfinite(jphi2)) return false;
    const double alpha = e_dot_jphi / jphi2;
    for (int i = 0; i < nf; ++i) phi[i] *= alpha;
    return true;
  }
};

}  // namespace

std::unique_ptr<Solver> make_transpose(const Skeleton& skeleton) {
  return std::make_unique<TransposeSolver>(skeleton);
}

}  // namespace marionette::solvers
