#include "marionette/kinematics/dls.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string_view>

#include "test_models.hpp"

namespace marionette {
namespace {

// Reachable targets must be met to this, metres (the bar).
constexpr double kConvergedTolerance = 1e-9;
// After settling on an unreachable target, further steps may move q by at most this (radians).
constexpr double kSettledJointMotion = 1e-9;

bool all_finite(const std::vector<double>& q) {
  for (double v : q)
    if (!std::isfinite(v)) return false;
  return true;
}

// Where p_body of `link` lands at a random pose within half the joint ranges: a target the model
// can reach. (DLS is a local method: from a straight start, targets that need the chain folded
// against its limits can end in a local minimum; restarts from random seeds handle those.)
Vec3 reachable_target(const Skeleton& s, int link, const Vec3& p_body, std::mt19937& rng) {
  Pose pose(s);
  pose.q = test::random_q(s, rng, 1.5, 0.5);
  forward_kinematics(s, pose);
  return point_world(pose, link, p_body);
}

TEST(Dls, Arm2ReachesRandomTargetsOverDetermined) {
  // one pin = 3 rows > 2 DOF: the N x N system
  const Model m = test::load_bundled("arm2.model");
  const Skeleton& s = m.skeleton;
  const int forearm = s.find_link("forearm");
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    DlsSolver solver(s);
    solver.settings().tolerance = kConvergedTolerance;
    const Vec3 tip(0.7, 0, 0);
    solver.constraints().pins.push_back({forearm, tip, reachable_target(s, forearm, tip, rng)});
    Pose pose(s);
    const SolveResult r = solver.solve(pose);
    EXPECT_TRUE(r.converged) << "trial " << trial << " residual " << r.residual;
    EXPECT_LE(r.residual, kConvergedTolerance);
    EXPECT_FALSE(solver.last_step().under_determined);
  }
}

TEST(Dls, Arm2TwoPinsOverDetermined) {
  // pins on the elbow end of the upper arm and on the forearm tip, from one reachable pose
  const Model m = test::load_bundled("arm2.model");
  const Skeleton& s = m.skeleton;
  const int upper = s.find_link("upper_arm"), fore = s.find_link("forearm");
  Pose goal(s);
  goal.q = {0.6, -1.1};
  forward_kinematics(s, goal);
  DlsSolver solver(s);
  solver.settings().tolerance = kConvergedTolerance;
  solver.constraints().pins = {{upper, {0.8, 0, 0}, point_world(goal, upper, {0.8, 0, 0})},
                               {fore, {0.7, 0, 0}, point_world(goal, fore, {0.7, 0, 0})}};
  Pose pose(s);
  const SolveResult r = solver.solve(pose);
  EXPECT_TRUE(r.converged) << r.residual;
  EXPECT_EQ(solver.last_step().rows, 6);
  EXPECT_FALSE(solver.last_step().under_determined);
  EXPECT_NEAR(pose.q[0], 0.6, 1e-8);
  EXPECT_NEAR(pose.q[1], -1.1, 1e-8);
}

TEST(Dls, Chain10OnePinUnderDetermined) {
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int tip_link = s.find_link("link10");
  std::mt19937 rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    DlsSolver solver(s);
    solver.settings().tolerance = kConvergedTolerance;
    const Vec3 tip(0, 0, 0.2);
    solver.constraints().pins.push_back({tip_link, tip, reachable_target(s, tip_link, tip, rng)});
    Pose pose(s);  // straight up: a singular start
    const SolveResult r = solver.solve(pose);
    EXPECT_TRUE(r.converged) << "trial " << trial << " residual " << r.residual;
    EXPECT_TRUE(solver.last_step().under_determined);
    EXPECT_EQ(solver.last_step().rows, 3);
    for (int k = 0; k < s.dof_count(); ++k) {
      EXPECT_GE(pose.q[k], s.lower(k));
      EXPECT_LE(pose.q[k], s.upper(k));
    }
  }
}

