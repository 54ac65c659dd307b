// Held and pulled constraints in the DLS solver (dls.hpp): a held point stays put while a pulled
// target is out of reach, on chain10, the bug and the humanoid; the pulled point gets as close as
// the held ones allow; conflicting held points share the error; orientation holds and held COM
// rows come first too.
#include <gtest/gtest.h>

#include <cmath>

#include "dls_system.hpp"
#include "marionette/kinematics/dls.hpp"
#include "marionette/kinematics/end_effectors.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// The bar for a held point while a pulled target is out of reach, metres.
constexpr double kHeldTolerance = 1e-9;
// A pulled point that has settled can still gain at most this share of its error to first order
// without moving a held row or crossing a limit (remaining_progress below).
constexpr double kStationary = 1e-4;
// How far out of reach the pulled targets are, metres.
constexpr double kOutOfReach = 3.0;

double held_error(const Skeleton& s, const Pose& pose, const Constraints& c) {
  std::vector<double> e(static_cast<std::size_t>(c.rows()));
  constraint_errors(s, pose, c, e.data());
  return level_errors(c, e.data()).held;
}

// How much the pulled error could still fall, to first order, by a motion that keeps every held
// row still and takes no DOF past a limit: |J2 dq| / |e2| for dq the least-squares step in the
// held rows' null space (tiny damping) over the DOF not stopped at a limit. ~0 at a pose where
// the pulled constraints are as close as the held ones allow; 1 where nothing holds them back.
double remaining_progress(const Skeleton& s, const Pose& pose, const Constraints& c,
                          const std::vector<double>& weights) {
  const int m = c.rows(), n = s.dof_count();
  std::vector<double> e(static_cast<std::size_t>(m)), jac(static_cast<std::size_t>(m * n));
  std::vector<char> held(static_cast<std::size_t>(m));
  constraint_errors(s, pose, c, e.data());
  ComScratch scratch;
  constraint_jacobian(s, pose, c, scratch, jac.data());
  constraint_row_levels(c, held.data());
  std::vector<double> dp(e), pulled_error2(1, 0.0);
  for (int r = 0; r < m; ++r) {
    if (held[r]) dp[r] = 0.0;
    if (!held[r]) pulled_error2[0] += e[r] * e[r];
  }
  std::vector<char> stopped(static_cast<std::size_t>(n), 0);
  std::vector<double> dq(static_cast<std::size_t>(n));
  for (int pass = 0; pass <= n; ++pass) {
    // the free DOF's columns
    std::vector<int> free;
    for (int k = 0; k < n; ++k)
      if (!stopped[k]) free.push_back(k);
    const int nf = static_cast<int>(free.size());
    std::vector<double> cj(static_cast<std::size_t>(m * nf)), w(nf), iw(nf), x(nf), jd(m);
    for (int f = 0; f < nf; ++f) {
      for (int r = 0; r < m; ++r) cj[r * nf + f] = jac[r * n + free[f]];
      w[f] = weights[free[f]];
      iw[f] = 1.0 / w[f];
    }
    DlsProblem p;
    p.jacobian = cj.data();
    p.m = m;
    p.n = nf;
    p.w = w.data();
    p.inv_w = iw.data();
    p.unit = false;
    p.dp = dp.data();
    p.held = held.data();
    p.held_damping = p.pulled_damping = 1e-9;
    DlsSystem system;
    EXPECT_TRUE(system.solve(p, x.data(), jd.data()));
    std::fill(dq.begin(), dq.end(), 0.0);
    for (int f = 0; f < nf; ++f) dq[free[f]] = x[f];
    // a DOF at a limit that the step would push past it stops
    bool more = false;
    for (int k = 0; k < n; ++k) {
      if (stopped[k]) continue;
      const double span = 1e-7;
      if ((pose.q[k] <= s.lower(k) + span && dq[k] < 0.0) ||
          (pose.q[k] >= s.upper(k) - span && dq[k] > 0.0))
        stopped[k] = 1, more = true;
    }
    if (!more) break;
  }
  double gained2 = 0.0;
  for (int r = 0; r < m; ++r) {
    if (held[r]) continue;
    double jd = 0.0;
    for (int k = 0; k < n; ++k) jd += jac[r * n + k] * dq[k];
    gained2 += jd * jd;
  }
  return std::sqrt(gained2 / pulled_error2[0]);
}

// Solves to a standstill from the pose (no restarts: one local answer to look at).
SolveResult settle(DlsSolver& solver, Pose& pose) {
  solver.settings().restarts = false;
  solver.settings().max_iterations = 5000;
  return solver.solve(pose);
}

