#include "marionette/kinematics/balance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "marionette/kinematics/dls.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// The bar for holding the centre of mass still, metres.
constexpr double kComHold = 1e-6;

TEST(Balance, ConvexHullIsCounterClockwiseWithoutInteriorPoints) {
  const auto hull = convex_hull({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}, {1, 1}});
  ASSERT_EQ(hull.size(), 4u);  // the centre, the edge midpoint and the repeat are gone
  double area2 = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Point2 &a = hull[i], &b = hull[(i + 1) % hull.size()];
    area2 += a.x * b.y - a.y * b.x;
  }
  EXPECT_DOUBLE_EQ(area2, 2.0);  // positive: counter-clockwise
  EXPECT_EQ(convex_hull({{1, 2}}).size(), 1u);
  EXPECT_TRUE(convex_hull({}).empty());
}

TEST(Balance, InsideAndNearest) {
  const std::vector<Point2> square = convex_hull({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_TRUE(inside_polygon(square, {0.5, 0.5}, 0.1));
  EXPECT_FALSE(inside_polygon(square, {0.05, 0.5}, 0.1));  // inside, but within the margin
  EXPECT_FALSE(inside_polygon(square, {1.5, 0.5}, 0.0));
  const Point2 n = nearest_in_polygon(square, {2.0, 0.5}, 0.1);  // to the shrunk square's edge
  EXPECT_NEAR(n.x, 0.9, 1e-12);
  EXPECT_NEAR(n.y, 0.5, 1e-12);
  const Point2 corner = nearest_in_polygon(square, {3.0, 3.0}, 0.1);
  EXPECT_NEAR(corner.x, 0.9, 1e-12);
  EXPECT_NEAR(corner.y, 0.9, 1e-12);
  const Point2 inner = nearest_in_polygon(square, {0.4, 0.6}, 0.1);
  EXPECT_EQ(inner.x, 0.4);
  // two feet only: a segment; the nearest point lies on it
  const Point2 s = nearest_in_polygon(convex_hull({{0, 0}, {1, 0}}), {0.5, 2.0}, 0.1);
  EXPECT_NEAR(s.x, 0.5, 1e-12);
  EXPECT_NEAR(s.y, 0.0, 1e-12);
}

// The humanoid with both feet pinned where they stand.
struct Stance {
  Model model = test::load_bundled("humanoid.model");
  Pose pose{model.skeleton};
  DlsSolver solver{model.skeleton};
  int hand = model.skeleton.find_link("right_hand");

  Stance() {
    const Skeleton& s = model.skeleton;
    for (const char* foot : {"right_foot", "left_foot"}) {
      const int link = s.find_link(foot);
      // heel and toe of each foot's sole (z = 0 in the world at rest; toes point to -y)
      for (const Vec3& p : {Vec3(0, 0.04, -0.075), Vec3(0, -0.18, -0.075)})
        solver.constraints().pins.push_back({link, p, point_world(pose, link, p)});
    }
  }
};

TEST(Balance, FixedComHoldsWhileAHandIsDragged) {
  Stance st;
  const Skeleton& s = st.model.skeleton;
  const Vec3 com0 = center_of_mass(s, st.pose);
  st.solver.constraints().com = {true, com0.x, com0.y, kBalanceWeight, true};  // held rows
  const Vec3 hand0 = point_world(st.pose, st.hand, Vec3(0.0));
  st.solver.constraints().pins.push_back({st.hand, Vec3(0.0), hand0});
  double worst = 0.0;
  for (int i = 1; i <= 1000; ++i) {
    // the hand sweeps forward and up on an arc, 1000 steps
    const double a = 1.2 * i / 1000.0;
    st.solver.constraints().pins.back().target =
        hand0 + 0.35 * Vec3(0.3 * std::sin(a), -std::sin(a), 1.0 - std::cos(a));
    st.solver.step(st.pose);
    const Vec3 com = center_of_mass(s, st.pose);
    worst = std::max(worst, std::hypot(com.x - com0.x, com.y - com0.y));
  }
  EXPECT_LE(worst, kComHold);
  // the hand did move: the COM was held while the body posed
  EXPECT_GT(norm(point_world(st.pose, st.hand, Vec3(0.0)) - hand0), 0.2);
}

TEST(Balance, SupportPolygonActivatesOnlyWhenTheComWouldLeave) {
  Stance st;
  const Skeleton& s = st.model.skeleton;
  SupportBalance balance;
  // standing: the COM is over the feet, the rows stay off
  EXPECT_FALSE(update_support_balance(s, st.pose, st.solver.constraints(), balance));
  EXPECT_FALSE(st.solver.constraints().com.enabled);
  ASSERT_GE(support_polygon(st.solver.constraints(), balance.floor_height).size(), 3u);
  // lean far forward by dragging the head: the COM would leave, the rows hold it at the edge
  const int head = s.find_link("head");
  const Vec3 head0 = point_world(st.pose, head, Vec3(0.0));
  st.solver.constraints().pins.push_back({head, Vec3(0.0), head0 + Vec3(0, -0.8, -0.3)});
  bool activated = false;
  for (int i = 0; i < 400; ++i) {
    activated = update_support_balance(s, st.pose, st.solver.constraints(), balance) || activated;
    st.solver.step(st.pose);
  }
  EXPECT_TRUE(activated);
  const auto hull = support_polygon(st.solver.constraints(), balance.floor_height);
  const Vec3 com = center_of_mass(s, st.pose);
  // it stays within the polygon (its edge shrunk by the margin, give or take a step's motion)
  EXPECT_TRUE(inside_polygon(hull, {com.x, com.y}, 0.5 * balance.margin))
      << "com " << com.x << " " << com.y;
}

TEST(Balance, SupportRowsSwitchWithHysteresis) {
  // the COM rows used to switch on and off at the same boundary, flickering every step there;
  // now: on within the margin, off only once back deeper than margin + hysteresis / 2
  const Skeleton s = test::make_mixed_tree();
  Pose pose(s);
  const Vec3 com = center_of_mass(s, pose);
  const SupportBalance settings;  // margin 0.01, hysteresis 0.005
  // a square around the COM whose left edge is `depth` away from it
  const auto square = [&](double depth) {
    const double x0 = com.x - depth, y0 = com.y - 1.0;
    return convex_hull({{x0, y0}, {x0 + 2, y0}, {x0 + 2, y0 + 2}, {x0, y0 + 2}});
  };
  ComConstraint rows;
  EXPECT_FALSE(hold_com_in_polygon(s, pose, square(0.015), rows, settings));
  // within the margin: on, the target held margin + hysteresis deep
  EXPECT_TRUE(hold_com_in_polygon(s, pose, square(0.009), rows, settings));
  EXPECT_TRUE(rows.held);
  EXPECT_NEAR(rows.x, com.x + (0.015 - 0.009), 1e-12);
  // back just inside the margin: still on (before: off, and on again at the next step)
  EXPECT_TRUE(hold_com_in_polygon(s, pose, square(0.011), rows, settings));
  EXPECT_TRUE(hold_com_in_polygon(s, pose, square(0.012), rows, settings));
  // deeper than margin + hysteresis / 2: off, and stays off until within the margin again
  EXPECT_FALSE(hold_com_in_polygon(s, pose, square(0.013), rows, settings));
  EXPECT_FALSE(hold_com_in_polygon(s, pose, square(0.011), rows, settings));
  EXPECT_TRUE(hold_com_in_polygon(s, pose, square(0.0099), rows, settings));
}

TEST(Balance, AComOutsideTheFeetIsTakenToTheirCentre) {
  // the humanoid's feet held, its head pulled far to one side without balance: the COM leaves the
  // support polygon. Balance then takes it to the polygon's centroid (the feet held, the head
  // still pulled as far as that allows), and from there keeps it inside.
  Stance st;
  const Skeleton& s = st.model.skeleton;
  for (Pin& pin : st.solver.constraints().pins) pin.held = true;
  const int head = s.find_link("head");
  st.solver.constraints().pins.push_back(
      {head, Vec3(0.0), point_world(st.pose, head, Vec3(0.0)) + Vec3(0.9, 0, -0.4)});
  for (int i = 0; i < 400; ++i) st.solver.step(st.pose);
  SupportBalance balance;
  balance.release_on_pull = true;
  const auto hull = support_polygon(st.solver.constraints(), balance.floor_height);
  ASSERT_GE(hull.size(), 3u);
  const Vec3 start = center_of_mass(s, st.pose);
  ASSERT_LT(depth_in_polygon(hull, {start.x, start.y}), 0.0) << "the COM is outside";
  balance.centre = true;
  for (int i = 0; i < 600 && balance.centre; ++i) {
    update_support_balance(s, st.pose, st.solver.constraints(), balance);
    st.solver.step(st.pose);
  }
  EXPECT_FALSE(balance.centre) << "the COM reached the centre";
  const Point2 centre = polygon_centroid(hull);
  const Vec3 com = center_of_mass(s, st.pose);
  EXPECT_LE(std::hypot(com.x - centre.x, com.y - centre.y), 2 * kCentreReached);
  // the feet stayed where they are held (within the slack a moving step may take)
  const auto feet_error = [&] {
    double worst = 0.0;
    for (std::size_t i = 0; i + 1 < st.solver.constraints().pins.size(); ++i) {
      const Pin& pin = st.solver.constraints().pins[i];
      worst = std::max(worst, norm(point_world(st.pose, pin.link, pin.p_body) - pin.target));
    }
    return worst;
  };
  // while the held COM is carried to the centre the held feet give a little (the held level is
  // damped; with the humanoid's posing weights, root 1000, measured 0.45 mm; before those weights
  // it was under kHeldSlack, 0.1 mm)
  EXPECT_LE(feet_error(), 1e-3);
  // from then on the rows only act near the edge: the head pulls the COM out again, and it stays
  // inside the polygon
  double shallowest = INFINITY;
  for (int i = 0; i < 400; ++i) {
    const std::span<const double> pull = st.solver.held_pull();
    const int rows = st.solver.constraints().rows();
    const bool com_rows = st.solver.constraints().com.enabled && pull.size() == std::size_t(rows);
    update_support_balance(s, st.pose, st.solver.constraints(), balance,
                           com_rows ? &pull[rows - 2] : nullptr);
    st.solver.step(st.pose);
    if (i >= 200) {
      const Vec3 c = center_of_mass(s, st.pose);
      shallowest = std::min(shallowest, depth_in_polygon(hull, {c.x, c.y}));
    }
  }
  const Vec3 end = center_of_mass(s, st.pose);
  // held at the margin's edge, without a sawtooth: the rows stay on while the head pulls out
  EXPECT_GE(shallowest, balance.margin - 1e-4);
  EXPECT_LE(depth_in_polygon(hull, {end.x, end.y}), balance.margin + 1e-3);
  EXPECT_GT(norm(Vec3(end.x - com.x, end.y - com.y, 0.0)), 0.02) << "it moved off the centre";
  // while the held COM is carried to the centre the held feet give a little (the held level is
  // damped; with the humanoid's posing weights, root 1000, measured 0.45 mm; before those weights
  // it was under kHeldSlack, 0.1 mm)
  EXPECT_LE(feet_error(), 1e-3);
  {
    Pose settled = st.pose;
    DlsSolver still(s);
    still.set_weights(st.solver.weights());
    still.constraints() = st.solver.constraints();
    for (int i = 0; i < 200; ++i) still.step(settled);
    double worst = 0.0;
    for (std::size_t i = 0; i + 1 < still.constraints().pins.size(); ++i) {
      const Pin& pin = still.constraints().pins[i];
      worst = std::max(worst, norm(point_world(settled, pin.link, pin.p_body) - pin.target));
    }
    EXPECT_LE(worst, 1e-6) << "the feet come back";
  }
}

TEST(Balance, CentroidAndDepth) {
  const auto square = convex_hull({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  const Point2 c = polygon_centroid(square);
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.y, 1.0, 1e-12);
  // a triangle's centroid is its vertices' mean; a lopsided quadrilateral's is not
  const auto tri = convex_hull({{0, 0}, {3, 0}, {0, 3}});
  EXPECT_NEAR(polygon_centroid(tri).x, 1.0, 1e-12);
  const auto quad = convex_hull({{0, 0}, {4, 0}, {4, 1}, {0, 3}});
  // area 8: the rectangle [0,4]x[0,1] (4, centre (2, 0.5)) and the triangle (0,1),(4,1),(0,3)
  // (4, centre (4/3, 5/3))
  EXPECT_NEAR(polygon_centroid(quad).x, (4 * 2.0 + 4 * 4.0 / 3) / 8, 1e-12);
  EXPECT_NEAR(polygon_centroid(quad).y, (4 * 0.5 + 4 * 5.0 / 3) / 8, 1e-12);
  EXPECT_NEAR(depth_in_polygon(square, {0.5, 1.0}), 0.5, 1e-12);
  EXPECT_NEAR(depth_in_polygon(square, {-0.5, 1.0}), -0.5, 1e-12);
  EXPECT_EQ(depth_in_polygon(convex_hull({{0, 0}, {1, 0}}), {0.5, 0}), -INFINITY);
}

}  // namespace
}  // namespace marionette
