// The lock-at-limit loop's pass that locks; the loop itself and its maths are in
// limit_locking.hpp.
#include "limit_locking.hpp"

namespace marionette {

int lock_crossing(const Skeleton& skeleton, const double* q, const double* jacobian, int m,
                  double* dp, double* dtheta, char* locked, std::vector<int>& free) {
  const int n = skeleton.dof_count();
  int count = 0;
  for (int k : skeleton.limited_dofs()) {
    if (locked[k]) continue;
    const double wanted = q[k] + dtheta[k];
    const double at = within_limits(skeleton, k, wanted);
    if (at == wanted) continue;
    locked[k] = 1;
    ++count;
    const double step = at - q[k];  // a local: dp's stores cannot then change it
    dtheta[k] = step;
    for (int r = 0; r < m; ++r) dp[r] -= jacobian[r * n + k] * step;
  }
  if (count == 0) return 0;  // free is as it was
  // the DOF left free
  free.clear();
  for (int k = 0; k < n; ++k)
    if (!locked[k]) free.push_back(k);
  return count;
}

}  // namespace marionette
