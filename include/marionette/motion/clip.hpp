// Clip: keyframed motion for one model, a list of (time, q) keys sorted by time.
//
// Sampling at time t finds the keys a, b around t (s = (t - t_a) / (t_b - t_a)) and blends them
// per joint:
//   prismatic, free translation   q = (1 - s) q_a + s q_b
//   revolute, limits narrower     q = (1 - s) q_a + s q_b
//     than a full turn
//   revolute, unlimited (or       the shorter way round: q = q_a + s d, d = remainder(q_b - q_a,
//     limits spanning >= 2 pi)      2 pi) in [-pi, pi]; keys 170deg and -170deg pass through 180deg
//   spherical, free rotation      slerp: R(s) = R_a exp(s log(R_a^T R_b)), R = exp([r]x), which is
//                                   quaternion slerp along the shorter arc; the result is written
//                                   as the rotation vector of R(s) nearest r_a (so a motion that
//                                   crosses |r| = pi stays continuous instead of flipping)
//   fixed                         nothing
// At a key's time the key's own values are returned exactly. Between keys a wrapped revolute
// angle or a continued rotation vector may differ from the key values by a multiple of 2 pi (the
// same rotation). Sampling does not clamp into joint limits: keys are played as written.
//
// Before the first key and after the last, ClipEnd::kClamp holds the end key; ClipEnd::kLoop
// repeats [t_first, t_last) with period t_last - t_first (a seamless loop ends with a key equal to
// its first). A clip with one key is that pose at every time; an empty clip is the rest pose.
#pragma once

#include <string>
#include <vector>

#include "marionette/kinematics/skeleton.hpp"
#include "marionette/numerics/math.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

enum class ClipEnd { kClamp, kLoop };

// "clamp" / "loop".
const char* clip_end_name(ClipEnd end);

struct ClipKey {
  double time = 0.0;      // seconds
  std::vector<double> q;  // one value per DOF, as Pose::q
};

struct Clip {
  std::string model;                   // the name of the model the clip was made for
  std::vector<std::string> dof_names;  // Skeleton::dof_name(k) for each DOF, the q layout
  std::vector<ClipKey> keys;           // strictly increasing times, each q of dof_names.size()
  ClipEnd end = ClipEnd::kClamp;

  double start_time() const { return keys.empty() ? 0.0 : keys.front().time; }
  double end_time() const { return keys.empty() ? 0.0 : keys.back().time; }
  double duration() const { return end_time() - start_time(); }
};

// An empty clip for `skeleton`: its name (or `model_name` if given) and DOF names.
Clip make_clip(const Skeleton& skeleton, const std::string& model_name = "");

// Adds a key at `time`, replacing a key already at exactly that time; keeps the keys sorted.
void set_key(Clip& clip, double time, std::vector<double> q);

// Whether the clip can drive `skeleton`: same DOF count and names, every key the right size,
// times finite and strictly increasing, values finite. The error says what differs first, e.g.
// "DOF 2 is 'elbow.x' in the clip but 'elbow' in the model 'Arm'".
Result<void> check_clip(const Clip& clip, const Skeleton& skeleton);

// q at `seconds` (see the top of this file); q is resized to the DOF count. The clip must pass
// check_clip for this skeleton (its DOF count is asserted).
void sample_clip(const Skeleton& skeleton, const Clip& clip, double seconds,
                 std::vector<double>& q);

// The rotation vector of the same rotation as r that is nearest `reference` (r + 2 pi k r/|r|
// for the best integer k); r itself when it already is.
Vec3 nearest_equivalent_rotation_vector(const Vec3& r, const Vec3& reference);

// Slerp of two rotations given as rotation vectors, s in [0, 1], the result nearest a.
Vec3 slerp_rotation_vectors(const Vec3& a, const Vec3& b, double s);

// The revolute angle s of the way from a to b, going the shorter way round.
double interpolate_angle_shorter(double a, double b, double s);

}  // namespace marionette
