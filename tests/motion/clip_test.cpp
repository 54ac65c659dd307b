#include "marionette/motion/clip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "marionette/kinematics/pose.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

constexpr double kDeg = kPi / 180.0;

// The angle of the rotation that takes a to b (0 when they are the same rotation).
double rotation_distance(const Mat3& a, const Mat3& b) {
  return norm(log_so3(glm::transpose(a) * b));
}

// An independent slerp, written from the textbook quaternion formula (not from clip.cpp's
// matrix form R_a exp(s log(R_a^T R_b))):
//   q(r) = (cos(|r|/2), sin(|r|/2) r/|r|),  flip q_b if q_a . q_b < 0 (the shorter arc),
//   q(s) = (sin((1-s) W) q_a + sin(s W) q_b) / sin W,  cos W = q_a . q_b,
// and the rotation matrix of a unit quaternion (w, x, y, z), row by row.
struct Quat {
  double w, x, y, z;
};
Quat quat_from_rotation_vector(const Vec3& r) {
  const double angle = norm(r);
  if (angle == 0.0) return {1, 0, 0, 0};
  const double s = std::sin(angle / 2) / angle;
  return {std::cos(angle / 2), s * r.x, s * r.y, s * r.z};
}
Mat3 matrix_from_quat(const Quat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  Mat3 m;  // m[column][row]
  m[0][0] = 1 - 2 * (y * y + z * z), m[1][0] = 2 * (x * y - w * z), m[2][0] = 2 * (x * z + w * y);
  m[0][1] = 2 * (x * y + w * z), m[1][1] = 1 - 2 * (x * x + z * z), m[2][1] = 2 * (y * z - w * x);
  m[0][2] = 2 * (x * z - w * y), m[1][2] = 2 * (y * z + w * x), m[2][2] = 1 - 2 * (x * x + y * y);
  return m;
}
Mat3 textbook_slerp(const Vec3& ra, const Vec3& rb, double s) {
  const Quat a = quat_from_rotation_vector(ra);
  Quat b = quat_from_rotation_vector(rb);
  double c = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  if (c < 0) b = {-b.w, -b.x, -b.y, -b.z}, c = -c;
  const double omega = std::acos(std::min(1.0, c));
  const double ka = std::sin((1 - s) * omega) / std::sin(omega);
  const double kb = std::sin(s * omega) / std::sin(omega);
  return matrix_from_quat(
      {ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z});
}

JointDesc joint(const std::string& name, JointType type, int parent, const Vec3& center,
                const Vec3& axis = {0, 0, 1}) {
  JointDesc d;
  d.name = name;
  d.type = type;
  d.parent = parent;
  d.center = center;
  d.axis = axis;
  return d;
}

// root free, an unlimited hinge, a hinge limited to (-179deg, 179deg), one limited to
// [-2 pi, 2 pi] (a full turn and more), a slider, a ball joint
Skeleton one_of_each() {
  std::vector<JointDesc> j;
  j.push_back(joint("root", JointType::kFree, -1, {0, 0, 1}));
  j.push_back(joint("spin", JointType::kRevolute, 0, {0, 0, 1.2}));
  j.push_back(joint("hinge", JointType::kRevolute, 1, {0, 0, 1.4}, {1, 0, 0}));
  j.back().lower = {-179 * kDeg};
  j.back().upper = {179 * kDeg};
  j.push_back(joint("dial", JointType::kRevolute, 2, {0, 0, 1.5}, {0, 1, 0}));
  j.back().lower = {-2 * kPi};
  j.back().upper = {2 * kPi};
  j.push_back(joint("slide", JointType::kPrismatic, 3, {0, 0, 1.6}, {0, 0, 1}));
  j.push_back(joint("ball", JointType::kSpherical, 4, {0, 0, 1.8}));
  return std::move(Skeleton::create("each", j)).value();
}
// DOF layout of one_of_each()
constexpr int kRootT = 0, kRootR = 3, kSpin = 6, kHinge = 7, kDial = 8, kSlide = 9, kBall = 10;
constexpr int kDofs = 13;

Clip two_keys(const Skeleton& s, const std::vector<double>& a, const std::vector<double>& b,
              double t0 = 0.0, double t1 = 1.0) {
  Clip clip = make_clip(s);
  set_key(clip, t0, a);
  set_key(clip, t1, b);
  return clip;
}

std::vector<double> sample(const Skeleton& s, const Clip& clip, double t) {
  std::vector<double> q;
  sample_clip(s, clip, t, q);
  return q;
}

