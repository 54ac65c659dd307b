// One DLS step's linear algebra (src/kinematics/dls_system.cpp) against dense Eigen solves of the
// textbook formulas, on random Jacobians with random joint weights: both one-level paths (the
// m x m and the n x n system), the two priority levels, and the null-space rest pull.
#include "dls_system.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

namespace marionette {
namespace {

using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Agreement with the reference, relative to the size of the answer: the systems are well
// conditioned (damping > 0, random full-rank J), so only rounding separates the two.
constexpr double kRelativeAgreement = 1e-9;

struct Case {
  int m = 0, n = 0;
  RowMajor j;
  Vec w, dp, z;
  std::vector<char> held;
};

Case random_case(int m, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), weight(0.5, 4.0);
  Case c;
  c.m = m;
  c.n = n;
  c.j = RowMajor(m, n);
  for (int r = 0; r < m; ++r)
    for (int k = 0; k < n; ++k) c.j(r, k) = unit(rng);
  c.w = Vec(n);
  c.z = Vec(n);
  for (int k = 0; k < n; ++k) c.w[k] = weight(rng), c.z[k] = 0.1 * unit(rng);
  c.dp = Vec(m);
  for (int r = 0; r < m; ++r) c.dp[r] = 0.1 * unit(rng);
  c.held.assign(static_cast<std::size_t>(m), 0);
  return c;
}

struct Answer {
  Vec dtheta, jd;
  bool rows = false;
};

Answer ours(const Case& c, double d1, double d2, bool pull, DlsPath path = DlsPath::kSmaller) {
  std::vector<double> w(c.w.data(), c.w.data() + c.n), inv_w(static_cast<std::size_t>(c.n));
  for (int k = 0; k < c.n; ++k) inv_w[k] = 1.0 / w[k];
  bool any_held = false;
  for (char h : c.held) any_held = any_held || h;
  DlsProblem p;
  p.jacobian = c.j.data();
  p.m = c.m;
  p.n = c.n;
  p.w = w.data();
  p.inv_w = inv_w.data();
  p.unit = false;
  p.dp = c.dp.data();
  p.held = any_held ? c.held.data() : nullptr;
  p.held_damping = d1;
  p.pulled_damping = d2;
  p.pull = pull ? c.z.data() : nullptr;
  p.path = path;
  DlsSystem system;
  Answer a;
  a.dtheta = Vec(c.n);
  a.jd = Vec(c.m);
  EXPECT_TRUE(system.solve(p, a.dtheta.data(), a.jd.data()));
  a.rows = system.used_row_system();
  return a;
}

// W^-1 J^T (J W^-1 J^T + d I)^-1 dp
Vec reference_rows(const Mat& j, const Vec& w, const Vec& dp, double d) {
  const Mat winv = w.cwiseInverse().asDiagonal();
  const Mat g = j * winv * j.transpose() + d * Mat::Identity(j.rows(), j.rows());
  return winv * j.transpose() * g.ldlt().solve(dp);
}

// (J^T J + d W)^-1 J^T dp
Vec reference_columns(const Mat& j, const Vec& w, const Vec& dp, double d) {
  const Mat a = j.transpose() * j + d * Mat(w.asDiagonal());
  return a.ldlt().solve(j.transpose() * dp);
}

// the W-orthogonal projector onto the null space of J (J of full row rank)
Mat null_projector(const Mat& j, const Vec& w) {
  const Mat winv = w.cwiseInverse().asDiagonal();
  const Mat g = j * winv * j.transpose();
  return Mat::Identity(j.cols(), j.cols()) - winv * j.transpose() * g.ldlt().solve(j);
}

// strict priority: held rows first (damped), pulled rows in the held rows' null space (damped)
Vec reference_priority(const Case& c, double d1, double d2) {
  std::vector<int> h, q;
  for (int r = 0; r < c.m; ++r) (c.held[r] ? h : q).push_back(r);
  Mat j1(h.size(), c.n), j2(q.size(), c.n);
  Vec dp1(h.size()), dp2(q.size());
  for (std::size_t i = 0; i < h.size(); ++i) j1.row(i) = c.j.row(h[i]), dp1[i] = c.dp[h[i]];
  for (std::size_t i = 0; i < q.size(); ++i) j2.row(i) = c.j.row(q[i]), dp2[i] = c.dp[q[i]];
  const Mat winv = c.w.cwiseInverse().asDiagonal();
  const Vec dtheta1 = reference_rows(j1, c.w, dp1, d1);
  const Mat b = j2 * null_projector(j1, c.w);
  const Mat s = b * winv * b.transpose() + d2 * Mat::Identity(b.rows(), b.rows());
  const Vec dtheta2 = winv * b.transpose() * s.ldlt().solve(dp2 - j2 * dtheta1);
  return dtheta1 + dtheta2;
}

void expect_close(const Vec& got, const Vec& want, const char* what) {
  ASSERT_EQ(got.size(), want.size());
  const double scale = std::max(1.0, want.norm());
  EXPECT_LE((got - want).norm(), kRelativeAgreement * scale)
      << what << ": |difference| " << (got - want).norm() << ", |want| " << want.norm();
}

TEST(DlsSystem, BothOneLevelPathsMatchEigenWithWeights) {
  std::mt19937 rng(31);
  for (const auto& [m, n] : {std::pair{3, 10}, {6, 12}, {9, 7}, {12, 5}, {4, 4}}) {
    const Case c = random_case(m, n, rng);
    const double d = 0.02;
    const Answer smaller = ours(c, d, d, false);
    EXPECT_EQ(smaller.rows, m <= n);
    const Vec want =
        m <= n ? reference_rows(c.j, c.w, c.dp, d) : reference_columns(c.j, c.w, c.dp, d);
    expect_close(smaller.dtheta, want, "smaller system");
    expect_close(smaller.jd, c.j * smaller.dtheta, "J dtheta");
    // the other path on the same J gives the same step (push-through identity)
    const Answer rows = ours(c, d, d, false, DlsPath::kRows);
    const Answer columns = ours(c, d, d, false, DlsPath::kColumns);
    EXPECT_TRUE(rows.rows);
    EXPECT_FALSE(columns.rows);
    expect_close(rows.dtheta, reference_rows(c.j, c.w, c.dp, d), "m x m path");
    expect_close(columns.dtheta, reference_columns(c.j, c.w, c.dp, d), "n x n path");
    expect_close(rows.dtheta, columns.dtheta, "the two paths");
    expect_close(rows.jd, c.j * rows.dtheta, "J dtheta, m x m");
    expect_close(columns.jd, c.j * columns.dtheta, "J dtheta, n x n");
  }
}

TEST(DlsSystem, TwoLevelsMatchEigenStrictPriority) {
  std::mt19937 rng(32);
  // held rows interleaved with pulled ones; under- and over-determined
  for (const auto& [m, n] : {std::pair{9, 20}, {12, 15}, {12, 8}}) {
    Case c = random_case(m, n, rng);
    for (int r = 3; r < 6; ++r) c.held[r] = 1;
    if (m >= 12)
      for (int r = 9; r < 12; ++r) c.held[r] = 1;
    const double d1 = 1e-3, d2 = 0.05;
    const Answer got = ours(c, d1, d2, false);
    EXPECT_TRUE(got.rows);
    expect_close(got.dtheta, reference_priority(c, d1, d2), "two levels");
    expect_close(got.jd, c.j * got.dtheta, "J dtheta");
  }
}

TEST(DlsSystem, PulledRowsDoNotMoveHeldRows) {
  // with nothing asked of the held rows, the pulled level's step moves them by rounding only
  std::mt19937 rng(33);
  Case c = random_case(9, 14, rng);
  for (int r = 0; r < 6; ++r) c.held[r] = 1, c.dp[r] = 0.0;
  for (int r = 6; r < 9; ++r) c.dp[r] = 3.0;  // far out, as a target out of reach
  const Answer got = ours(c, 0.02, 0.02, false);
  const Vec moved = c.j * got.dtheta;
  EXPECT_GT(moved.tail(3).norm(), 0.1);  // the pulled rows moved
  EXPECT_LE(moved.head(6).norm(), 1e-12 * moved.tail(3).norm());
}

TEST(DlsSystem, RestPullIsProjectedIntoTheNullSpace) {
  std::mt19937 rng(34);
  const double d = 0.01;
  {
    // one level: dtheta = rows step + (I - W^-1 J^T (J W^-1 J^T)^-1 J) z
    const Case c = random_case(6, 15, rng);
    const Answer got = ours(c, d, d, true);
    const Vec want = reference_rows(c.j, c.w, c.dp, d) + null_projector(c.j, c.w) * c.z;
    expect_close(got.dtheta, want, "one level with pull");
    expect_close(got.jd, c.j * got.dtheta, "J dtheta");
  }
  {
    // two levels: the pull in the null space of every row
    Case c = random_case(9, 18, rng);
    for (int r = 0; r < 3; ++r) c.held[r] = 1;
    const Answer got = ours(c, d, 2 * d, true);
    const Vec want = reference_priority(c, d, 2 * d) + null_projector(c.j, c.w) * c.z;
    expect_close(got.dtheta, want, "two levels with pull");
    expect_close(got.jd, c.j * got.dtheta, "J dtheta");
  }
}

TEST(DlsSystem, ConflictingHeldRowsShareTheErrorByLeastSquares) {
  // two held rows asking for different motions of the same thing: damped least squares between
  // them (the mean, for equal rows), and the pulled rows still solved in what is left
  std::mt19937 rng(35);
  Case c = random_case(6, 10, rng);
  c.j.row(1) = c.j.row(0);
  c.held[0] = c.held[1] = 1;
  c.dp[0] = 0.1;
  c.dp[1] = -0.05;
  const double d = 1e-6;
  const Answer got = ours(c, d, d, false);
  const Vec moved = c.j * got.dtheta;
  EXPECT_NEAR(moved[0], 0.025, 1e-6);  // (0.1 - 0.05) / 2
  EXPECT_NEAR(moved[1], 0.025, 1e-6);
  // the reference with an exact pseudo-inverse for the rank-deficient held rows
  const Mat winv = c.w.cwiseInverse().asDiagonal();
  const Mat half = c.w.cwiseSqrt().asDiagonal(),
            inv_half = c.w.cwiseSqrt().cwiseInverse().asDiagonal();
  const Mat j1 = c.j.topRows(2), j2 = c.j.bottomRows(4);
  const Mat a1 = j1 * inv_half;
  const Mat p1 =
      inv_half *
      (Mat::Identity(c.n, c.n) - a1.completeOrthogonalDecomposition().pseudoInverse() * a1) * half;
  const Vec dtheta1 = reference_rows(j1, c.w, c.dp.head(2), d);
  const Mat b = j2 * p1;
  const Mat s = b * winv * b.transpose() + d * Mat::Identity(4, 4);
  const Vec want = dtheta1 + winv * b.transpose() * s.ldlt().solve(c.dp.tail(4) - j2 * dtheta1);
  expect_close(got.dtheta, want, "conflicting held rows");
  for (int r = 2; r < 6; ++r) EXPECT_NEAR(moved[r], c.dp[r], 1e-4) << "pulled row " << r;
}

}  // namespace
}  // namespace marionette
