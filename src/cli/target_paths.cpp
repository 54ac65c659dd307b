// The shared target paths of target_paths.hpp.
#include "target_paths.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "marionette/numerics/svd.hpp"

namespace marionette::cli {
namespace {

constexpr double kAmplitude = 1.0;       // target excursion, in deviations of the pin's spread
constexpr int kSpreadSamples = 64;       // random poses behind each pin's mean and spread
constexpr double kSpreadFraction = 0.5;  // of each DOF's range (unlimited DOF: kUnlimitedRange)
constexpr double kUnlimitedRange = 0.5;  // radians or metres either side, for unlimited DOF

// Base angular frequencies (rad/s) of the three target axes a; pin l adds l * kFrequencyShift so
// that pins move independently, and its phases are l * kPinPhase + a * kAxisPhase (radians).
constexpr double kFrequencies[3] = {0.9, 1.3, 1.7};
constexpr double kFrequencyShift = 0.23;
constexpr double kPinPhase = 1.1;
constexpr double kAxisPhase = 2.1;

}  // namespace

const plot::Color kModelColors[10] = {
    {31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
    {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};

std::vector<double> random_pose(const Skeleton& s, std::mt19937& rng, double fraction,
                                bool hold_root) {
  std::vector<double> q(static_cast<std::size_t>(s.dof_count()));
  for (int k = 0; k < s.dof_count(); ++k) {
    const bool limited = std::isfinite(s.lower(k)) && std::isfinite(s.upper(k));
    const double mid = limited ? 0.5 * (s.lower(k) + s.upper(k)) : 0.0;
    const double half = limited ? 0.5 * (s.upper(k) - s.lower(k)) * fraction : kUnlimitedRange;
    const double v = std::uniform_real_distribution<double>(mid - half, mid + half)(rng);
    q[k] = hold_root && s.joint_type(s.dof_joint(k)) == JointType::kFree ? 0.0 : v;
  }
  clamp_to_limits(s, q);
  return q;
}

Vec3 TargetPaths::at(std::size_t l, double t) const {
  Vec3 p = mean[l];
  for (int a = 0; a < 3; ++a) p += axes[l][a] * std::sin(frequency[l][a] * t + phase[l][a]);
  return p;
}

double TargetPaths::spread(std::size_t l) const {
  double sum = 0.0;
  for (int a = 0; a < 3; ++a) sum += dot(axes[l][a], axes[l][a]);
  return sum / (kAmplitude * kAmplitude);
}

TargetPaths make_paths(const Skeleton& s, const std::vector<EndEffector>& pins) {
  TargetPaths paths;
  std::mt19937 rng(kSeed);
  std::vector<std::vector<Vec3>> samples(pins.size());
  Pose pose(s);
  for (int i = 0; i < kSpreadSamples; ++i) {
    pose.q = random_pose(s, rng, kSpreadFraction, /*hold_root=*/true);
    forward_kinematics(s, pose);
    for (std::size_t l = 0; l < pins.size(); ++l)
      samples[l].push_back(point_world(pose, pins[l].link, pins[l].p_body));
  }
  const Pose rest(s);
  const Vec3 root = rest.world_from_body[0].translation;
  Svd svd3;
  for (std::size_t l = 0; l < pins.size(); ++l) {
    // mean and covariance of the pin's positions; the covariance's SVD is its eigensystem
    Vec3 mean(0.0);
    for (const Vec3& p : samples[l]) mean += p;
    mean /= static_cast<double>(samples[l].size());
    double cov[9] = {};
    for (const Vec3& p : samples[l]) {
      const Vec3 d = p - mean;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) cov[r * 3 + c] += d[r] * d[c] / samples[l].size();
    }
    svd(cov, 3, 3, svd3);
    std::array<Vec3, 3> axes;
    std::array<double, 3> freq, phase;
    for (int a = 0; a < 3; ++a) {
      const Vec3 axis(svd3.u[0 * 3 + a], svd3.u[1 * 3 + a], svd3.u[2 * 3 + a]);
      axes[a] = axis * (kAmplitude * std::sqrt(std::max(0.0, svd3.s[a])));
      freq[a] = kFrequencies[a] + kFrequencyShift * static_cast<double>(l);
      phase[a] = kPinPhase * static_cast<double>(l) + kAxisPhase * a;
    }
    // the unreachable target: beyond the mean, away from the root
    Vec3 out = mean - root;
    out = norm(out) > kMinAxisLength ? out / norm(out) : Vec3(svd3.u[0], svd3.u[3], svd3.u[6]);
    paths.mean.push_back(mean);
    paths.far.push_back(mean + kFarLengths * s.characteristic_length() * out);
    paths.axes.push_back(axes);
    paths.frequency.push_back(freq);
    paths.phase.push_back(phase);
  }
  return paths;
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::size_t end = comma == std::string::npos ? text.size() : comma;
    if (end > start) out.push_back(text.substr(start, end - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace marionette::cli