TEST(Clip, MakeClipTakesTheSkeletonsNames) {
  const Skeleton s = one_of_each();
  const Clip clip = make_clip(s);
  EXPECT_EQ(clip.model, "each");
  ASSERT_EQ(clip.dof_names.size(), static_cast<std::size_t>(kDofs));
  EXPECT_EQ(clip.dof_names[kRootT], "root.tx");
  EXPECT_EQ(clip.dof_names[kSpin], "spin");
  EXPECT_EQ(clip.dof_names[kBall + 2], "ball.z");
  EXPECT_EQ(make_clip(s, "other").model, "other");
}

TEST(Clip, AtKeysTheKeysValuesComeBackExactly) {
  const Skeleton s = test::make_mixed_tree();
  std::mt19937 rng(7);
  Clip clip = make_clip(s);
  const double times[] = {0.0, 0.4, 1.5, 2.0};
  std::vector<std::vector<double>> qs;
  for (double t : times) {
    qs.push_back(test::random_q(s, rng, 2.5));
    set_key(clip, t, qs.back());
  }
  ASSERT_TRUE(check_clip(clip, s).ok());
  for (int i = 0; i < 4; ++i) EXPECT_EQ(sample(s, clip, times[i]), qs[i]) << "key " << i;
}

TEST(Clip, LinearBetweenKeysForSlidesTranslationsAndLimitedHinges) {
  const Skeleton s = one_of_each();
  std::vector<double> a(kDofs, 0.0), b(kDofs, 0.0);
  a[kRootT] = 1.0, b[kRootT] = 3.0;
  a[kRootT + 2] = -0.5, b[kRootT + 2] = 0.5;
  a[kSlide] = 0.1, b[kSlide] = 0.3;
  a[kHinge] = 0.2, b[kHinge] = -1.0;
  const Clip clip = two_keys(s, a, b, 2.0, 4.0);
  // t = 2.5 is a quarter of the way: (1 - s) a + s b with s = 0.25
  const auto q = sample(s, clip, 2.5);
  EXPECT_NEAR(q[kRootT], 1.5, 1e-15);
  EXPECT_NEAR(q[kRootT + 1], 0.0, 1e-15);
  EXPECT_NEAR(q[kRootT + 2], -0.25, 1e-15);
  EXPECT_NEAR(q[kSlide], 0.15, 1e-15);
  EXPECT_NEAR(q[kHinge], -0.1, 1e-15);
  EXPECT_NEAR(sample(s, clip, 3.0)[kHinge], -0.4, 1e-15);
}

TEST(Clip, UnlimitedHingesWrapAroundTheShorterWay) {
  // keys at 170deg and -170deg are 20deg apart through 180deg, not 340deg through 0
  const Skeleton s = one_of_each();
  std::vector<double> a(kDofs, 0.0), b(kDofs, 0.0);
  a[kSpin] = a[kDial] = a[kHinge] = 170 * kDeg;
  b[kSpin] = b[kDial] = b[kHinge] = -170 * kDeg;
  const Clip clip = two_keys(s, a, b);
  const auto half = sample(s, clip, 0.5), quarter = sample(s, clip, 0.25);
  EXPECT_NEAR(half[kSpin], 180 * kDeg, 1e-12);  // continues past pi from the first key
  EXPECT_NEAR(quarter[kSpin], 175 * kDeg, 1e-12);
  EXPECT_NEAR(sample(s, clip, 0.75)[kSpin], 185 * kDeg, 1e-12);  // = -175deg, the same angle
  // limits of [-2 pi, 2 pi] allow the full turn: it wraps too
  EXPECT_NEAR(half[kDial], 180 * kDeg, 1e-12);
  // limits (-179deg, 179deg) exclude the way through 180deg: linear, through 0
  EXPECT_NEAR(half[kHinge], 0.0, 1e-12);
  EXPECT_NEAR(quarter[kHinge], 85 * kDeg, 1e-12);
  // and the helper on its own, both directions
  EXPECT_NEAR(interpolate_angle_shorter(-170 * kDeg, 170 * kDeg, 0.25), -175 * kDeg, 1e-12);
  EXPECT_NEAR(interpolate_angle_shorter(0.1, 0.5, 0.5), 0.3, 1e-15);
  EXPECT_NEAR(interpolate_angle_shorter(0.0, 3 * kPi + 0.2, 0.5), -0.5 * (kPi - 0.2), 1e-12);
}

