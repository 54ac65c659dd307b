// Keyframe clips: key bookkeeping and sampling. The blend per joint type is listed at the top of
// include/marionette/motion/clip.hpp:
//   linear      q(s) = (1 - s) q_a + s q_b
//   wrapped     q(s) = q_a + s remainder(q_b - q_a, 2 pi)
//   slerp       R(s) = R_a exp(s log(R_a^T R_b)),  r(s) = log R(s) moved next to r_a
#include "marionette/motion/clip.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "marionette/kinematics/pose.hpp"

namespace marionette {
namespace {

// Below this angle (radians) a rotation vector has no usable direction.
constexpr double kTinyAngle = 1e-12;

// Whether a revolute joint's range allows a full turn, so that the shorter way round is always
// a legal path (a narrower range may exclude it: a knee does not swing through its back).
bool wraps_around(const Skeleton& s, int dof) {
  return !(s.upper(dof) - s.lower(dof) < 2.0 * kPi);
}

Vec3 rotation_at(const std::vector<double>& q, int k) {
  return {q[k], q[k + 1], q[k + 2]};
}

// Blends keys a and b at fraction s in (0, 1) into q.
void blend(const Skeleton& skel, const std::vector<double>& a, const std::vector<double>& b,
           double s, std::vector<double>& q) {
  for (int i = 0; i < skel.joint_count(); ++i) {
    const int k = skel.dof_offset(i);
    switch (skel.joint_type(i)) {
      case JointType::kRevolute:
        q[k] = wraps_around(skel, k) ? interpolate_angle_shorter(a[k], b[k], s)
                                     : (1.0 - s) * a[k] + s * b[k];
        break;
      case JointType::kPrismatic:
        q[k] = (1.0 - s) * a[k] + s * b[k];
        break;
      case JointType::kFree:
      case JointType::kSpherical: {
        // free: translation first, linearly; then the rotation like a spherical joint
        int kr = k;
        if (skel.joint_type(i) == JointType::kFree) {
          for (int d = 0; d < 3; ++d) q[k + d] = (1.0 - s) * a[k + d] + s * b[k + d];
          kr = k + 3;
        }
        const Vec3 r = slerp_rotation_vectors(rotation_at(a, kr), rotation_at(b, kr), s);
        q[kr] = r.x, q[kr + 1] = r.y, q[kr + 2] = r.z;
        break;
      }
      case JointType::kFixed:
        break;
    }
  }
}

}  // namespace

const char* clip_end_name(ClipEnd end) {
  return end == ClipEnd::kLoop ? "loop" : "clamp";
}

Clip make_clip(const Skeleton& skeleton, const std::string& model_name) {
  Clip clip;
  clip.model = model_name.empty() ? skeleton.name() : model_name;
  for (int k = 0; k < skeleton.dof_count(); ++k) clip.dof_names.push_back(skeleton.dof_name(k));
  return clip;
}

void set_key(Clip& clip, double time, std::vector<double> q) {
  auto at = std::lower_bound(clip.keys.begin(), clip.keys.end(), time,
                             [](const ClipKey& k, double t) { return k.time < t; });
  if (at != clip.keys.end() && at->time == time)
    at->q = std::move(q);
  else
    clip.keys.insert(at, ClipKey{time, std::move(q)});
}

Result<void> check_clip(const Clip& clip, const Skeleton& skeleton) {
  const std::string model = "the model '" + skeleton.name() + "'";
  const std::size_t n = static_cast<std::size_t>(skeleton.dof_count());
  if (clip.dof_names.size() != n)
    return make_error("the clip has " + std::to_string(clip.dof_names.size()) + " DOF but " +
                      model + " has " + std::to_string(n));
  for (int k = 0; k < skeleton.dof_count(); ++k)
    if (clip.dof_names[k] != skeleton.dof_name(k))
      return make_error("DOF " + std::to_string(k) + " is '" + clip.dof_names[k] +
                        "' in the clip but '" + skeleton.dof_name(k) + "' in " + model);
  for (std::size_t i = 0; i < clip.keys.size(); ++i) {
    const ClipKey& key = clip.keys[i];
    const std::string which = "key " + std::to_string(i);
    if (key.q.size() != n)
      return make_error(which + " has " + std::to_string(key.q.size()) + " values, expected " +
                        std::to_string(n));
    if (!std::isfinite(key.time)) return make_error(which + ": time is not finite");
    if (i > 0 && !(key.time > clip.keys[i - 1].time))
      return make_error(which + ": times must increase");
    for (double v : key.q)
      if (!std::isfinite(v)) return make_error(which + ": values must be finite");
  }
  return {};
}

Vec3 nearest_equivalent_rotation_vector(const Vec3& r, const Vec3& reference) {
  // the rotation vectors of one rotation are u (theta + 2 pi k); the distance to the reference is
  // smallest for the k nearest (dot(reference, u) - theta) / 2 pi
  double theta = norm(r);
  Vec3 u;
  if (theta > kTinyAngle) {
    u = r / theta;
  } else {
    const double ref = norm(reference);
    if (ref < kPi) return r;
    u = reference / ref;  // the identity: 2 pi k in the reference's direction
    theta = 0.0;
  }
  const double k = std::round((dot(reference, u) - theta) / (2.0 * kPi));
  if (k == 0.0) return r;
  return u * (theta + 2.0 * kPi * k);
}

Vec3 slerp_rotation_vectors(const Vec3& a, const Vec3& b, double s) {
  const Mat3 ra = exp_so3(a);
  const Vec3 w = log_so3(glm::transpose(ra) * exp_so3(b));  // |w| <= pi: the shorter arc
  return nearest_equivalent_rotation_vector(log_so3(ra * exp_so3(s * w)), a);
}

double interpolate_angle_shorter(double a, double b, double s) {
  return a + s * std::remainder(b - a, 2.0 * kPi);
}

void sample_clip(const Skeleton& skeleton, const Clip& clip, double seconds,
                 std::vector<double>& q) {
  // the cheap part of check_clip (the loaders run all of it)
  assert(clip.dof_names.size() == static_cast<std::size_t>(skeleton.dof_count()));
  assert(clip.keys.empty() || clip.keys.front().q.size() == clip.dof_names.size());
  const auto& keys = clip.keys;
  if (keys.empty()) {
    q.assign(static_cast<std::size_t>(skeleton.dof_count()), 0.0);
    clamp_to_limits(skeleton, q);
    return;
  }
  // map the time into [t_first, t_last]
  const double t0 = clip.start_time(), period = clip.duration();
  double t = seconds;
  if (clip.end == ClipEnd::kLoop && period > 0.0) {
    double phase = std::fmod(t - t0, period);
    if (phase < 0.0) phase += period;
    if (!(phase < period)) phase = 0.0;  // fmod rounding, and a non-finite time
    t = t0 + phase;
  }
  if (!(t > t0)) {
    q = keys.front().q;
    return;
  }
  // the first key after t; keys[b - 1] is at or before it
  const auto after = std::upper_bound(keys.begin(), keys.end(), t,
                                      [](double time, const ClipKey& k) { return time < k.time; });
  if (after == keys.end()) {
    q = keys.back().q;
    return;
  }
  const ClipKey& a = *(after - 1);
  if (t == a.time) {
    q = a.q;
    return;
  }
  const double s = (t - a.time) / (after->time - a.time);
  q = a.q;
  blend(skeleton, a.q, after->q, s, q);
}

}  // namespace marionette