TEST(DlsPriority, Chain10HeldMidPinStaysWhileTheTipReachesPastIt) {
  // chain10 bent, its middle (the end of link5, the centre of joint 6) held where it is; the tip
  // pulled 3 m beyond its reach. The closest the tip can come is the straightened outer five
  // links (1 m) pointing at the target from the held point.
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int mid = s.find_link("link5"), tip = s.find_link("link10");
  Pose pose(s);
  pose.q.assign(10, 0.25);
  forward_kinematics(s, pose);
  const Vec3 held_at = point_world(pose, mid, {0, 0, 0.2});
  // out to the side the chain bends to (the other side takes it over its limits: a local
  // minimum for any local method)
  const Vec3 target = held_at + Vec3(-1.0 - kOutOfReach, 0, 0.5);
  DlsSolver solver(s);
  solver.constraints().pins.push_back({mid, {0, 0, 0.2}, held_at, 1.0, true});
  solver.constraints().pins.push_back({tip, {0, 0, 0.2}, target});
  const SolveResult r = settle(solver, pose);
  EXPECT_FALSE(r.converged);
  EXPECT_LE(held_error(s, pose, solver.constraints()), kHeldTolerance);
  const double closest = norm(target - held_at) - 1.0;
  EXPECT_NEAR(r.residual, closest, 1e-6);
  EXPECT_NEAR(norm(target - point_world(pose, tip, {0, 0, 0.2})), closest, 1e-6);
}

TEST(DlsPriority, Chain10HeldPinStaysDuringADragPastReach) {
  // the window's drag: 5 steps per frame while the tip's target moves out past the reach and
  // stays; the held middle pin never moves by more than a micrometre, and settles below 1e-9
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int mid = s.find_link("link5"), tip = s.find_link("link10");
  Pose pose(s);
  pose.q.assign(10, 0.2);
  forward_kinematics(s, pose);
  DlsSolver solver(s);
  const Vec3 held_at = point_world(pose, mid, {0, 0, 0.2});
  const Vec3 start = point_world(pose, tip, {0, 0, 0.2});
  solver.constraints().pins.push_back({mid, {0, 0, 0.2}, held_at, 1.0, true});
  solver.constraints().pins.push_back({tip, {0, 0, 0.2}, start});
  double worst = 0.0;
  for (int frame = 0; frame <= 240; ++frame) {
    const double t = std::min(1.0, frame / 120.0);
    solver.constraints().pins[1].target = start + t * Vec3(2.5, 0, -1.0);
    for (int i = 0; i < 5; ++i) solver.step(pose);
    worst = std::max(worst, held_error(s, pose, solver.constraints()));
  }
  EXPECT_LE(worst, DlsSolver::kHeldSlack);
  EXPECT_LE(held_error(s, pose, solver.constraints()), kHeldTolerance);
}

// The tips of the leaf links that rest on the floor (within a tenth of the character's size),
// as held pins where they are.
std::vector<Pin> held_feet(const Skeleton& s, const Pose& pose) {
  std::vector<Pin> feet;
  for (const EndEffector& e : end_effectors(s)) {
    const Vec3 p = point_world(pose, e.link, e.p_body);
    if (p.z <= 0.1 * s.characteristic_length()) feet.push_back({e.link, e.p_body, p, 1.0, true});
  }
  return feet;
}

TEST(DlsPriority, BugHeldFeetStayWhileItsBodyIsPulledOutOfReach) {
  // the six tips held where they stand, the body pulled 3 m out to its left: the body leans over
  // as far as the planted legs let it (their swing and knee limits), the feet do not slide
  const Model m = test::load_bundled("bug.model");
  const Skeleton& s = m.skeleton;
  Pose pose(s);
  DlsSolver solver(s);
  solver.settings().damping = m.damping;
  solver.constraints().pins = held_feet(s, pose);
  ASSERT_EQ(solver.constraints().pins.size(), 6u);
  const Vec3 body = pose.world_from_body[0].translation;
  solver.constraints().pins.push_back({0, {0, 0, 0}, body + Vec3(kOutOfReach, 0, 0)});
  const SolveResult r = settle(solver, pose);
  EXPECT_FALSE(r.converged);
  EXPECT_LE(held_error(s, pose, solver.constraints()), kHeldTolerance);
  EXPECT_GT(pose.world_from_body[0].translation.x, body.x + 0.01);
  EXPECT_LE(remaining_progress(s, pose, solver.constraints(), solver.weights()), kStationary);
}

