#include "marionette/kinematics/solvers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "marionette/kinematics/end_effectors.hpp"
#include "marionette/numerics/svd.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// Reachable targets must be met to this, metres.
constexpr double kReachedTolerance = 1e-6;
// The reachable-target protocol. A goal is where the pins (and, if held, the COM) are at a random
// pose within a fraction of each DOF's range around its middle, unless that pose is near
// singular for the model: its Jacobian's conditioning (smallest structurally non-zero singular
// value over the largest) must be at least kMinRelativeConditioning of the model's median over
// kConditioningSamples random poses (near-singular goals make the linear methods crawl, and how
// well conditioned a pose can be depends on the model: a hand's is ~10x worse than a chain's).
// Solves start from kBentStart radians on every DOF (the rest pose of a straight chain is
// singular, and pinv's threshold then never takes the singular direction). One pin: half the
// ranges; several pins at once conflict through shared joints and limits, so a quarter.
constexpr double kOnePinFraction = 0.5;
constexpr double kManyPinsFraction = 0.25;
constexpr double kMinRelativeConditioning = 0.3;
constexpr int kConditioningSamples = 31;
constexpr double kBentStart = 0.1;
constexpr int kTrials = 20;
// Local methods with joint limits have local minima, so a share of random goals may end in one.
// Measured on 200 goals (chain10, one pin): dls 99%, transpose 100%, pinv 98.5%, sdls 99%, ccd
// 96.5%, fabrik 96%; on 60 (humanoid, 5 pins, quarter ranges): dls, pinv and sdls 100%,
// transpose and ccd 98%. A method must reach at least this fraction of the kTrials goals.
constexpr double kMinConvergedFraction = 0.9;
// Unreachable targets sit this many characteristic lengths from the root, along the direction
// from the root to the effector at rest.
constexpr double kUnreachableDistance = 3.0;
constexpr int kUnreachableSteps = 400;

// Iteration caps per method: transpose and ccd converge linearly (slowly on long chains and with
// several pins), the others within a few hundred steps.
int iteration_cap(std::string_view solver) {
  return solver == "transpose" || solver == "ccd" ? 20000 : 5000;
}

bool all_finite(const std::vector<double>& q) {
  for (double v : q)
    if (!std::isfinite(v)) return false;
  return true;
}

bool within_limits(const Skeleton& s, const std::vector<double>& q) {
  for (int k = 0; k < s.dof_count(); ++k)
    if (q[k] < s.lower(k) || q[k] > s.upper(k)) return false;
  return true;
}

std::string file_name(const std::string& path) {
  return path.substr(path.find_last_of('/') + 1);
}

// The end effector carried by the most moving joints (the longest chain).
EndEffector deepest(const Skeleton& s) {
  const std::vector<EndEffector> all = end_effectors(s);
  EndEffector best = all.front();
  int best_depth = -1;
  for (const EndEffector& e : all) {
    int depth = 0;
    for (int j = e.link; j >= 0; j = s.parent(j)) depth += s.dof_count(j) > 0 ? 1 : 0;
    if (depth > best_depth) best_depth = depth, best = e;
  }
  return best;
}

// Random goals for `effectors` (and the COM's xy if `com`), and their conditioning.
class GoalSampler {
 public:
  GoalSampler(const Skeleton& s, const std::vector<EndEffector>& effectors, double fraction,
              bool com)
      : s_(s), effectors_(effectors), fraction_(fraction), com_(com) {
    std::mt19937 rng(1);
    std::vector<double> c;
    for (int i = 0; i < kConditioningSamples; ++i) c.push_back(sample(rng));
    std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
    threshold_ = kMinRelativeConditioning * c[c.size() / 2];
  }

  // A goal of the protocol above.
  const Constraints& next(std::mt19937& rng) {
    while (sample(rng) < threshold_) {
    }
    return goal_;
  }

 private:
  // draws a goal into goal_ and returns its conditioning
  double sample(std::mt19937& rng) {
    Pose pose(s_);
    pose.q = test::random_q(s_, rng, 1.5, fraction_);
    clamp_to_limits(s_, pose.q);
    forward_kinematics(s_, pose);
    goal_.pins.clear();
    for (const EndEffector& e : effectors_)
      goal_.pins.push_back({e.link, e.p_body, point_world(pose, e.link, e.p_body)});
    const Vec3 p = center_of_mass(s_, pose);
    goal_.com = {com_, p.x, p.y};
    jacobian_.resize(static_cast<std::size_t>(goal_.rows() * s_.dof_count()));
    constraint_jacobian(s_, pose, goal_, scratch_, jacobian_.data());
    svd(jacobian_.data(), goal_.rows(), s_.dof_count(), svd_);
    // the smallest singular value that is not structurally zero (a planar chain's normal row)
    double smallest = svd_.s[0];
    for (double sigma : svd_.s)
      if (sigma > 1e-9 * svd_.s[0]) smallest = sigma;
    return smallest / svd_.s[0];
  }

