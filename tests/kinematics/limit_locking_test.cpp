// The lock-at-limit loop (src/kinematics/limit_locking.hpp) on a hand-made one-row problem.
#include "limit_locking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace marionette {
namespace {

constexpr double kExact = 1e-12;  // radians: the loop's arithmetic is a few additions

// Three revolute joints; DOF 1 limited to [-0.1, 0.1], DOF 2 to [-two_limit, two_limit] (none if
// two_limit is 0), DOF 0 free.
Skeleton three_hinges(double two_limit) {
  std::vector<JointDesc> joints(3);
  for (int i = 0; i < 3; ++i) {
    joints[i].name = "j" + std::to_string(i);
    joints[i].parent = i - 1;
    joints[i].center = Vec3(0, 0, 0.2 * i);
    joints[i].link.shapes.push_back(Shape{});
  }
  joints[1].lower = {-0.1};
  joints[1].upper = {0.1};
  if (two_limit > 0.0) joints[2].lower = {-two_limit}, joints[2].upper = {two_limit};
  return std::move(Skeleton::create("hinges", joints)).value();
}

// The one-row problem J = (1 1 1): every DOF moves the row equally, so the least-norm step over
// the free DOF splits what remains of dp evenly between them.
struct OneRow {
  std::vector<double> jacobian{1.0, 1.0, 1.0};
  std::vector<double> q{0.0, 0.0, 0.0};
  std::vector<double> dp;
  std::vector<double> dtheta;
  std::vector<char> locked;
  std::vector<int> free;
  std::vector<std::vector<int>> resolves;  // the free DOF of each re-solve

  explicit OneRow(double wish) : dp{wish}, dtheta(3, wish / 3.0) {}

  LimitLocking run(const Skeleton& s, bool resolve_fails = false) {
    return lock_at_limits(s, q.data(), jacobian.data(), 1, dp.data(), dtheta.data(), locked, free,
                          [&](std::span<const int> f) {
                            resolves.emplace_back(f.begin(), f.end());
                            if (resolve_fails) return false;
                            for (int k : f) dtheta[k] = dp[0] / static_cast<double>(f.size());
                            return true;
                          });
  }
};

TEST(LimitLocking, NothingCrossesNothingChanges) {
  const Skeleton s = three_hinges(0.0);
  OneRow p(0.15);  // 0.05 per DOF, inside every limit
  const LimitLocking r = p.run(s);
  EXPECT_TRUE(r.solved);
  EXPECT_EQ(r.locked, 0);
  EXPECT_TRUE(p.resolves.empty());
  EXPECT_EQ(p.dp[0], 0.15);
  for (double d : p.dtheta) EXPECT_EQ(d, 0.15 / 3.0);  // as given
}

TEST(LimitLocking, LocksTheCrossingDofAndTheOthersMakeUpForIt) {
  // 0.3 each asked; DOF 1 stops at 0.1, so the other two share the remaining 0.8
  const Skeleton s = three_hinges(0.0);
  OneRow p(0.9);
  const LimitLocking r = p.run(s);
  EXPECT_TRUE(r.solved);
  EXPECT_EQ(r.locked, 1);
  ASSERT_EQ(p.resolves.size(), 1u);
  EXPECT_EQ(p.resolves[0], (std::vector<int>{0, 2}));
  EXPECT_NEAR(p.dtheta[0], 0.4, kExact);
  EXPECT_NEAR(p.dtheta[1], 0.1, kExact);
  EXPECT_NEAR(p.dtheta[2], 0.4, kExact);
  EXPECT_NEAR(p.dp[0], 0.8, kExact);  // what is left for the free DOF
}

TEST(LimitLocking, AResolveThatCrossesLocksAgain) {
  // DOF 1 stops at 0.1; the re-solve's 0.4 takes DOF 2 past 0.35, so it stops there too and
  // DOF 0 takes the remaining 0.45
  const Skeleton s = three_hinges(0.35);
  OneRow p(0.9);
  const LimitLocking r = p.run(s);
  EXPECT_TRUE(r.solved);
  EXPECT_EQ(r.locked, 2);
  ASSERT_EQ(p.resolves.size(), 2u);
  EXPECT_EQ(p.resolves[1], (std::vector<int>{0}));
  EXPECT_NEAR(p.dtheta[0], 0.45, kExact);
  EXPECT_NEAR(p.dtheta[1], 0.1, kExact);
  EXPECT_NEAR(p.dtheta[2], 0.35, kExact);
}

TEST(LimitLocking, AFailedResolveEndsTheLoop) {
  const Skeleton s = three_hinges(0.0);
  OneRow p(0.9);
  const LimitLocking r = p.run(s, /*resolve_fails=*/true);
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.locked, 1);
  EXPECT_EQ(p.resolves.size(), 1u);
}

TEST(LimitLocking, NonFiniteStepCountsAsCrossing) {
  const Skeleton s = three_hinges(0.0);
  std::vector<double> q{0.0, 0.0, 0.0}, dtheta{0.0, std::nan(""), 0.0};
  EXPECT_TRUE(crosses_limit(s, q.data(), dtheta.data()));
  dtheta[1] = 0.05;
  EXPECT_FALSE(crosses_limit(s, q.data(), dtheta.data()));
}

}  // namespace
}  // namespace marionette
