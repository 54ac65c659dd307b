// Selectively damped least squares [BK05], on the SVD J' = sum_i s_i u_i v_i^T (svd.hpp) of the
// scaled Jacobian J' = J W^(-1/2), with the constraints as end effectors l (3 rows per pin, 2 for
// the COM) and e clamped per effector (jacobian_method.cpp):
//   rho_lj = |J'_lj|                           (the 3-vector block of effector l, column j)
//   N_i    = sum_l |u_li|                       how far the targets ask to move along u_i
//   M_i    = (1 / s_i) sum_j |v_ji| sum_l rho_lj  how far the effectors move per unit of u_i
//   gamma_i = min(1, N_i / M_i) gamma_max        the angle budget of singular vector i
//   phi_i  = ClampMaxAbs((u_i . e / s_i) v_i, gamma_i)
//   phi    = ClampMaxAbs(sum_i phi_i, gamma_max),   gamma_max = pi / 4
// where ClampMaxAbs(w, d) scales w so that max_j |w_j| <= d. Each singular direction is damped by
// how much joint motion it costs per unit of effector motion, so no damping constant is needed.
// This is the paper's hard clamp; Buss's demo code uses the soft gamma / (gamma + max) instead.
// Singular values below kZeroSingular * s_max are skipped. Honours pins, the COM, weights (the
// gamma clamps then bound W^(1/2) dtheta) and limits (jacobian_method.cpp).
#include <algorithm>
#include <cmath>

#include "solver_internal.hpp"

namespace marionette::solvers {
namespace {

constexpr double kGammaMax = kPi / 4.0;  // radians [BK05]
// Singular values this small relative to the largest carry no direction worth taking.
constexpr double kZeroSingular = 1e-12;

// Scales w (n values) so that its largest |entry| is at most d.
void clamp_max_abs(double* w, int n, double d) {
  double biggest = 0.0;
  for (int i = 0; i < n; ++i) biggest = std::max(biggest, std::abs(w[i]));
  if (biggest > d) {
    const double s = d / biggest;
    for (int i = 0; i < n; ++i) w[i] *= s;
  }
}

class SdlsSolver final : public JacobianMethod {
 public:
  using JacobianMethod::JacobianMethod;
  const char* name() const override { return "sdls"; }

 protected:
  // gamma_max clamps the whole step already
  double default_max_joint_step() const override { return 0.0; }

  bool direction(const double* jp, int m, int nf, const double* e, double* phi) override {
    const double gamma_max = settings_.max_joint_step > 0.0 ? settings_.max_joint_step : kGammaMax;
    const std::vector<int>& rows_of = blocks();
    const int effectors = static_cast<int>(rows_of.size()) - 1;
    for (int i = 0; i < nf; ++i) phi[i] = 0.0;
    svd(jp, m, nf, svd_);
    const int k = svd_.k;
    if (k == 0 || !(svd_.s[0] > 0.0)) return true;

    // sum_l rho_lj per column j
    rho_sum_.assign(static_cast<std::size_t>(nf), 0.0);
    for (int l = 0; l < effectors; ++l)
      for (int j = 0; j < nf; ++j) {
        double n2 = 0.0;
        for (int r = rows_of[l]; r < rows_of[l + 1]; ++r) n2 += jp[r * nf + j] * jp[r * nf + j];
        rho_sum_[j] += std::sqrt(n2);
      }

    phi_i_.resize(static_cast<std::size_t>(nf));
    for (int i = 0; i < k; ++i) {
      const double sigma = svd_.s[i];
      if (!(sigma > kZeroSingular * svd_.s[0])) break;  // descending
      // alpha_i = u_i . e and N_i = sum_l |u_li|
      double alpha = 0.0, big_n = 0.0;
      for (int l = 0; l < effectors; ++l) {
        double n2 = 0.0;
        for (int r = rows_of[l]; r < rows_of[l + 1]; ++r) {
          const double u = svd_.u[static_cast<std::size_t>(r) * k + i];
          alpha += u * e[r];
          n2 += u * u;
        }
        big_n += std::sqrt(n2);
      }
      // M_i = (1 / s_i) sum_j |v_ji| sum_l rho_lj
      double big_m = 0.0;
      for (int j = 0; j < nf; ++j)
        big_m += std::abs(svd_.v[static_cast<std::size_t>(j) * k + i]) * rho_sum_[j];
      big_m /= sigma;
      const double gamma = big_m > 0.0 ? std::min(1.0, big_n / big_m) * gamma_max : gamma_max;
      // the pseudoinverse response along v_i, clamped to its budget
      const double c = alpha / sigma;
      for (int j = 0; j < nf; ++j) phi_i_[j] = c * svd_.v[static_cast<std::size_t>(j) * k + i];
      clamp_max_abs(phi_i_.data(), nf, gamma);
      for (int j = 0; j < nf; ++j) phi[j] += phi_i_[j];
    }
    clamp_max_abs(phi, nf, gamma_max);
    return true;
  }

 private:
  Svd svd_;
  std::vector<double> rho_sum_, phi_i_;
};

}  // namespace

std::unique_ptr<Solver> make_sdls(const Skeleton& skeleton) {
  return std::make_unique<SdlsSolver>(skeleton);
}

}  // namespace marionette::solvers