TEST(Dls, UnreachableTargetSettlesAtClosestPose) {
  // arm2 reaches 1.5 m from the shoulder at (0, 0, 1); a target 3 m out along x is unreachable,
  // and the closest pose is the arm straight toward it, 1.5 m short.
  const Model m = test::load_bundled("arm2.model");
  const Skeleton& s = m.skeleton;
  const int fore = s.find_link("forearm");
  for (double damping : {1e-6, 1e-3, 1e-1}) {
    DlsSolver solver(s);
    solver.settings().damping = damping;
    // no restarts: their time budget would cut the solve short on a loaded machine
    solver.settings().restarts = false;
    solver.constraints().pins.push_back({fore, {0.7, 0, 0}, {3.0, 0, 1.0}});
    Pose pose(s);
    pose.q = {0.3, 0.4};
    forward_kinematics(s, pose);
    const SolveResult r = solver.solve(pose);
    EXPECT_FALSE(r.converged);
    EXPECT_NEAR(r.residual, 1.5, 1e-6) << "damping " << damping;
    ASSERT_TRUE(all_finite(pose.q));
    // settled: more steps neither move the joints nor change the residual
    const std::vector<double> settled = pose.q;
    double last = r.residual;
    for (int i = 0; i < 100; ++i) {
      const double res = solver.step(pose);
      EXPECT_LE(res, last + 1e-12);
      last = res;
    }
    for (int k = 0; k < s.dof_count(); ++k)
      EXPECT_NEAR(pose.q[k], settled[k], kSettledJointMotion) << "damping " << damping;
  }
}

TEST(Dls, UnreachableFromSingularStartWithTinyDamping) {
  // chain10 starts straight up (singular) and is asked to reach far past its tip: no NaN, and the
  // residual never grows from one step to the next
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  DlsSolver solver(s);
  solver.settings().damping = 1e-9;
  solver.constraints().pins.push_back({s.find_link("link10"), {0, 0, 0.2}, {0.1, 0, 5.0}});
  Pose pose(s);
  double last = solver.residual(pose);
  for (int i = 0; i < 500; ++i) {
    const double res = solver.step(pose);
    ASSERT_TRUE(all_finite(pose.q)) << "step " << i;
    ASSERT_LE(res, last + 1e-12) << "step " << i;
    last = res;
  }
  // straight up is the closest pose: 5.0 - 2.1 (tip height) away, 0.1 to the side
  EXPECT_NEAR(last, std::hypot(0.1, 5.0 - 2.1), 1e-3);
}

TEST(Dls, JointLimitsAreRespected) {
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  DlsSolver solver(s);
  // a target below the base makes every joint want to fold past 120 degrees
  solver.constraints().pins.push_back({s.find_link("link10"), {0, 0, 0.2}, {0.0, 0, -1.0}});
  Pose pose(s);
  pose.q.assign(10, 0.3);
  forward_kinematics(s, pose);
  for (int i = 0; i < 300; ++i) {
    solver.step(pose);
    for (int k = 0; k < s.dof_count(); ++k) {
      ASSERT_GE(pose.q[k], s.lower(k));
      ASSERT_LE(pose.q[k], s.upper(k));
    }
  }
}

TEST(Dls, ComConstraintHoldsTheCentreOfMass) {
  const Skeleton s = test::make_mixed_tree();
  DlsSolver solver(s);
  solver.settings().tolerance = kConvergedTolerance;
  Pose pose(s);
  const Vec3 com0 = center_of_mass(s, pose);
  solver.constraints().com = {true, com0.x + 0.05, com0.y - 0.03};
  const SolveResult r = solver.solve(pose);
  EXPECT_TRUE(r.converged) << r.residual;
  const Vec3 com = center_of_mass(s, pose);
  EXPECT_NEAR(com.x, com0.x + 0.05, kConvergedTolerance);
  EXPECT_NEAR(com.y, com0.y - 0.03, kConvergedTolerance);
}