TEST(Clip, BallJointsSlerpLikeAQuaternionSlerp) {
  const Skeleton s = one_of_each();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 ra(u(rng), u(rng), u(rng)), rb(u(rng), u(rng), u(rng));
    std::vector<double> a(kDofs, 0.0), b(kDofs, 0.0);
    for (int k = 0; k < 3; ++k) {
      a[kBall + k] = ra[k], b[kBall + k] = rb[k];
      a[kRootR + k] = rb[k], b[kRootR + k] = ra[k];  // the free root's rotation, reversed
    }
    const Clip clip = two_keys(s, a, b);
    for (double t : {0.1, 0.37, 0.5, 0.9}) {
      const auto q = sample(s, clip, t);
      const Mat3 ball = exp_so3({q[kBall], q[kBall + 1], q[kBall + 2]});
      const Mat3 root = exp_so3({q[kRootR], q[kRootR + 1], q[kRootR + 2]});
      EXPECT_LT(rotation_distance(ball, textbook_slerp(ra, rb, t)), 1e-12) << trial << " " << t;
      EXPECT_LT(rotation_distance(root, textbook_slerp(rb, ra, t)), 1e-12) << trial << " " << t;
    }
  }
}

TEST(Clip, SlerpIsNotAPerComponentBlend) {
  // a quarter turn about x to a quarter turn about y: the per-component blend at s = 0.5 is
  // (pi/4, pi/4, 0), a turn of 63.6deg about the diagonal; the slerp midpoint turns by the half
  // of the 120deg between them away from each end (60deg), and about a different axis
  const Vec3 ra(kPi / 2, 0, 0), rb(0, kPi / 2, 0);
  const Vec3 mid = slerp_rotation_vectors(ra, rb, 0.5);
  const Mat3 lerp = exp_so3(0.5 * (ra + rb));
  EXPECT_GT(rotation_distance(exp_so3(mid), lerp), 1e-2);
  EXPECT_NEAR(rotation_distance(exp_so3(ra), exp_so3(mid)), 60 * kDeg, 1e-12);
  EXPECT_NEAR(rotation_distance(exp_so3(rb), exp_so3(mid)), 60 * kDeg, 1e-12);
  EXPECT_LT(rotation_distance(exp_so3(mid), textbook_slerp(ra, rb, 0.5)), 1e-12);
}

TEST(Clip, SlerpAcrossHalfATurnStaysContinuous) {
  // 170deg about x to 170deg about -x: the shorter arc (20deg) passes through 180deg, where the
  // principal rotation vector flips from +pi x to -pi x; sampled values continue from the first
  // key instead (|r| goes past pi) and never jump
  const Skeleton s = one_of_each();
  std::vector<double> a(kDofs, 0.0), b(kDofs, 0.0);
  a[kBall] = 170 * kDeg;
  b[kBall] = -170 * kDeg;
  const Clip clip = two_keys(s, a, b);
  double previous = a[kBall];
  for (int i = 1; i < 100; ++i) {
    const double t = i / 100.0;
    const auto q = sample(s, clip, t);
    EXPECT_NEAR(q[kBall], (170 + 20 * t) * kDeg, 1e-9) << t;
    EXPECT_NEAR(q[kBall + 1], 0.0, 1e-12);
    EXPECT_LT(std::abs(q[kBall] - previous), 1 * kDeg);
    previous = q[kBall];
  }
}

TEST(Clip, NearestEquivalentRotationVector) {
  const Vec3 r(0, 0, kPi - 0.1);
  // the same rotation is (pi - 0.1 - 2 pi) z = -(pi + 0.1) z, nearer a reference at -3 z
  const Vec3 flipped = nearest_equivalent_rotation_vector(r, {0, 0, -3});
  EXPECT_NEAR(flipped.z, -(kPi + 0.1), 1e-12);
  EXPECT_LT(rotation_distance(exp_so3(flipped), exp_so3(r)), 1e-12);
  EXPECT_EQ(nearest_equivalent_rotation_vector(r, {0, 0, 2}), r);  // already nearest: unchanged
  EXPECT_NEAR(nearest_equivalent_rotation_vector(r, {0, 0, 3 * kPi}).z, 3 * kPi - 0.1, 1e-12);
  // the identity near a reference 2 pi away is a full turn about the reference's direction
  const Vec3 full = nearest_equivalent_rotation_vector(Vec3(0.0), {0, 6.0, 0});
  EXPECT_NEAR(full.y, 2 * kPi, 1e-12);
  EXPECT_EQ(nearest_equivalent_rotation_vector(Vec3(0.0), {0, 1, 0}), Vec3(0.0));
}

TEST(Clip, ClampHoldsTheEndKeys) {
  const Skeleton s = one_of_each();
  std::vector<double> a(kDofs, 0.1), b(kDofs, 0.2);
  const Clip clip = two_keys(s, a, b, 1.0, 2.0);
  EXPECT_EQ(clip.end, ClipEnd::kClamp);
  EXPECT_EQ(sample(s, clip, -5.0), a);
  EXPECT_EQ(sample(s, clip, 0.999), a);
  EXPECT_EQ(sample(s, clip, 2.0), b);
  EXPECT_EQ(sample(s, clip, 1e9), b);
}