  const Skeleton& s_;
  std::vector<EndEffector> effectors_;
  double fraction_;
  bool com_;
  double threshold_ = 0.0;
  Constraints goal_;
  ComScratch scratch_;
  std::vector<double> jacobian_;
  Svd svd_;
};

// The protocol's start pose.
Pose bent_start(const Skeleton& s) {
  Pose pose(s);
  for (double& v : pose.q) v = kBentStart;
  clamp_to_limits(s, pose.q);
  forward_kinematics(s, pose);
  return pose;
}

// Solves kTrials goals from the bent start; returns how many converged. Every trial must end
// finite, within the limits and no farther from its goal than it started.
int converged_trials(Solver& solver, const Skeleton& s, const std::vector<EndEffector>& effectors,
                     double fraction, bool com, std::mt19937& rng, const std::string& what) {
  solver.settings().tolerance = kReachedTolerance;
  solver.settings().max_iterations = iteration_cap(solver.name());
  GoalSampler goals(s, effectors, fraction, com);
  int converged = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    solver.constraints() = goals.next(rng);
    Pose pose = bent_start(s);
    const double start = solver.residual(pose);
    const SolveResult r = solver.solve(pose);
    converged += r.converged ? 1 : 0;
    if (!r.converged)
      std::printf("  %s: trial %d stopped at %.3g m after %d steps\n", what.c_str(), trial,
                  r.residual, r.iterations);
    EXPECT_TRUE(all_finite(pose.q)) << what;
    EXPECT_TRUE(within_limits(s, pose.q)) << what;
    EXPECT_LE(r.residual, start) << what << " trial " << trial;
  }
  return converged;
}

TEST(SolverFactory, BuildsEveryNamedSolver) {
  const Model m = test::load_bundled("chain10.model");
  for (std::string_view name : solver_names()) {
    Result<std::unique_ptr<Solver>> s = make_solver(name, m.skeleton);
    ASSERT_TRUE(s.ok()) << name << ": " << s.error();
    EXPECT_EQ((*s)->name(), name);
    EXPECT_EQ((*s)->weights().size(), 10u);
  }
}

TEST(SolverFactory, UnknownNameListsTheKnownOnes) {
  const Model m = test::load_bundled("arm2.model");
  Result<std::unique_ptr<Solver>> s = make_solver("newton", m.skeleton);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error(),
            "unknown solver 'newton' (solvers: dls, transpose, pinv, sdls, ccd, fabrik)");
}

TEST(SolverFactory, FabrikOnlyOnPlanarOrSphericalChains) {
  const auto tree = make_solver("fabrik", test::make_mixed_tree());
  ASSERT_FALSE(tree.ok());
  EXPECT_NE(tree.error().find("children; fabrik needs a serial chain"), std::string::npos)
      << tree.error();
  const auto skew = make_solver("fabrik", test::make_chain(JointType::kRevolute, 4));
  ASSERT_FALSE(skew.ok());
  EXPECT_NE(skew.error().find("not all parallel"), std::string::npos) << skew.error();
  const auto slide = make_solver("fabrik", test::make_chain(JointType::kPrismatic, 3));
  ASSERT_FALSE(slide.ok());
  EXPECT_NE(slide.error().find("is prismatic"), std::string::npos) << slide.error();
  EXPECT_TRUE(make_solver("fabrik", test::make_chain(JointType::kSpherical, 4)).ok());
  EXPECT_TRUE(make_solver("fabrik", test::load_bundled("arm2.model").skeleton).ok());
}