TEST(Dls, HeavyJointsMoveLess) {
  // one pin on chain10's tip asks for a small move. Unweighted, the base joint (lever ~2 m) moves
  // ~10x more than the tip joint (lever 0.2 m); with w_1 = 100 it moves ~10x less.
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int link = s.find_link("link10");
  for (double heavy : {1.0, 100.0}) {
    DlsSolver solver(s);
    std::vector<double> w(10, 1.0);
    w[0] = heavy;
    solver.set_weights(w);
    Pose pose(s);
    pose.q.assign(10, 0.1);
    forward_kinematics(s, pose);
    const Vec3 tip = point_world(pose, link, {0, 0, 0.2});
    solver.constraints().pins.push_back({link, {0, 0, 0.2}, tip + Vec3(-1e-3, 0, 0)});
    const std::vector<double> q0 = pose.q;
    solver.step(pose);
    const double d0 = std::abs(pose.q[0] - q0[0]), d9 = std::abs(pose.q[9] - q0[9]);
    if (heavy == 1.0) {
      EXPECT_GT(d0, d9);  // unweighted, the joint farthest from the tip moves most
    } else {
      EXPECT_LT(d0, d9);  // 100 times heavier, it moves less than the tip joint
    }
  }
}

TEST(Dls, WeightsSplitAMoveInTheInverseRatio) {
  // two revolute joints on one axis at one centre have equal Jacobian columns j, so a small tip
  // move asks only for dtheta_1 + dtheta_2 = s; minimising w_1 dtheta_1^2 + w_2 dtheta_2^2 under
  // it (the assignment's |W dtheta|) gives dtheta_1 / dtheta_2 = w_2 / w_1 exactly
  constexpr double kRatioTolerance =
      1e-6;  // relative (rounding: the ratio does not depend on delta)
  // a fixed base, then revolute a and b about z at the origin, b carrying a 1 m capsule
  std::vector<JointDesc> joints(3);
  const char* names[] = {"base", "a", "b"};
  for (int i = 0; i < 3; ++i) {
    joints[i].name = joints[i].link.name = names[i];
    joints[i].parent = i - 1;
    joints[i].axis = {0, 0, 1};
    joints[i].link.shapes.emplace_back();
  }
  joints[0].type = JointType::kFixed;
  joints[0].link.shapes[0].size = Vec3(0.1);  // a box
  joints[1].link.shapes[0].type = ShapeType::kSphere;
  joints[1].link.shapes[0].size = Vec3(0.01);
  Shape& capsule = joints[2].link.shapes[0];
  capsule.type = ShapeType::kCapsule;
  capsule.to = {1, 0, 0};
  capsule.size = Vec3(0.05);
  Result<Skeleton> made = Skeleton::create("twin", std::move(joints));
  ASSERT_TRUE(made.ok()) << made.error();
  const Skeleton& s = *made;
  const int tip = s.find_link("b");
  for (const auto& [w1, w2] : {std::pair{1.0, 1.0}, {1.0, 4.0}, {10.0, 1.0}, {3.0, 7.0}}) {
    DlsSolver solver(s);
    solver.settings().damping = 1e-4;
    solver.set_weights(std::vector<double>{w1, w2});
    Pose pose(s);
    forward_kinematics(s, pose);
    const Vec3 target = point_world(pose, tip, {1, 0, 0}) + Vec3(0, 1e-4, 0);
    solver.constraints().pins.push_back({tip, {1, 0, 0}, target});
    solver.step(pose);
    ASSERT_NE(pose.q[1], 0.0);
    EXPECT_NEAR(pose.q[0] / pose.q[1], w2 / w1, kRatioTolerance * w2 / w1)
        << "weights " << w1 << ", " << w2;
  }
}

