// IK constraints: position pins on body points, orientation pins on links, and optionally the
// centre of mass's xy.
//
// Rows, in order: 3 per pin (x, y, z of target - current), 3 per orientation pin, then 2 for the
// COM (x, y) when enabled. The error of a constraint is target minus current; its Jacobian row
// block is d(current)/dq.
//
// An orientation pin's error is the rotation vector log(R_target R^T) (world frame, radians) times
// its `length` (metres): the displacement that rotation gives a point `length` from the link's
// origin. That puts its rows in the same units as the position rows, so one damping and one
// tolerance serve both; its Jacobian rows are length * the angular Jacobian.
//
// Every constraint is either held (a hard constraint: solved first) or pulled (soft, the
// default: solved in the null space of the held ones, so that a pulled target out of reach never
// moves a held point). dls.hpp describes the priority; the other solvers treat every constraint
// as pulled (solvers.hpp).
#pragma once

#include <string>
#include <vector>

#include "marionette/kinematics/jacobian.hpp"

namespace marionette {

// An orientation pin's default length (OrientationPin::length = 0), as a fraction of
// Skeleton::characteristic_length(): one radian of error then counts as much as this share of the
// character's size of position error.
constexpr double kOrientationLengthFraction = 0.1;

// Every constraint has a weight (> 0, default 1) that scales its rows in the least-squares
// problem, so the solver minimises sum_c weight_c^2 |e_c|^2 (+ damping). Residuals and tolerances
// are always of the unweighted errors.

// Holds the world point p_body of `link` at `target`.
struct Pin {
  int link = 0;
  Vec3 p_body{0.0};
  Vec3 target{0.0};
  double weight = 1.0;
  bool held = false;  // true: a hard constraint, solved before every pulled one
};

// Holds the world orientation of `link` at `target` (world_from_body rotation).
struct OrientationPin {
  int link = 0;
  Mat3 target{1.0};
  double length = 0.0;  // metres per radian; 0 = kOrientationLengthFraction * character size
  double weight = 1.0;
  bool held = false;  // true: a hard constraint (an orientation hold)
};

// Holds the whole-body centre of mass's floor projection (x, y) at (x, y).
struct ComConstraint {
  bool enabled = false;
  double x = 0.0;
  double y = 0.0;
  double weight = 1.0;
  bool held = false;  // true: a hard constraint (balance holds it so)
};

struct Constraints {
  std::vector<Pin> pins;
  std::vector<OrientationPin> orientations;
  ComConstraint com;
  // DOF held still: held[k] != 0 keeps q_k where it is (empty, the default: none held). For a
  // chain picked out of a bigger body (TRAC-IK's chain_start and chain_end: every DOF outside the
  // chain held). The Jacobian methods see zero columns for held DOF (constraint_jacobian), dls's
  // rest pull and restarts leave them, ccd skips a joint with a held DOF, fabrik refuses.
  std::vector<char> held;

  // Whether DOF k is held (a DOF past the end of `held` is not).
  bool is_held(int k) const {
    return static_cast<std::size_t>(k) < held.size() && held[static_cast<std::size_t>(k)] != 0;
  }

  int rows() const {
    return 3 * static_cast<int>(pins.size() + orientations.size()) + (com.enabled ? 2 : 0);
  }
  int constraint_count() const {
    return static_cast<int>(pins.size() + orientations.size()) + (com.enabled ? 1 : 0);
  }
  // Whether any constraint is held.
  bool any_held() const;
};

// The largest error of the held and of the pulled constraints, metres (0 for a level without
// constraints; a NaN error counts as +infinity).
struct LevelErrors {
  double held = 0.0;
  double pulled = 0.0;
};

// Writes rows() flags, 1 for each row of a held constraint and 0 for a pulled one; returns the
// number of held rows.
int constraint_row_levels(const Constraints& c, char* held);

// The largest error of each level, from the rows() errors constraint_errors wrote.
LevelErrors level_errors(const Constraints& c, const double* errors);

// Why the constraints cannot be solved for this skeleton ("pin 0: target is not finite",
// "pin 2: no link 14"), or "" if they can: every link index in range, every number finite,
// every weight > 0, every orientation target a rotation (finite). Solvers refuse such input.
std::string constraint_problem(const Skeleton& skeleton, const Constraints& c);

// Writes rows() row weights (each constraint's weight on its rows); returns false if all are 1.
bool constraint_row_weights(const Constraints& c, double* weights);

// The length an orientation pin's rows are scaled by (its own, or the skeleton's default).
double orientation_length(const Skeleton& skeleton, const OrientationPin& pin);

// Writes rows() errors (target - current) and returns the largest Euclidean error of a single
// constraint (a pin's 3 rows, the COM's 2 rows), metres; a NaN error counts as +infinity (a
// constraint whose error cannot be measured is not met). Needs forward kinematics done for the
// pose.
double constraint_errors(const Skeleton& skeleton, const Pose& pose, const Constraints& c,
                         double* errors);

// Writes the rows() x N Jacobian (row-major), the columns of held DOF zero. Needs forward
// kinematics done for the pose.
void constraint_jacobian(const Skeleton& skeleton, const Pose& pose, const Constraints& c,
                         ComScratch& scratch, double* jacobian);

}  // namespace marionette
