// Balance on the COM rows: the support polygon, its depth and centroid, and the COM rows switched
// on and off with hysteresis (balance.hpp).
#include "marionette/kinematics/balance.hpp"

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

double cross2(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Signed distance of p from the directed edge a->b, positive on its left (inside, for a CCW hull).
double edge_distance(const Point2& a, const Point2& b, const Point2& p) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  return len > 0.0 ? cross2(a, b, p) / len : 0.0;
}

Point2 nearest_on_segment(const Point2& a, const Point2& b, const Point2& p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return {a.x + t * dx, a.y + t * dy};
}

// The polygon moved inward by margin (each edge's line offset; for convex polygons the offset
// polygon is the intersection of the offset half-planes). Empty when it collapses.
std::vector<Point2> shrink(const std::vector<Point2>& hull, double margin) {
  const std::size_t n = hull.size();
  if (n < 3) return {};
  if (margin <= 0.0) return hull;
  std::vector<Point2> out;
  for (std::size_t i = 0; i < n; ++i) {
    // vertex i is where edges (i-1, i) and (i, i+1) meet; intersect their offset lines
    const Point2& a = hull[(i + n - 1) % n];
    const Point2& b = hull[i];
    const Point2& c = hull[(i + 1) % n];
    const auto inward = [&](const Point2& p, const Point2& q) {
      const double len = std::hypot(q.x - p.x, q.y - p.y);
      return Point2{-(q.y - p.y) / len * margin, (q.x - p.x) / len * margin};
    };
    const Point2 n1 = inward(a, b), n2 = inward(b, c);
    const Point2 p1{b.x + n1.x, b.y + n1.y}, p2{b.x + n2.x, b.y + n2.y};
    const Point2 d1{b.x - a.x, b.y - a.y}, d2{c.x - b.x, c.y - b.y};
    const double det = d1.x * d2.y - d1.y * d2.x;
    if (std::abs(det) < 1e-15) {
      out.push_back(p1);
      continue;
    }
    const double t = ((p2.x - p1.x) * d2.y - (p2.y - p1.y) * d2.x) / det;
    out.push_back({p1.x + t * d1.x, p1.y + t * d1.y});
  }
  // collapsed if any shrunk vertex is outside the other edges' offsets
  for (const Point2& v : out)
    for (std::size_t i = 0; i < n; ++i)
      if (edge_distance(hull[i], hull[(i + 1) % n], v) < margin - 1e-12) return {};
  return out;
}

}  // namespace