// Every solver reaches targets taken from random poses, on every bundled model: one pin on the
// longest chain, and (for the methods that take several) a pin on every end effector at once.
TEST(Solvers, ConvergeOnReachableTargetsOfEveryBundledModel) {
  for (const std::string& path : test::bundled_model_paths()) {
    const Model m = test::load_bundled(file_name(path));
    const Skeleton& s = m.skeleton;
    const std::vector<EndEffector> all = end_effectors(s);
    for (std::string_view name : solver_names()) {
      Result<std::unique_ptr<Solver>> made = make_solver(name, s);
      if (!made.ok()) continue;  // fabrik on a tree: refused by design (tested above)
      Solver& solver = **made;
      solver.settings().damping = m.damping;
      std::mt19937 rng(7);
      const std::string one = file_name(path) + " " + std::string(name) + " with 1 pin";
      EXPECT_GE(converged_trials(solver, s, {deepest(s)}, kOnePinFraction, false, rng, one),
                kMinConvergedFraction * kTrials)
          << one;
      if (name == "fabrik" || all.size() < 2) continue;
      const std::string many = file_name(path) + " " + std::string(name) + " with " +
                               std::to_string(all.size()) + " pins";
      // the transpose, pinv and ccd take a DOF of weight w as a stiffness (min w / w of its
      // update, solvers.hpp): the humanoid's root weight of 1000 (which keeps it on the ground
      // while a limb is posed, README) slows its root 1000-fold, and targets from random poses
      // move the root, so these trials give them the cube roots of the model's weights, the same
      // order of joints softened as the walker does (walk.hpp); the one-pin trials above keep the
      // model's weights, and so do dls and sdls, for which weights are a metric
      if (name == "transpose" || name == "pinv" || name == "ccd") {
        std::vector<double> soft(s.weights().begin(), s.weights().end());
        for (double& w : soft) w = std::cbrt(w);
        solver.set_weights(soft);
      }
      EXPECT_GE(converged_trials(solver, s, all, kManyPinsFraction, false, rng, many),
                kMinConvergedFraction * kTrials)
          << many;
    }
  }
}

// Far-away targets: every step stays finite and within the limits, and the error stays bounded.
TEST(Solvers, StayFiniteAndWithinLimitsOnUnreachableTargets) {
  for (const std::string& path : test::bundled_model_paths()) {
    const Model m = test::load_bundled(file_name(path));
    const Skeleton& s = m.skeleton;
    const Pose rest(s);
    const Vec3 root = rest.world_from_body[0].translation;
    const double far = kUnreachableDistance * s.characteristic_length();
    for (std::string_view name : solver_names()) {
      Result<std::unique_ptr<Solver>> made = make_solver(name, s);
      if (!made.ok()) continue;
      Solver& solver = **made;
      solver.settings().damping = m.damping;
      const std::vector<EndEffector> effectors =
          name == "fabrik" ? std::vector<EndEffector>{deepest(s)} : end_effectors(s);
      solver.constraints().pins.clear();
      for (const EndEffector& e : effectors) {
        Vec3 dir = point_world(rest, e.link, e.p_body) - root;
        dir = norm(dir) > 1e-9 ? dir / norm(dir) : Vec3(1, 0, 0);
        solver.constraints().pins.push_back(
            {e.link, e.p_body, root + far * dir + Vec3(0.1, 0.2, 0)});
      }
      Pose pose(s);
      for (int i = 0; i < kUnreachableSteps; ++i) {
        const double r = solver.step(pose);
        ASSERT_TRUE(std::isfinite(r)) << file_name(path) << " " << name << " step " << i;
        ASSERT_TRUE(all_finite(pose.q)) << file_name(path) << " " << name << " step " << i;
        ASSERT_TRUE(within_limits(s, pose.q)) << file_name(path) << " " << name << " step " << i;
        ASSERT_LE(r, 2.0 * (far + 1.0)) << file_name(path) << " " << name;
      }
    }
  }
}

TEST(Solvers, SingularStartStraightUpStaysFinite) {
  // chain10 straight up with the target straight above, out of reach: J^T e = 0 exactly
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  for (std::string_view name : solver_names()) {
    auto solver = std::move(make_solver(name, s)).value();
    solver->constraints().pins = {{s.find_link("link10"), {0, 0, 0.2}, {0, 0, 5.0}}};
    Pose pose(s);
    for (int i = 0; i < 100; ++i) {
      const double r = solver->step(pose);
      ASSERT_TRUE(all_finite(pose.q)) << name;
      EXPECT_NEAR(r, 5.0 - 2.1, 1e-9) << name;  // already the closest pose
    }
  }
}