TEST(Dls, OrientationPinHoldsWhileAPointPinIsDragged) {
  // a 4-link spatial revolute chain: the tip link's orientation is pinned, its tip point dragged
  // along a small circle; the orientation must stay within 1e-6 rad throughout
  const Skeleton s = test::make_chain(JointType::kRevolute, 6);
  Pose pose(s);
  pose.q = {0.2, -0.3, 0.4, 0.1, -0.2, 0.3};
  forward_kinematics(s, pose);
  const int tip = s.link_count() - 1;
  const Vec3 p_body(0.05, 0.1, 0.25);
  DlsSolver solver(s);
  solver.settings().damping = 1e-6;
  const Mat3 held = pose.world_from_body[tip].rotation;
  solver.constraints().orientations.push_back({tip, held, 0.0});
  const Vec3 start = point_world(pose, tip, p_body);
  solver.constraints().pins.push_back({tip, p_body, start});
  double worst_angle = 0.0;
  for (int i = 1; i <= 400; ++i) {
    const double a = 0.01 * i;
    solver.constraints().pins[0].target =
        start + 0.02 * Vec3(std::sin(a), 1.0 - std::cos(a), 0.5 * std::sin(a));
    for (int k = 0; k < 5; ++k) solver.step(pose);
    const Vec3 r = log_so3(held * glm::transpose(pose.world_from_body[tip].rotation));
    worst_angle = std::max(worst_angle, norm(r));
  }
  EXPECT_LE(worst_angle, 1e-6);
  EXPECT_LE(solver.residual(pose), 1e-6);  // and the point followed its target
}

TEST(Dls, RestPullLeavesRedundantJointsNearerRest) {
  // chain10 starts zig-zagged (far from rest in the null space of its tip pin); the tip is
  // dragged out to the side and back. Without the pull the zig-zag stays; with it the redundant
  // joints end much closer to the rest pose, and the pin is still met.
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int link = s.find_link("link10");
  const auto distance_from_rest = [&](double pull) {
    DlsSolver solver(s);
    solver.settings().rest_pull = pull;
    Pose pose(s);
    for (int k = 0; k < 10; ++k) pose.q[k] = k % 2 == 0 ? 0.5 : -0.45;
    forward_kinematics(s, pose);
    const Vec3 start = point_world(pose, link, {0, 0, 0.2});
    solver.constraints().pins.push_back({link, {0, 0, 0.2}, start});
    for (int i = 0; i <= 200; ++i) {
      const double t = i <= 100 ? i / 100.0 : (200 - i) / 100.0;  // out and back
      solver.constraints().pins[0].target = start + Vec3(0.6 * t, 0, -0.4 * t);
      for (int k = 0; k < 4; ++k) solver.step(pose);
    }
    for (int k = 0; k < 200; ++k) solver.step(pose);  // released: settle
    EXPECT_LE(solver.residual(pose), 1e-6) << "pull " << pull;
    double d = 0.0;
    for (double v : pose.q) d += v * v;
    return std::sqrt(d);
  };
  const double without = distance_from_rest(0.0);
  const double with = distance_from_rest(0.1);
  EXPECT_LT(with, 0.5 * without) << "without " << without << ", with " << with;
}

TEST(Dls, RestartsFindWhatOneAttemptMisses) {
  // the chain10 target from a folded pose that leaves a single DLS run in a local minimum
  // against its joint limits (found by the random-target test): restarts reach it
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int link = s.find_link("link10");
  const Vec3 target(-0.384312, 0, -1.36661);
  for (bool restarts : {false, true}) {
    DlsSolver solver(s);
    solver.settings().restarts = restarts;
    solver.settings().budget_ms = 200.0;
    solver.settings().tolerance = 1e-6;
    solver.constraints().pins.push_back({link, {0, 0, 0.2}, target});
    Pose pose(s);
    const SolveResult r = solver.solve(pose);
    if (restarts) {
      EXPECT_TRUE(r.converged) << r.residual << " after " << r.attempts << " attempts";
      EXPECT_GT(r.attempts, 1);
    } else {
      EXPECT_FALSE(r.converged);
      EXPECT_EQ(r.attempts, 1);
    }
    for (int k = 0; k < s.dof_count(); ++k) {
      EXPECT_GE(pose.q[k], s.lower(k));
      EXPECT_LE(pose.q[k], s.upper(k));
    }
  }
}