std::vector<Point2> convex_hull(std::vector<Point2> points) {
  // Andrew's monotone chain
  std::sort(points.begin(), points.end(), [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  points.erase(
      std::unique(points.begin(), points.end(),
                  [](const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }),
      points.end());
  if (points.size() < 3) return points;
  std::vector<Point2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Point2& p : points) {
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

std::vector<Point2> support_polygon(const Constraints& c, double floor_height) {
  std::vector<Point2> feet;
  for (const Pin& pin : c.pins)
    if (pin.target.z <= floor_height) feet.push_back({pin.target.x, pin.target.y});
  return convex_hull(std::move(feet));
}

bool inside_polygon(const std::vector<Point2>& hull, Point2 p, double margin) {
  if (hull.size() < 3) return false;
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (edge_distance(hull[i], hull[(i + 1) % hull.size()], p) < margin) return false;
  return true;
}

Point2 nearest_in_polygon(const std::vector<Point2>& hull, Point2 p, double margin) {
  std::vector<Point2> poly = shrink(hull, margin);
  if (poly.empty()) {
    // too small to keep the margin (or a point / segment): its centroid, or the nearest point of
    // the segment
    if (hull.size() == 2) return nearest_on_segment(hull[0], hull[1], p);
    Point2 c{0.0, 0.0};
    for (const Point2& v : hull) c.x += v.x / hull.size(), c.y += v.y / hull.size();
    return hull.empty() ? p : c;
  }
  if (inside_polygon(poly, p, 0.0)) return p;
  Point2 best = poly[0];
  double best_d2 = INFINITY;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point2 q = nearest_on_segment(poly[i], poly[(i + 1) % poly.size()], p);
    const double d2 = (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y);
    if (d2 < best_d2) best_d2 = d2, best = q;
  }
  return best;
}

double depth_in_polygon(const std::vector<Point2>& hull, Point2 p) {
  if (hull.size() < 3) return -INFINITY;
  double depth = INFINITY;
  for (std::size_t i = 0; i < hull.size(); ++i)
    depth = std::min(depth, edge_distance(hull[i], hull[(i + 1) % hull.size()], p));
  return depth;
}

Point2 polygon_centroid(const std::vector<Point2>& hull) {
  Point2 mean{0.0, 0.0};
  for (const Point2& v : hull) mean.x += v.x / hull.size(), mean.y += v.y / hull.size();
  if (hull.size() < 3) return mean;
  // triangles fanned from the mean: area-weighted centres
  double area = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Point2& a = hull[i];
    const Point2& b = hull[(i + 1) % hull.size()];
    const double t = 0.5 * cross2(mean, a, b);
    area += t;
    cx += t * (mean.x + a.x + b.x) / 3.0;
    cy += t * (mean.y + a.y + b.y) / 3.0;
  }
  return area > 0.0 ? Point2{cx / area, cy / area} : mean;
}

bool hold_com_in_polygon(const Skeleton& skeleton, const Pose& pose,
                         const std::vector<Point2>& hull, ComConstraint& com,
                         const SupportBalance& settings, const double* pull) {
  const Vec3 c = center_of_mass(skeleton, pose);
  const Point2 p{c.x, c.y};
  const double depth = depth_in_polygon(hull, p);
  const auto off = [&com] {
    com.enabled = false;
    return false;
  };
  if (hull.size() < 2) return off();
  if (!com.enabled) {
    // off: switch on within the margin
    if (depth >= settings.margin) return off();
  } else if (settings.release_on_pull && pull) {
    // on, with the pulled constraints' pull known: let go when they pull the COM inward (or it
    // is well inside anyway)
    if (depth >= settings.margin + settings.hysteresis) return off();
    Point2 inward{0.0, 0.0};
    if (hull.size() >= 3) {
      // the inward normal of the nearest edge (counter-clockwise: inside is on the left)
      double nearest = INFINITY;
      for (std::size_t i = 0; i < hull.size(); ++i) {
        const Point2& a = hull[i];
        const Point2& b = hull[(i + 1) % hull.size()];
        const double d = edge_distance(a, b, p);
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        if (d < nearest && len > 0.0) nearest = d, inward = {-(b.y - a.y) / len, (b.x - a.x) / len};
      }
    } else {
      const Point2 on = nearest_on_segment(hull[0], hull[1], p);
      inward = {on.x - p.x, on.y - p.y};
    }
    if (pull[0] * inward.x + pull[1] * inward.y > 0.0) return off();
  } else if (depth >= settings.margin + 0.5 * settings.hysteresis) {
    // on, pull unknown: switch off once back past half the hysteresis
    return off();
  }
  // held at the nearest point of the allowed region: the margin's edge when the pull tells when to
  // let go, the hysteresis deeper otherwise (half of it past the switch-off depth)
  const double keep =
      settings.release_on_pull ? settings.margin : settings.margin + settings.hysteresis;
  const Point2 target = nearest_in_polygon(hull, p, keep);
  com = {true, target.x, target.y, settings.weight, true};
  return true;
}

bool update_support_balance(const Skeleton& skeleton, const Pose& pose, Constraints& c,
                            SupportBalance& settings, const double* pull) {
  return update_support_balance(skeleton, pose, support_polygon(c, settings.floor_height), c,
                                settings, pull);
}

bool update_support_balance(const Skeleton& skeleton, const Pose& pose,
                            const std::vector<Point2>& hull, Constraints& c,
                            SupportBalance& settings, const double* pull) {
  if (settings.centre && hull.size() >= 3) {
    // a COM that started outside: held at the centroid until it gets there
    const Point2 centre = polygon_centroid(hull);
    const Vec3 com = center_of_mass(skeleton, pose);
    if (std::hypot(com.x - centre.x, com.y - centre.y) > kCentreReached) {
      c.com = {true, centre.x, centre.y, settings.weight, true};
      return true;
    }
    settings.centre = false;
    c.com.enabled = false;
  }
  return hold_com_in_polygon(skeleton, pose, hull, c.com, settings, pull);
}

}  // namespace marionette
