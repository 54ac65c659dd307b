// Why a pin misses its target (pin_diagnosis.hpp). The first-order test: with the rows' errors e,
// held rows asked for no motion (dp_h = 0) and pulled rows for all of theirs (dp_p = e_p), the
// two-level DLS step (dls_system.hpp) with a tiny damping over the DOF left free gives J dq, and
//   share = |J_p dq| / |e_p|
// is how much of the pulled error it removes. A DOF at a limit that this step would push past it
// is stopped and the step solved again, until none is.
#include "marionette/kinematics/pin_diagnosis.hpp"

#include <cmath>
#include <vector>

#include "dls_system.hpp"

namespace marionette {
namespace {

// The step's damping relative to the sum of J W^-1 J^T's diagonal: small enough to be a
// least-squares step, large enough that a direction the chain has nearly lost (a chain pointing
// straight at a target out of reach: singular) counts as stuck, as the solver's damped steps
// find it.
constexpr double kProbeDamping = 1e-3;
// How close to a limit a DOF counts as at it: radians (metres for a slide).
constexpr double kAtLimit = 1e-7;

}  // namespace

const char* pin_miss_text(PinMiss miss) {
  switch (miss) {
    case PinMiss::kNone:
      return "";
    case PinMiss::kMoving:
      return "moving";
    case PinMiss::kOutOfReach:
      return "out of reach";
    case PinMiss::kJointLimit:
      return "at a joint limit";
    case PinMiss::kHeldBack:
      return "held by another pin";
    case PinMiss::kHeldConflict:
      return "held pins conflict";
  }
  return "";
}

double reducible_share(const Skeleton& skeleton, const Pose& pose, const Constraints& c,
                       std::span<const double> weights, bool limits) {
  const int m = c.rows(), n = skeleton.dof_count();
  if (m == 0 || n == 0) return 0.0;
  std::vector<double> e(static_cast<std::size_t>(m)), jac(static_cast<std::size_t>(m) * n);
  std::vector<char> held(static_cast<std::size_t>(m));
  constraint_errors(skeleton, pose, c, e.data());
  ComScratch scratch;
  constraint_jacobian(skeleton, pose, c, scratch, jac.data());
  constraint_row_levels(c, held.data());
  std::vector<double> dp(e);
  double pulled2 = 0.0, scale = 0.0;
  for (int r = 0; r < m; ++r) {
    if (held[r])
      dp[r] = 0.0;
    else
      pulled2 += e[r] * e[r];
    for (int k = 0; k < n; ++k) scale += jac[r * n + k] * jac[r * n + k] / weights[k];
  }
  if (!(pulled2 > 0.0) || !(scale > 0.0)) return 0.0;
  std::vector<char> stopped(static_cast<std::size_t>(n), 0);
  std::vector<double> dq(static_cast<std::size_t>(n), 0.0);
  DlsSystem system;
  for (int pass = 0; pass <= n; ++pass) {
    // the free DOF's columns
    std::vector<int> free;
    for (int k = 0; k < n; ++k)
      if (!stopped[k]) free.push_back(k);
    const int nf = static_cast<int>(free.size());
    if (nf == 0) return 0.0;
    std::vector<double> cj(static_cast<std::size_t>(m) * nf), w(nf), iw(nf), x(nf), jd(m);
    for (int f = 0; f < nf; ++f) {
      for (int r = 0; r < m; ++r) cj[r * nf + f] = jac[r * n + free[f]];
      w[f] = weights[free[f]];
      iw[f] = 1.0 / w[f];
    }
    DlsProblem p;
    p.jacobian = cj.data();
    p.m = m;
    p.n = nf;
    p.w = w.data();
    p.inv_w = iw.data();
    p.unit = false;
    p.dp = dp.data();
    p.held = held.data();
    p.held_damping = p.pulled_damping = kProbeDamping * scale;
    if (!system.solve(p, x.data(), jd.data())) return 0.0;
    std::fill(dq.begin(), dq.end(), 0.0);
    for (int f = 0; f < nf; ++f) dq[free[f]] = x[f];
    // a DOF at a limit that the step pushes past it stops
    bool more = false;
    if (limits)
      for (int k : skeleton.limited_dofs()) {
        if (stopped[k]) continue;
        if ((pose.q[k] <= skeleton.lower(k) + kAtLimit && dq[k] < 0.0) ||
            (pose.q[k] >= skeleton.upper(k) - kAtLimit && dq[k] > 0.0))
          stopped[k] = 1, more = true;
      }
    if (!more) break;
  }
  double gained2 = 0.0;
  for (int r = 0; r < m; ++r) {
    if (held[r]) continue;
    const double jd = dot_n(jac.data() + static_cast<std::size_t>(r) * n, dq.data(), n);
    gained2 += jd * jd;
  }
  return std::sqrt(gained2 / pulled2);
}

PinMiss diagnose_pin(const Skeleton& skeleton, const Pose& pose, const Constraints& c,
                     std::span<const double> weights, int index, double tolerance) {
  if (index < 0 || index >= static_cast<int>(c.pins.size())) return PinMiss::kNone;
  Pin pin = c.pins[static_cast<std::size_t>(index)];
  if (!(norm(pin.target - point_world(pose, pin.link, pin.p_body)) > tolerance))
    return PinMiss::kNone;
  // the pin alone, pulled: out of reach, or at a limit
  const bool held = pin.held;
  pin.held = false;
  Constraints alone;
  alone.pins.push_back(pin);
  if (reducible_share(skeleton, pose, alone, weights, false) < kStuckShare)
    return PinMiss::kOutOfReach;
  if (reducible_share(skeleton, pose, alone, weights, true) < kStuckShare)
    return PinMiss::kJointLimit;
  // with every held constraint but itself: held back (a pulled pin) or in conflict (a held one)
  Constraints with_held;
  with_held.pins.push_back(pin);
  for (std::size_t i = 0; i < c.pins.size(); ++i)
    if (c.pins[i].held && static_cast<int>(i) != index) with_held.pins.push_back(c.pins[i]);
  for (const OrientationPin& o : c.orientations)
    if (o.held) with_held.orientations.push_back(o);
  if (c.com.enabled && c.com.held) with_held.com = c.com;
  if (with_held.rows() > 3 &&
      reducible_share(skeleton, pose, with_held, weights, true) < kStuckShare)
    return held ? PinMiss::kHeldConflict : PinMiss::kHeldBack;
  return PinMiss::kMoving;
}

}  // namespace marionette
