// Balance: keeping the centre of mass over the feet.
//
// Two modes, both through the COM rows of Constraints (the assignment's augmented system with
// J-bar_xy):
//   fixed    the COM's floor projection stays where it was when balance was switched on
//            (Constraints::com with that target; the simple approximation of assignment 2.4);
//   support  the COM's projection may move freely inside the support polygon (the convex hull of
//            the pins that hold points on the floor) and is held near the polygon's edge only when
//            it would leave it: an inequality, handled by switching the COM rows on and off (an
//            active-set step, once per IK step) with hysteresis: on when the COM comes within
//            `margin` of the edge, off only when the pulled constraints no longer pull it outward
//            (the sign of their pull on the held COM rows: the inequality's multiplier), or, when
//            that pull is not known, once it is back deeper than margin + hysteresis / 2; so the
//            rows do not flicker at one boundary. A COM that starts outside is first taken to the
//            polygon's centre (`centre`).
// The COM rows are held constraints (constraints.hpp): solved before every pulled pin.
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

// The COM rows' weight in balance mode. They are held rows, so their weight only counts against
// other held rows (feet): the same as a pin's.
constexpr double kBalanceWeight = 1.0;

// Support balance: its settings, and whether the COM is still being taken to the centre.
struct SupportBalance {
  double floor_height = 0.02;      // metres: pins with targets this low are feet on the floor
  double margin = 0.01;            // metres kept between the COM and the polygon's edge
  double hysteresis = 0.005;       // metres: held this much deeper than the margin, released
                                   // once half of it is regained
  double weight = kBalanceWeight;  // the COM rows' weight while active
  bool centre = false;  // the COM started outside: hold it at the polygon's centroid until it is
                        // within kCentreReached of it (then cleared)
  bool release_on_pull = false;  // the caller passes the pulled constraints' pull on the COM rows
                                 // (hold_com_in_polygon): let go by its sign, hold at the margin
};

// How close to the centroid counts as arrived when a COM that started outside is centred, metres.
constexpr double kCentreReached = 1e-3;

// How deep p lies inside the convex polygon, metres: its distance to the nearest edge, negative
// outside (-infinity for fewer than 3 vertices).
double depth_in_polygon(const std::vector<Point2>& hull, Point2 p);

// The area centroid of a convex polygon (the vertices' mean for fewer than 3).
Point2 polygon_centroid(const std::vector<Point2>& hull);

// Sets com to keep the COM's xy in `hull`, as held rows of weight settings.weight; com.enabled
// carries the on/off state from one call to the next. Off, the rows switch on when the COM comes
// within the margin of the edge (or is outside). On, they switch off: with release_on_pull and
// `pull` (the pulled constraints' pull on the COM rows after the last step, x and y:
// DlsSolver::held_pull) when it points inside, or the COM is deeper than margin + hysteresis;
// otherwise once the COM is deeper than margin + hysteresis / 2. While on, the target is the
// nearest point of the hull shrunk by the margin (release_on_pull) or by margin + hysteresis.
// Inactive when the hull has fewer than two points. Returns whether it is active.
bool hold_com_in_polygon(const Skeleton& skeleton, const Pose& pose,
                         const std::vector<Point2>& hull, ComConstraint& com,
                         const SupportBalance& settings, const double* pull = nullptr);

// Updates c.com for support-polygon balance at the current pose: hold_com_in_polygon on `hull`
// (the first form: the polygon of c's floor pins). With settings.centre the COM is held at the
// polygon's centroid instead, until it is within kCentreReached of it (centre is then cleared).
// Without two or more support points the COM rows are left inactive. Returns whether they are
// active.
bool update_support_balance(const Skeleton& skeleton, const Pose& pose, Constraints& c,
                            SupportBalance& settings, const double* pull = nullptr);
bool update_support_balance(const Skeleton& skeleton, const Pose& pose,
                            const std::vector<Point2>& hull, Constraints& c,
                            SupportBalance& settings, const double* pull = nullptr);

}  // namespace marionette