TEST(Dls, TwoSolversGiveTheSameSteps) {
  // deterministic: the same steps from the same start (allocations are counted by
  // dls_alloc_test.cpp, its own binary)
  const Model m = test::load_bundled("chain10.model");
  DlsSolver a(m.skeleton), b(m.skeleton);
  const Pin pin{m.skeleton.find_link("link10"), {0, 0, 0.2}, {0.5, 0, 1.5}};
  a.constraints().pins.push_back(pin);
  b.constraints().pins.push_back(pin);
  Pose pa(m.skeleton), pb(m.skeleton);
  for (int i = 0; i < 10; ++i) a.step(pa), b.step(pb);
  EXPECT_EQ(pa.q, pb.q);  // deterministic
}

// --- issue 17's solver items: each failed on the code before the fix

TEST(Dls, NonFiniteTargetsAreRefusedNotConverged) {
  // a NaN error used to count as 0 (std::max keeps the old value), so a NaN target "converged"
  // with residual 0; it is +infinity now, and the solvers refuse such constraints
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int tip = s.find_link("link10");
  for (const Vec3& bad : {Vec3(NAN, 0, 1), Vec3(0, INFINITY, 1), Vec3(0, 0, -INFINITY)}) {
    Constraints c;
    c.pins.push_back({tip, {0, 0, 0.2}, bad});
    std::vector<double> errors(3);
    Pose pose(s);
    EXPECT_EQ(constraint_errors(s, pose, c, errors.data()), INFINITY);
    EXPECT_NE(constraint_problem(s, c), "");
    for (std::string_view name : solver_names()) {
      Result<std::unique_ptr<Solver>> made = make_solver(name, s);
      ASSERT_TRUE(made.ok());
      Solver& solver = **made;
      solver.constraints() = c;
      const std::vector<double> q0 = pose.q;
      EXPECT_EQ(solver.step(pose), INFINITY) << name;
      const SolveResult r = solver.solve(pose);
      EXPECT_FALSE(r.converged) << name;
      EXPECT_EQ(r.residual, INFINITY) << name;
      EXPECT_EQ(pose.q, q0) << name << ": a refused solve leaves the pose";
    }
  }
  // the COM and an orientation target too
  DlsSolver solver(s);
  solver.constraints().com = {true, NAN, 0.0};
  Pose pose(s);
  EXPECT_FALSE(solver.solve(pose).converged);
  solver.constraints().com = {};
  Mat3 r(1.0);
  r[1][2] = NAN;
  solver.constraints().orientations.push_back({tip, r, 0.0});
  EXPECT_EQ(solver.solve(pose).residual, INFINITY);
}

TEST(Dls, ResidualIsTheTrueDistanceWithoutDof) {
  // a model with no DOF and a point 8.66 m from its target used to report "converged, residual 0"
  std::vector<JointDesc> joints(1);
  joints[0].name = joints[0].link.name = "a";
  joints[0].type = JointType::kFixed;
  joints[0].link.shapes.emplace_back();
  Result<Skeleton> made = Skeleton::create("still", std::move(joints));
  ASSERT_TRUE(made.ok()) << made.error();
  const Skeleton& s = *made;
  const double distance = std::sqrt(75.0);  // |(5, 5, 5)|
  for (std::string_view name : solver_names()) {
    Result<std::unique_ptr<Solver>> solver = make_solver(name, s);
    if (!solver) continue;  // fabrik: no chain to reach with
    (*solver)->constraints().pins.push_back({0, {0, 0, 0}, {5, 5, 5}});
    Pose pose(s);
    EXPECT_NEAR((*solver)->step(pose), distance, 1e-12) << name;
    const SolveResult r = (*solver)->solve(pose);
    EXPECT_FALSE(r.converged) << name;
    EXPECT_NEAR(r.residual, distance, 1e-12) << name;
  }
}

TEST(Dls, SolveRestoresTheGuardsDamping) {
  // solve() lets the guard's damping fall to 1e-6 delta; it used to leave it there, so the next
  // interactive step() ran almost undamped
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int tip = s.find_link("link10");
  DlsSolver solver(s);
  solver.settings().restarts = false;
  Pose pose(s);
  pose.q.assign(10, 0.2);
  forward_kinematics(s, pose);
  // an unreachable target first raises the guard's damping above 1 (undone steps)
  solver.constraints().pins.push_back({tip, {0, 0, 0.2}, {3.0, 0, 2.0}});
  for (int i = 0; i < 200; ++i) solver.step(pose);
  const double before = solver.damping_scale();
  solver.constraints().pins[0].target = {0.8, 0, 1.2};  // reachable: the solve converges
  const SolveResult r = solver.solve(pose);
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(solver.damping_scale(), before);
}

