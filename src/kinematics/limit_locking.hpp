// The lock-at-limit loop of the Jacobian-based solvers (dls.cpp, solvers/jacobian_method.cpp),
// private to the kinematics layer. For the m x n Jacobian J (row-major), the pose q, the rows'
// wished motion dp and a step dtheta already solved over every DOF, it repeats until no free DOF
// would cross a limit:
//   for each free DOF k with q_k + dtheta_k outside [lo_k, hi_k]:
//     dtheta_k = clamp(q_k + dtheta_k, lo_k, hi_k) - q_k,  lock k,  dp -= J_k dtheta_k
//   re-solve dtheta over the DOF still free, for what remains of dp
// So the locked DOF stop at their limits and the others make up for them.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include "marionette/kinematics/skeleton.hpp"

namespace marionette {

// What lock_at_limits did.
struct LimitLocking {
  bool solved = true;  // false if a re-solve failed (dtheta of the free DOF is then unspecified)
  int locked = 0;      // DOF locked at a limit
};

// Where DOF k goes for q_k + dtheta_k = wanted once its limits are applied (NaN stays NaN, so a
// non-finite step counts as crossing).
inline double within_limits(const Skeleton& skeleton, int k, double wanted) {
  return std::clamp(wanted, skeleton.lower(k), skeleton.upper(k));
}

// Whether q + dtheta takes any DOF past one of its limits (inline: every step asks).
inline bool crosses_limit(const Skeleton& skeleton, const double* q, const double* dtheta) {
  bool crosses = false;
  for (int k : skeleton.limited_dofs()) {
    const double wanted = q[k] + dtheta[k];
    crosses = crosses || within_limits(skeleton, k, wanted) != wanted;
  }
  return crosses;
}

// One pass of the loop: locks the unlocked DOF that q + dtheta takes past a limit (locked[k] = 1)
// at that limit and takes their motion off dp; returns how many it locked. If it locked any, it
// then lists the DOF still unlocked in `free` (ascending; allocates only when it grows).
int lock_crossing(const Skeleton& skeleton, const double* q, const double* jacobian, int m,
                  double* dp, double* dtheta, char* locked, std::vector<int>& free);

// The whole loop. `locked` (n entries) and `free` are the caller's workspace; resolve(free)
// solves dtheta again over the DOF listed in `free` (never empty) from the current dp, and
// returns false if it cannot (which ends the loop). Nothing is touched when no DOF crosses.
template <class Resolve>
LimitLocking lock_at_limits(const Skeleton& skeleton, const double* q, const double* jacobian,
                            int m, double* dp, double* dtheta, std::vector<char>& locked,
                            std::vector<int>& free, Resolve&& resolve) {
  LimitLocking result;
  if (!crosses_limit(skeleton, q, dtheta)) return result;
  locked.assign(static_cast<std::size_t>(skeleton.dof_count()), 0);
  for (;;) {
    // lock the DOF that would cross a limit at it; their motion to it comes off dp
    const int now = lock_crossing(skeleton, q, jacobian, m, dp, dtheta, locked.data(), free);
    result.locked += now;
    if (now == 0 || free.empty()) return result;
    // re-solve over the free DOF
    if (!resolve(std::span<const int>(free))) {
      result.solved = false;
      return result;
    }
  }
}

}  // namespace marionette