TEST(Solvers, FirstStepRespectsEachMethodsAngleCap) {
  // a target far to the side: the first step is as large as each method allows
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const struct {
    const char* name;
    double cap;
  } cases[] = {{"transpose", 30.0 * kPi / 180.0},
               {"pinv", 5.0 * kPi / 180.0},
               {"sdls", kPi / 4.0},
               {"dls", 0.25}};
  for (const auto& c : cases) {
    auto solver = std::move(make_solver(c.name, s)).value();
    solver->constraints().pins = {{s.find_link("link10"), {0, 0, 0.2}, {1.5, 0, 0.5}}};
    Pose pose(s);
    solver->step(pose);
    EXPECT_GT(solver->last_joint_step(), 0.0) << c.name;
    EXPECT_LE(solver->last_joint_step(), c.cap + 1e-12) << c.name;
  }
}

TEST(Solvers, HeavyJointMovesLessWhereWeightsAreHonoured) {
  // chain10 from the bent start toward where the tip is with j1 turned to kGoalTurn: with j1 20x
  // heavier than the rest it turns less than with unit weights (fabrik ignores weights, as its
  // header says). Weighting slows the linear methods, and this test is about where they go, so
  // convergence is only asked to kWeightsTolerance.
  constexpr double kGoalTurn = 0.4;           // radians
  constexpr double kWeightsTolerance = 1e-4;  // metres
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int tip = s.find_link("link10");
  Pose goal = bent_start(s);
  goal.q[0] = kGoalTurn;
  forward_kinematics(s, goal);
  const Pin pin{tip, {0, 0, 0.2}, point_world(goal, tip, {0, 0, 0.2})};
  for (std::string_view name : {"dls", "transpose", "pinv", "sdls", "ccd"}) {
    double turned[2];
    for (int heavy = 0; heavy < 2; ++heavy) {
      auto solver = std::move(make_solver(name, s)).value();
      solver->settings().tolerance = kWeightsTolerance;
      solver->settings().max_iterations = iteration_cap(name);
      std::vector<double> w = solver->weights();
      w[0] = heavy ? 20.0 : 1.0;
      solver->set_weights(w);
      solver->constraints().pins = {pin};
      Pose pose = bent_start(s);
      const SolveResult r = solver->solve(pose);
      EXPECT_TRUE(r.converged) << name << " heavy " << heavy << " residual " << r.residual;
      turned[heavy] = std::abs(pose.q[0] - kBentStart);
    }
    EXPECT_LT(turned[1], 0.5 * turned[0]) << name << ": " << turned[1] << " vs " << turned[0];
  }
}

TEST(Solvers, JacobianMethodsHoldTheCentreOfMass) {
  constexpr double kPinvComThreshold = 1e-3;
  // a pin and the COM's xy, both from one random pose of chain10: reachable together
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  std::mt19937 rng(5);
  for (std::string_view name : {"dls", "transpose", "pinv", "sdls"}) {
    auto solver = std::move(make_solver(name, s)).value();
    // the COM's Jacobian is small next to the tip's, so pinv's relative threshold (Buss's 1%)
    // drops its singular directions and stalls; a lower one keeps them
    if (name == "pinv") solver->settings().singular_threshold = kPinvComThreshold;
    const std::string what = std::string(name) + " with the COM";
    EXPECT_GE(converged_trials(*solver, s, {deepest(s)}, kManyPinsFraction, true, rng, what),
              kMinConvergedFraction * kTrials)
        << what;
    EXPECT_TRUE(solver->unsupported().empty());
  }
}

TEST(Solvers, HonourAnOrientationPinOrSayTheyCannot) {
  // chain10's tip held at its orientation at a random pose (reachable): every method either
  // turns it there, the true angle going to ~0, or says through unsupported() that it cannot
  constexpr double kHeldAngle = 1e-4;  // radians: what "honours" means here
  constexpr double kStartAngle = 0.1;  // radians: the start is this far off at least
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int tip = s.find_link("link10");
  std::mt19937 rng(11);
  Pose goal(s);
  goal.q = test::random_q(s, rng, 1.5, kOnePinFraction);
  clamp_to_limits(s, goal.q);
  forward_kinematics(s, goal);
  const Mat3 held = goal.world_from_body[tip].rotation;
  const auto angle_off = [&](const Pose& pose) {
    return norm(log_so3(held * glm::transpose(pose.world_from_body[tip].rotation)));
  };
  for (std::string_view name : solver_names()) {
    Result<std::unique_ptr<Solver>> made = make_solver(name, s);
    ASSERT_TRUE(made.ok()) << name << ": " << made.error();
    Solver& solver = **made;
    solver.constraints().orientations = {{tip, held, 0.0}};
    if (const std::string why = solver.unsupported(); !why.empty()) {
      EXPECT_NE(why.find("orientation"), std::string::npos) << name << ": " << why;
      continue;
    }
    solver.settings().tolerance = kReachedTolerance;
    solver.settings().max_iterations = iteration_cap(name);
    Pose pose = bent_start(s);
    ASSERT_GT(angle_off(pose), kStartAngle) << name;
    const SolveResult r = solver.solve(pose);
    EXPECT_TRUE(r.converged) << name << " residual " << r.residual;
    EXPECT_LT(angle_off(pose), kHeldAngle) << name;
  }
}

