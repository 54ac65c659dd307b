#include "marionette/kinematics/balance.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  st.solver.constraints().com = {true, com0.x, com0.y, kBalanceWeight};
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
  const SupportBalance balance;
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

}  // namespace
}  // namespace marionette