TEST(Clip, LoopRepeatsFromTheFirstKey) {
  const Skeleton s = one_of_each();
  Clip clip = make_clip(s);
  for (int i = 0; i < 3; ++i) set_key(clip, 1.0 + i, std::vector<double>(kDofs, 0.1 * i));
  clip.end = ClipEnd::kLoop;
  // period 2 s over [1, 3): 3.5 is 1.5, 0.5 is 2.5, -7.25 is 2.75
  EXPECT_NEAR(sample(s, clip, 3.5)[kSlide], 0.05, 1e-15);
  EXPECT_NEAR(sample(s, clip, 0.5)[kSlide], 0.15, 1e-15);
  EXPECT_NEAR(sample(s, clip, -7.25)[kSlide], 0.175, 1e-15);
  EXPECT_EQ(sample(s, clip, 3.0), clip.keys[0].q);  // the end wraps to the start
  EXPECT_EQ(sample(s, clip, 5.0), clip.keys[0].q);
  EXPECT_EQ(sample(s, clip, 4.0), clip.keys[1].q);
  // the same clip clamped holds the last key instead
  clip.end = ClipEnd::kClamp;
  EXPECT_EQ(sample(s, clip, 3.5), clip.keys[2].q);
  EXPECT_EQ(sample(s, clip, 0.5), clip.keys[0].q);
}

TEST(Clip, OneKeyIsConstantAndNoKeysIsTheRestPose) {
  std::vector<JointDesc> j;
  j.push_back(joint("a", JointType::kRevolute, -1, {0, 0, 0}));
  j.back().lower = {0.5};
  j.back().upper = {1.0};
  const Skeleton s = std::move(Skeleton::create("limited", j)).value();
  Clip clip = make_clip(s);
  clip.end = ClipEnd::kLoop;
  EXPECT_EQ(sample(s, clip, 3.0), std::vector<double>{0.5});  // rest pose, clamped into limits
  set_key(clip, 2.0, {0.7});
  EXPECT_EQ(sample(s, clip, -1.0), std::vector<double>{0.7});
  EXPECT_EQ(sample(s, clip, 9.0), std::vector<double>{0.7});
}

TEST(Clip, SetKeyKeepsOrderAndReplacesAtTheSameTime) {
  const Skeleton s = one_of_each();
  Clip clip = make_clip(s);
  set_key(clip, 2.0, std::vector<double>(kDofs, 2.0));
  set_key(clip, 0.5, std::vector<double>(kDofs, 0.5));
  set_key(clip, 1.0, std::vector<double>(kDofs, 1.0));
  set_key(clip, 1.0, std::vector<double>(kDofs, -1.0));
  ASSERT_EQ(clip.keys.size(), 3u);
  EXPECT_EQ(clip.keys[0].time, 0.5);
  EXPECT_EQ(clip.keys[1].time, 1.0);
  EXPECT_EQ(clip.keys[1].q[0], -1.0);
  EXPECT_EQ(clip.keys[2].time, 2.0);
  EXPECT_EQ(clip.duration(), 1.5);
}

TEST(Clip, CheckClipSaysWhatDoesNotFit) {
  const Skeleton s = one_of_each();
  Clip clip = two_keys(s, std::vector<double>(kDofs, 0.0), std::vector<double>(kDofs, 1.0));
  EXPECT_TRUE(check_clip(clip, s).ok());
  const Skeleton other = test::make_mixed_tree();
  EXPECT_EQ(check_clip(clip, other).error(), "the clip has 13 DOF but the model 'mixed' has 15");

  Clip renamed = clip;
  renamed.dof_names[kHinge] = "knee";
  EXPECT_EQ(check_clip(renamed, s).error(),
            "DOF 7 is 'knee' in the clip but 'hinge' in the model 'each'");
  Clip short_key = clip;
  short_key.keys[1].q.pop_back();
  EXPECT_EQ(check_clip(short_key, s).error(), "key 1 has 12 values, expected 13");
  Clip unsorted = clip;
  unsorted.keys[1].time = 0.0;
  EXPECT_EQ(check_clip(unsorted, s).error(), "key 1: times must increase");
  Clip nan = clip;
  nan.keys[0].q[3] = std::nan("");
  EXPECT_EQ(check_clip(nan, s).error(), "key 0: values must be finite");
}

}  // namespace
}  // namespace marionette
