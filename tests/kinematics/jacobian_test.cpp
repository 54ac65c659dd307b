// Analytic Jacobians against central finite differences, for every joint type and bundled model.
#include "marionette/kinematics/jacobian.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "test_models.hpp"

namespace marionette {
namespace {

// Central-difference step, radians (or metres for translational DOF).
constexpr double kFiniteDifferenceStep = 1e-6;
// Allowed |analytic - numeric| per entry, metres per radian: central differences err by
// O(h^2 |p'''|) ~ 1e-12 plus rounding O(eps |p| / h) ~ 1e-10 for metre-sized models.
constexpr double kJacobianTolerance = 1e-7;
constexpr int kPosesPerModel = 25;

Matrix numeric_point_jacobian(const Skeleton& s, const std::vector<double>& q, int link,
                              const Vec3& p_body) {
  Matrix j(3, s.dof_count());
  Pose pose(s);
  for (int k = 0; k < s.dof_count(); ++k) {
    pose.q = q;
    pose.q[k] += kFiniteDifferenceStep;
    forward_kinematics(s, pose);
    const Vec3 plus = point_world(pose, link, p_body);
    pose.q[k] = q[k] - kFiniteDifferenceStep;
    forward_kinematics(s, pose);
    const Vec3 minus = point_world(pose, link, p_body);
    const Vec3 d = (plus - minus) / (2.0 * kFiniteDifferenceStep);
    for (int r = 0; r < 3; ++r) j(r, k) = d[r];
  }
  return j;
}

Matrix numeric_com_jacobian(const Skeleton& s, const std::vector<double>& q) {
  Matrix j(3, s.dof_count());
  Pose pose(s);
  for (int k = 0; k < s.dof_count(); ++k) {
    pose.q = q;
    pose.q[k] += kFiniteDifferenceStep;
    forward_kinematics(s, pose);
    const Vec3 plus = center_of_mass(s, pose);
    pose.q[k] = q[k] - kFiniteDifferenceStep;
    forward_kinematics(s, pose);
    const Vec3 minus = center_of_mass(s, pose);
    const Vec3 d = (plus - minus) / (2.0 * kFiniteDifferenceStep);
    for (int r = 0; r < 3; ++r) j(r, k) = d[r];
  }
  return j;
}

void expect_matrix_near(const Matrix& a, const Matrix& b, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  for (int r = 0; r < a.rows(); ++r)
    for (int c = 0; c < a.cols(); ++c)
      ASSERT_NEAR(a(r, c), b(r, c), kJacobianTolerance) << what << " row " << r << " col " << c;
}

// Point Jacobians of random points on every link, and the COM Jacobian, on random poses.
void check_skeleton(const Skeleton& s, unsigned seed, const std::string& name) {
  std::mt19937 rng(seed);
  Pose pose(s);
  for (int trial = 0; trial < kPosesPerModel; ++trial) {
    const std::vector<double> q = test::random_q(s, rng);
    pose.q = q;
    forward_kinematics(s, pose);
    for (int link = 0; link < s.link_count(); ++link) {
      const Vec3 p = test::random_body_point(s, link, rng);
      expect_matrix_near(point_jacobian(s, pose, link, p), numeric_point_jacobian(s, q, link, p),
                         name + " pose " + std::to_string(trial) + " link " + s.link(link).name);
    }
    // the overload that also sums J J^T: the same J, and J J^T to rounding
    const int tip = s.link_count() - 1;
    const Vec3 p = test::random_body_point(s, tip, rng);
    const Matrix j = point_jacobian(s, pose, tip, p);
    Matrix j_too(3, s.dof_count());
    std::fill(j_too.data(), j_too.data() + 3 * s.dof_count(), NAN);  // every entry is written
    double gram[6];
    point_jacobian(s, pose, tip, p, j_too.data(), gram);
    const Matrix jjt = j * j.transposed();
    const double expected[6] = {jjt(0, 0), jjt(0, 1), jjt(0, 2), jjt(1, 1), jjt(1, 2), jjt(2, 2)};
    for (int i = 0; i < 3 * s.dof_count(); ++i) ASSERT_EQ(j_too.data()[i], j.data()[i]) << name;
    for (int i = 0; i < 6; ++i)
      ASSERT_NEAR(gram[i], expected[i], 1e-12 * (1 + jjt.max_abs())) << name;
    expect_matrix_near(com_jacobian(s, pose), numeric_com_jacobian(s, q),
                       name + " COM, pose " + std::to_string(trial));
  }
}

TEST(Jacobian, RevoluteChain) {
  check_skeleton(test::make_chain(JointType::kRevolute, 6), 1, "revolute");
}
TEST(Jacobian, PrismaticChain) {
  check_skeleton(test::make_chain(JointType::kPrismatic, 4), 2, "prismatic");
}
TEST(Jacobian, SphericalChain) {
  check_skeleton(test::make_chain(JointType::kSpherical, 4), 3, "spherical");
}
TEST(Jacobian, FreeRoot) {
  check_skeleton(test::make_chain(JointType::kFree, 2), 4, "free");
}
TEST(Jacobian, MixedTree) {
  check_skeleton(test::make_mixed_tree(), 5, "mixed tree");
}

TEST(Jacobian, SphericalNearRestAndNearPi) {
  // the exponential map's small-angle series and its large-angle closed form both hold
  const Skeleton s = test::make_chain(JointType::kSpherical, 2);
  Pose pose(s);
  for (double scale : {0.0, 1e-7, 1e-5, 3e-4, 3.0}) {
    std::vector<double> q = {scale, -0.5 * scale, 0.8 * scale, 0.3 * scale, scale, -scale};
    pose.q = q;
    forward_kinematics(s, pose);
    const Vec3 p(0.02, 0.05, 0.2);
    expect_matrix_near(point_jacobian(s, pose, 1, p), numeric_point_jacobian(s, q, 1, p),
                       "scale " + std::to_string(scale));
  }
}

TEST(Jacobian, EveryBundledModel) {
  const auto paths = test::bundled_model_paths();
  ASSERT_GE(paths.size(), 2u);
  unsigned seed = 100;
  for (const std::string& path : paths) {
    const Model m = test::load_bundled(std::filesystem::path(path).filename().string());
    SCOPED_TRACE(path);
    check_skeleton(m.skeleton, seed++, path);
  }
}

TEST(Jacobian, AngularMatchesFiniteDifferencesOfRotations) {
  // omega_k = log(R(q + h e_k) R(q - h e_k)^T) / 2h
  const Skeleton s = test::make_mixed_tree();
  std::mt19937 rng(21);
  Pose pose(s), plus(s), minus(s);
  for (int trial = 0; trial < kPosesPerModel; ++trial) {
    pose.q = test::random_q(s, rng);
    forward_kinematics(s, pose);
    for (int link = 0; link < s.link_count(); ++link) {
      std::vector<double> j(static_cast<std::size_t>(3 * s.dof_count()));
      angular_jacobian(s, pose, link, j.data());
      for (int k = 0; k < s.dof_count(); ++k) {
        plus.q = minus.q = pose.q;
        plus.q[k] += kFiniteDifferenceStep;
        minus.q[k] -= kFiniteDifferenceStep;
        forward_kinematics(s, plus);
        forward_kinematics(s, minus);
        const Vec3 w = log_so3(plus.world_from_body[link].rotation *
                               glm::transpose(minus.world_from_body[link].rotation)) /
                       (2.0 * kFiniteDifferenceStep);
        for (int r = 0; r < 3; ++r)
          ASSERT_NEAR(j[static_cast<std::size_t>(r * s.dof_count() + k)], w[r], kJacobianTolerance)
              << "link " << link << " dof " << s.dof_name(k);
      }
    }
  }
}

TEST(Jacobian, NonAncestorColumnsAreZero) {
  const Skeleton s = test::make_mixed_tree();
  Pose pose(s);
  const int knee = s.find_joint("knee");
  const Matrix j = point_jacobian(s, pose, knee, Vec3(0.0, 0.0, -0.2));
  for (int k = 0; k < s.dof_count(); ++k) {
    if (s.is_ancestor(s.dof_joint(k), knee)) continue;
    for (int r = 0; r < 3; ++r) EXPECT_EQ(j(r, k), 0.0) << s.dof_name(k);
  }
}

TEST(Jacobian, WritesEveryColumnOfAChainOrTree) {
  // into a buffer of NaNs: the columns of DOF that do not move the link must be zeroed, both for
  // a link partway along a serial chain (those after it) and in a tree (other branches)
  const Skeleton chain = test::make_chain(JointType::kRevolute, 6);
  const Skeleton tree = test::make_mixed_tree();
  for (const Skeleton* s : {&chain, &tree}) {
    Pose pose(*s);
    const int n = s->dof_count();
    for (int link = 0; link < s->link_count(); ++link) {
      std::vector<double> out(static_cast<std::size_t>(3 * n), NAN);
      point_jacobian(*s, pose, link, Vec3(0.1, 0.0, 0.0), out.data());
      const Matrix j = point_jacobian(*s, pose, link, Vec3(0.1, 0.0, 0.0));
      for (int i = 0; i < 3 * n; ++i) ASSERT_EQ(out[i], j.data()[i]) << s->name() << " " << link;
      for (int k = 0; k < n; ++k) {
        if (s->is_ancestor(s->dof_joint(k), link)) continue;
        for (int r = 0; r < 3; ++r) EXPECT_EQ(out[r * n + k], 0.0) << s->dof_name(k);
      }
    }
  }
}

}  // namespace
}  // namespace marionette
