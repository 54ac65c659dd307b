// Constraints::held (DOF held still, constraints.hpp): every solver either keeps a held DOF where
// it was and still meets a target the free DOF can reach, or refuses the constraints through
// unsupported() (fabrik) and leaves the pose alone.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "marionette/kinematics/dls.hpp"
#include "marionette/kinematics/solvers.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// The chain: eight revolute joints whose axes cycle x, y, z; the first kHeld of them held.
constexpr int kLinks = 8;
constexpr int kHeld = 3;
// Every DOF starts here (radians; a straight chain is singular) and the free ones' goal is within
// kGoalSpread of it, so that the goal is reachable by the free DOF alone and not near singular.
constexpr double kStart = 0.1;
constexpr double kGoalSpread = 0.5;
// Reached means within this, metres.
constexpr double kReached = 1e-6;

struct Problem {
  Skeleton skeleton = test::make_chain(JointType::kRevolute, kLinks);
  Pin pin;
  std::vector<char> held;
};

// A pin on the last link whose target the free DOF reach (the held ones at kStart).
Problem make_problem(unsigned seed) {
  Problem p;
  const Skeleton& s = p.skeleton;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> spread(-kGoalSpread, kGoalSpread);
  Pose goal(s);
  p.held.assign(static_cast<std::size_t>(s.dof_count()), 0);
  for (int k = 0; k < s.dof_count(); ++k) {
    p.held[static_cast<std::size_t>(k)] = k < kHeld ? 1 : 0;
    goal.q[k] = kStart + (k < kHeld ? 0.0 : spread(rng));
  }
  forward_kinematics(s, goal);
  const int tip = s.link_count() - 1;
  p.pin = {tip, Vec3(0.0, 0.0, 0.1), point_world(goal, tip, Vec3(0.0, 0.0, 0.1))};
  return p;
}

Pose start_pose(const Skeleton& s) {
  Pose pose(s);
  for (double& q : pose.q) q = kStart;
  forward_kinematics(s, pose);
  return pose;
}

TEST(HeldDof, EverySolverButFabrikKeepsThemStill) {
  for (const std::string_view name : solver_names()) {
    if (name == "fabrik") continue;  // a planar chain only: FabrikRefusesThem
    SCOPED_TRACE(std::string(name));
    Problem p = make_problem(7);
    auto made = make_solver(name, p.skeleton);
    ASSERT_TRUE(made) << made.error();
    Solver& solver = **made;
    solver.constraints().pins.push_back(p.pin);
    solver.constraints().held = p.held;
    solver.settings().max_iterations = name == "transpose" || name == "ccd" ? 20000 : 5000;
    solver.settings().tolerance = kReached / 10;
    Pose pose = start_pose(p.skeleton);
    const SolveResult r = solver.solve(pose);
    EXPECT_EQ(solver.unsupported(), "");
    for (int k = 0; k < kHeld; ++k) EXPECT_EQ(pose.q[k], kStart) << "DOF " << k;
    EXPECT_LE(r.residual, kReached);
    EXPECT_LE(solver.residual(pose), kReached);  // the true distance
  }
}

TEST(HeldDof, FabrikRefusesThem) {
  // fabrik moves the whole chain to the pin: it says so and leaves the pose alone
  const Model chain = test::load_bundled("chain10.model");
  const Skeleton& s = chain.skeleton;
  auto made = make_solver("fabrik", s);
  ASSERT_TRUE(made) << made.error();
  Solver& solver = **made;
  const int tip = s.link_count() - 1;
  solver.constraints().pins.push_back({tip, Vec3(0.0), Vec3(0.5, 0.0, 1.0)});
  EXPECT_EQ(solver.unsupported(), "");
  solver.constraints().held.assign(static_cast<std::size_t>(s.dof_count()), 0);
  solver.constraints().held[0] = 1;
  EXPECT_NE(solver.unsupported().find("fabrik: cannot hold DOF still"), std::string::npos)
      << solver.unsupported();
  Pose pose = start_pose(s);
  const std::vector<double> before = pose.q;
  solver.solve(pose);
  EXPECT_EQ(pose.q, before);
}

TEST(HeldDof, WithoutTheMaskTheSameSolveMovesThem) {
  // the control: the mask is what keeps the first DOF still
  Problem p = make_problem(7);
  DlsSolver solver(p.skeleton);
  solver.constraints().pins.push_back(p.pin);
  Pose pose = start_pose(p.skeleton);
  solver.solve(pose);
  bool moved = false;
  for (int k = 0; k < kHeld; ++k) moved = moved || pose.q[k] != kStart;
  EXPECT_TRUE(moved);
}

TEST(HeldDof, DlsRestartsRestPullAndComLeaveThemToo) {
  // an unreachable target (restarts drawn within the time budget), a rest pull toward 0 and the
  // centre of mass: none of them may move a held DOF
  Problem p = make_problem(11);
  DlsSolver solver(p.skeleton);
  solver.constraints().pins.push_back({p.pin.link, p.pin.p_body, Vec3(5.0, 5.0, 5.0)});
  solver.constraints().com = {true, 0.05, 0.0};
  solver.constraints().held = p.held;
  solver.settings().restarts = true;
  solver.settings().budget_ms = 2.0;
  solver.settings().rest_pull = 0.5;
  solver.settings().max_iterations = 300;
  Pose pose = start_pose(p.skeleton);
  const SolveResult r = solver.solve(pose);
  EXPECT_FALSE(r.converged);
  for (int k = 0; k < kHeld; ++k) EXPECT_EQ(pose.q[k], kStart) << "DOF " << k;
  bool free_moved = false;
  for (int k = kHeld; k < p.skeleton.dof_count(); ++k)
    free_moved = free_moved || pose.q[k] != kStart;
  EXPECT_TRUE(free_moved);
}

TEST(HeldDof, IsHeldReadsPastTheEndAsFree) {
  Constraints c;
  EXPECT_FALSE(c.is_held(0));
  c.held = {0, 1};
  EXPECT_FALSE(c.is_held(0));
  EXPECT_TRUE(c.is_held(1));
  EXPECT_FALSE(c.is_held(2));
}

}  // namespace
}  // namespace marionette