TEST(Solvers, CcdAndFabrikRefuseWhatTheyCannotDo) {
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int tip = s.find_link("link10");
  for (std::string_view name : {"ccd", "fabrik"}) {
    auto solver = std::move(make_solver(name, s)).value();
    solver->constraints().pins = {{tip, {0, 0, 0.2}, {0.5, 0, 1.5}}};
    solver->constraints().com = {true, 0.2, 0.0};
    EXPECT_NE(solver->unsupported().find("centre of mass"), std::string::npos) << name;
    Pose pose(s);
    solver->step(pose);
    for (double v : pose.q) EXPECT_EQ(v, 0.0) << name;
  }
  auto fabrik = std::move(make_solver("fabrik", s)).value();
  fabrik->constraints().pins = {{tip, {0, 0, 0.2}, {0.5, 0, 1.5}},
                                {s.find_link("link5"), {0, 0, 0}, {0.2, 0, 0.8}}};
  EXPECT_EQ(fabrik->unsupported(), "fabrik: needs exactly one pin (2 given)");
}

TEST(Solvers, CcdHandlesTwoPinsOnOneChain) {
  // pins on link5 and link10 from one random pose: the joints below link5 compromise between
  // both, the rest serve the tip
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  std::mt19937 rng(9);
  auto solver = std::move(make_solver("ccd", s)).value();
  const std::vector<EndEffector> effectors = {{s.find_link("link5"), {0, 0, 0.2}},
                                              {s.find_link("link10"), {0, 0, 0.2}}};
  EXPECT_GE(converged_trials(*solver, s, effectors, kManyPinsFraction, false, rng, "ccd, 2 pins"),
            kMinConvergedFraction * kTrials);
}

TEST(Solvers, FabrikIsExactOnAPlanarArmAndOnSphericalChains) {
  // arm2: the FABRIK positions of a planar chain map back exactly, so it converges quickly
  const Model arm = test::load_bundled("arm2.model");
  auto solver = std::move(make_solver("fabrik", arm.skeleton)).value();
  solver->settings().tolerance = 1e-10;
  solver->constraints().pins = {{arm.skeleton.find_link("forearm"), {0.7, 0, 0}, {0.7, 0, 1.8}}};
  Pose pose(arm.skeleton);
  SolveResult r = solver->solve(pose);
  EXPECT_TRUE(r.converged) << r.residual;
  EXPECT_LT(r.iterations, 100);
  // a target off the arm's plane: the closest reachable point is its projection into the plane
  solver->constraints().pins[0].target = {0.7, 0.3, 1.8};
  r = solver->solve(pose);
  EXPECT_NEAR(r.residual, 0.3, 1e-9);
  // a chain of ball joints
  const Skeleton balls = test::make_chain(JointType::kSpherical, 5);
  auto ball_solver = std::move(make_solver("fabrik", balls)).value();
  ball_solver->settings().tolerance = kReachedTolerance;
  std::mt19937 rng(3);
  GoalSampler ball_goals(balls, {deepest(balls)}, kOnePinFraction, false);
  for (int trial = 0; trial < kTrials; ++trial) {
    ball_solver->constraints() = ball_goals.next(rng);
    Pose p(balls);
    const SolveResult rb = ball_solver->solve(p);
    EXPECT_TRUE(rb.converged) << "trial " << trial << " residual " << rb.residual;
  }
}

TEST(Solvers, EveryJointTypeConvergesOnTheMixedTree) {
  // free root, ball joints, a hinge and a slide, two pins: every method that takes a tree
  const Skeleton s = test::make_mixed_tree();
  std::mt19937 rng(4);
  for (std::string_view name : {"dls", "transpose", "pinv", "sdls", "ccd"}) {
    auto solver = std::move(make_solver(name, s)).value();
    const std::string what = std::string(name) + " on the mixed tree";
    EXPECT_GE(converged_trials(*solver, s, end_effectors(s), kManyPinsFraction, false, rng, what),
              kMinConvergedFraction * kTrials)
        << what;
  }
}

}  // namespace
}  // namespace marionette