TEST(Dls, RestartsAreACountNotAClock) {
  // the default solve restarts a stalled attempt a fixed number of times, seeded per solver, so
  // the answer does not depend on how fast the machine is; a wall-clock budget only when asked
  const SolverSettings defaults;
  EXPECT_EQ(defaults.budget_ms, 0.0);
  EXPECT_EQ(defaults.max_restarts, kDefaultMaxRestarts);
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int tip = s.find_link("link10");
  std::vector<double> first_q;
  for (int run = 0; run < 2; ++run) {
    DlsSolver solver(s);
    solver.settings().max_iterations = 100000;  // the count, not the step cap, ends it
    solver.constraints().pins.push_back({tip, {0, 0, 0.2}, {0.5, 0, 4.0}});  // out of reach
    Pose pose(s);
    const SolveResult r = solver.solve(pose);
    EXPECT_FALSE(r.converged);
    EXPECT_EQ(r.attempts, 1 + kDefaultMaxRestarts);
    if (run == 0) first_q = pose.q;
    EXPECT_EQ(pose.q, first_q) << "the same solve, the same answer";
  }
  // the target one attempt misses (RestartsFindWhatOneAttemptMisses) is found without a clock
  DlsSolver solver(s);
  solver.settings().tolerance = 1e-6;
  solver.constraints().pins.push_back({tip, {0, 0, 0.2}, {-0.384312, 0, -1.36661}});
  Pose pose(s);
  const SolveResult r = solver.solve(pose);
  EXPECT_TRUE(r.converged) << r.residual << " after " << r.attempts << " attempts";
  EXPECT_GT(r.attempts, 1);
}

TEST(Dls, HundredThousandJointChainSolves) {
  // the under-determined path used to allocate an N x N matrix (N = 100,000: 80 GB) and abort;
  // its memory is O(N M) now. A 2 m chain of 100,000 revolute joints, axes alternating x and y.
  constexpr int kJoints = 100000;
  constexpr double kLinkLength = 2.0 / kJoints;  // metres
  std::vector<JointDesc> joints(kJoints);
  for (int i = 0; i < kJoints; ++i) {
    JointDesc& d = joints[static_cast<std::size_t>(i)];
    d.name = d.link.name = "j" + std::to_string(i);
    d.parent = i - 1;
    d.center = {0, 0, kLinkLength * i};
    d.axis = i % 2 == 0 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    d.link.mass = 1e-3;
    d.mass_given = true;
  }
  Result<Skeleton> made = Skeleton::create("long", std::move(joints));
  ASSERT_TRUE(made.ok()) << made.error();
  const Skeleton& s = *made;
  const int tip = s.link_count() - 1;
  Pose pose(s);
  DlsSolver solver(s);
  solver.settings().max_iterations = 20;
  solver.constraints().pins.push_back({tip, {0, 0, 0}, {0.3, -0.2, 1.7}});
  const double before = solver.residual(pose);
  const SolveResult r = solver.solve(pose);
  EXPECT_TRUE(all_finite(pose.q));
  EXPECT_LT(r.residual, 0.5 * before);
  EXPECT_TRUE(solver.last_step().under_determined);
  // two pins, one held, and the rest pull: the general m x m path
  const int mid = kJoints / 2;
  solver.constraints().pins.push_back(
      {mid, {0, 0, 0}, point_world(pose, mid, {0, 0, 0}), 1.0, true});
  solver.settings().rest_pull = 0.05;
  const double two = solver.step(pose);
  EXPECT_TRUE(all_finite(pose.q));
  EXPECT_TRUE(std::isfinite(two));
  EXPECT_EQ(solver.last_step().rows, 6);
  EXPECT_EQ(solver.last_step().held_rows, 3);
}

}  // namespace
}  // namespace marionette