TEST(DlsPriority, HumanoidHeldFeetStayWhileAHandReachesOutOfReach) {
  // both feet held where they stand; the left hand pulled 3 m above its reach. Before the
  // priority, the feet were pulled 0.59 m off their pins.
  const Model m = test::load_bundled("humanoid.model");
  const Skeleton& s = m.skeleton;
  Pose pose(s);
  DlsSolver solver(s);
  solver.settings().damping = m.damping;
  solver.constraints().pins = held_feet(s, pose);
  ASSERT_EQ(solver.constraints().pins.size(), 2u);
  const int hand = s.find_link("left_hand");
  const Vec3 palm(0, 0, -0.1);
  const Vec3 start = point_world(pose, hand, palm);
  solver.constraints().pins.push_back({hand, palm, start + Vec3(0, 0, 2.0 + kOutOfReach)});
  const SolveResult r = settle(solver, pose);
  EXPECT_FALSE(r.converged);
  EXPECT_LE(held_error(s, pose, solver.constraints()), kHeldTolerance);
  EXPECT_GT(point_world(pose, hand, palm).z, 2.0);  // the arm is up
  EXPECT_LE(remaining_progress(s, pose, solver.constraints(), solver.weights()), kStationary);
}

TEST(DlsPriority, ConflictingHeldPinsShareTheError) {
  // two held pins on chain10's tip with targets 0.2 m apart: least squares puts the tip midway,
  // each pin 0.1 m off; a pulled pin on link 3 still reaches its (compatible) target
  const Model m = test::load_bundled("chain10.model");
  const Skeleton& s = m.skeleton;
  const int tip = s.find_link("link10"), low = s.find_link("link3");
  Pose goal(s);
  goal.q.assign(10, 0.15);
  forward_kinematics(s, goal);
  const Vec3 at = point_world(goal, tip, {0, 0, 0.2});
  DlsSolver solver(s);
  solver.constraints().pins.push_back({tip, {0, 0, 0.2}, at + Vec3(0.1, 0, 0), 1.0, true});
  solver.constraints().pins.push_back({tip, {0, 0, 0.2}, at - Vec3(0.1, 0, 0), 1.0, true});
  solver.constraints().pins.push_back({low, {0, 0, 0.2}, point_world(goal, low, {0, 0, 0.2})});
  Pose pose(s);
  settle(solver, pose);
  EXPECT_NEAR(norm(point_world(pose, tip, {0, 0, 0.2}) - at), 0.0, 1e-6);
  EXPECT_NEAR(held_error(s, pose, solver.constraints()), 0.1, 1e-6);
  EXPECT_NEAR(norm(point_world(pose, low, {0, 0, 0.2}) - point_world(goal, low, {0, 0, 0.2})), 0.0,
              1e-6);
}

TEST(DlsPriority, OrientationHoldAndHeldComComeFirst) {
  // a held orientation on a spatial chain's tip link while a pulled point on it is out of reach
  const Skeleton chain = test::make_chain(JointType::kRevolute, 8);
  {
    Pose pose(chain);
    pose.q = {0.2, -0.3, 0.4, 0.1, -0.2, 0.3, 0.1, 0.2};
    forward_kinematics(chain, pose);
    const int tip = chain.link_count() - 1;
    DlsSolver solver(chain);
    const Mat3 held = pose.world_from_body[tip].rotation;
    solver.constraints().orientations.push_back({tip, held, 0.0, 1.0, true});
    solver.constraints().pins.push_back(
        {tip, {0.05, 0.1, 0.25}, point_world(pose, tip, {0, 0, 0}) + Vec3(kOutOfReach, 3.0, 1.0)});
    settle(solver, pose);
    EXPECT_LE(norm(log_so3(held * glm::transpose(pose.world_from_body[tip].rotation))),
              kHeldTolerance);
    EXPECT_LE(remaining_progress(chain, pose, solver.constraints(), solver.weights()), kStationary);
  }
  // held COM rows (as balance makes them) on the mixed tree, a pulled point out of reach
  const Skeleton tree = test::make_mixed_tree();
  Pose pose(tree);
  const Vec3 com = center_of_mass(tree, pose);
  DlsSolver solver(tree);
  solver.constraints().com = {true, com.x, com.y, 1.0, true};
  solver.constraints().pins.push_back({6, {0, 0, 0}, Vec3(kOutOfReach, 2.0, 1.0)});
  settle(solver, pose);
  const Vec3 now = center_of_mass(tree, pose);
  EXPECT_LE(std::hypot(now.x - com.x, now.y - com.y), kHeldTolerance);
}

}  // namespace
}  // namespace marionette
