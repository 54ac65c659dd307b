// Balance: keeping the centre of mass over the feet.
//
// Two modes, both through the COM rows of Constraints (the assignment's augmented system with
// J-bar_xy):
//   fixed    the COM's floor projection stays where it was when balance was switched on
//            (Constraints::com with that target; the simple approximation of assignment 2.4);
//   support  the COM's projection may move freely inside the support polygon (the convex hull of
//            the pins that hold points on the floor) and is held at the polygon's edge only when
//            it would leave it: an inequality, handled by activating the COM rows only while the
//            COM is outside the polygon shrunk by a margin (an active-set step, once per IK step).
#pragma once

#include <vector>

#include "marionette/kinematics/constraints.hpp"

namespace marionette {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

// The convex hull of the points, counter-clockwise, without repeated or collinear points (one or
// two points for degenerate input, none for none).
std::vector<Point2> convex_hull(std::vector<Point2> points);

// The support polygon: the hull of the xy of every pin target at most floor_height above z = 0.
std::vector<Point2> support_polygon(const Constraints& c, double floor_height);

// Whether p is inside the convex polygon by at least margin (fewer than 3 vertices: never).
bool inside_polygon(const std::vector<Point2>& hull, Point2 p, double margin);

// The point of the polygon shrunk by margin nearest to p (p itself when inside). For a polygon
// too small to shrink by margin, its centroid.
Point2 nearest_in_polygon(const std::vector<Point2>& hull, Point2 p, double margin);

// The COM rows' weight in balance mode: high enough that dragging a hand with small damping moves
// the held COM by well under a micrometre per step (the rows' singular values are ~0.1 m/rad,
// damping leaks ~delta / (w sigma)^2 of each step into them).
constexpr double kBalanceWeight = 30.0;

struct SupportBalance {
  double floor_height = 0.02;      // metres: pins with targets this low are feet on the floor
  double margin = 0.01;            // metres kept between the COM and the polygon's edge
  double weight = kBalanceWeight;  // the COM rows' weight while active
};

// Sets com to keep the COM's xy in `hull`: active (weight settings.weight, target the nearest
// point of the hull shrunk by the margin) while the COM is outside the shrunk hull, inactive
// inside or when the hull has fewer than two points. Returns whether it is active.
bool hold_com_in_polygon(const Skeleton& skeleton, const Pose& pose,
                         const std::vector<Point2>& hull, ComConstraint& com,
                         const SupportBalance& settings);

// Updates c.com for support-polygon balance at the current pose: active (target: the nearest point
// of the shrunk polygon) while the COM's xy is outside, inactive inside. Without two or more
// support points there is no polygon to keep to and the COM rows are left inactive. Returns
// whether they are active.
bool update_support_balance(const Skeleton& skeleton, const Pose& pose, Constraints& c,
                            const SupportBalance& settings);

}  // namespace marionette
