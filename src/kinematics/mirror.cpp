// Mirroring a pose across the sagittal plane (mirror.hpp): partners by name, the plane from their
// rest centres, the sign of each mirrored DOF from the reflected axes.
#include "marionette/kinematics/mirror.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "marionette/kinematics/pose.hpp"

namespace marionette {
namespace {

// Mirrored axes agree to within this (|M u_from . u_to| >= it), else the pair is skipped.
constexpr double kAxisAgreement = 0.95;
// Partners whose rest centres are closer than this fraction of the character's size give no
// direction for the plane.
constexpr double kMinSeparation = 1e-6;

bool is_upper(char c) {
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}
bool is_digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

// `word` in one of its cases: 0 "left", 1 "Left", 2 "LEFT".
std::string in_case(std::string word, int form) {
  for (std::size_t i = 0; i < word.size(); ++i)
    if (form == 2 || (form == 1 && i == 0))
      word[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(word[i])));
  return word;
}

}  // namespace

std::string mirror_name(const std::string& name, bool* is_left) {
  auto side = [&](bool left) {
    if (is_left) *is_left = left;
  };
  // the whole words first
  for (int left = 1; left >= 0; --left) {
    for (int form = 0; form < 3; ++form) {
      const std::string word = in_case(left ? "left" : "right", form);
      const std::size_t at = name.find(word);
      if (at == std::string::npos) continue;
      side(left != 0);
      return name.substr(0, at) + in_case(left ? "right" : "left", form) +
             name.substr(at + word.size());
    }
  }
  const std::size_t n = name.size();
  if (n < 2) return "";
  // "l_arm" / "r_arm", "L_arm"
  if (name[1] == '_' && std::string("lrLR").find(name[0]) != std::string::npos) {
    const bool left = name[0] == 'l' || name[0] == 'L';
    side(left);
    std::string out = name;
    out[0] = left ? (name[0] == 'l' ? 'r' : 'R') : (name[0] == 'r' ? 'l' : 'L');
    return out;
  }
  // "arm_l" / "arm.R"
  if ((name[n - 2] == '_' || name[n - 2] == '.') &&
      std::string("lrLR").find(name[n - 1]) != std::string::npos) {
    const char c = name[n - 1];
    const bool left = c == 'l' || c == 'L';
    side(left);
    std::string out = name;
    out[n - 1] = left ? (c == 'l' ? 'r' : 'R') : (c == 'r' ? 'l' : 'L');
    return out;
  }
  // "LHipJoint" / "RThumb", "L1"
  if ((name[0] == 'L' || name[0] == 'R') && (is_upper(name[1]) || is_digit(name[1]))) {
    const bool left = name[0] == 'L';
    side(left);
    std::string out = name;
    out[0] = left ? 'R' : 'L';
    return out;
  }
  return "";
}

Result<MirrorMap> make_mirror_map(const Skeleton& skeleton) {
  MirrorMap map;
  // partners by name
  for (int i = 0; i < skeleton.joint_count(); ++i) {
    bool left = false;
    const std::string other = mirror_name(skeleton.joint_name(i), &left);
    if (other.empty() || !left) continue;
    const int j = skeleton.find_joint(other);
    if (j < 0 || j == i) continue;
    map.pairs.push_back({i, j, 1.0});
  }
  if (map.pairs.empty())
    return make_error("'" + skeleton.name() + "' has no left/right joint names to mirror");

  // the sagittal plane's normal: from the right centres to the left ones
  Vec3 sum(0.0);
  for (const MirrorMap::Pair& p : map.pairs) {
    const Vec3 d = skeleton.center(p.left) - skeleton.center(p.right);
    if (norm(d) > kMinSeparation * skeleton.characteristic_length()) sum += d / norm(d);
  }
  if (norm(sum) > 0.0) map.normal = sum / norm(sum);
  const Vec3 n = map.normal;
  auto reflect = [&](const Vec3& v) { return v - 2.0 * dot(n, v) * n; };

  // each pair's sign, or why it cannot be mirrored
  std::vector<MirrorMap::Pair> kept;
  for (MirrorMap::Pair p : map.pairs) {
    const JointType t = skeleton.joint_type(p.left);
    const std::string names = skeleton.joint_name(p.left) + " / " + skeleton.joint_name(p.right);
    if (t != skeleton.joint_type(p.right)) {
      map.skipped.push_back(names + ": different joint types");
      continue;
    }
    if (t == JointType::kRevolute || t == JointType::kPrismatic) {
      const double agreement = dot(reflect(skeleton.axis(p.left)), skeleton.axis(p.right));
      if (std::abs(agreement) < kAxisAgreement) {
        map.skipped.push_back(names + ": axes are not mirror images");
        continue;
      }
      const double s = agreement > 0.0 ? 1.0 : -1.0;
      p.sign = t == JointType::kRevolute ? -s : s;
    } else if (t != JointType::kSpherical) {
      map.skipped.push_back(names + ": only revolute, prismatic and spherical joints mirror");
      continue;
    }
    kept.push_back(p);
  }
  map.pairs = std::move(kept);
  if (map.pairs.empty())
    return make_error("'" + skeleton.name() + "': no left/right joint pair can be mirrored (" +
                      map.skipped.front() + ")");
  return map;
}

void mirror_pose(const Skeleton& skeleton, const MirrorMap& map, MirrorDirection direction,
                 std::vector<double>& q) {
  const Vec3 n = map.normal;
  for (const MirrorMap::Pair& p : map.pairs) {
    const bool to_right = direction == MirrorDirection::kLeftToRight;
    const int from = to_right ? p.left : p.right, to = to_right ? p.right : p.left;
    const int a = skeleton.dof_offset(from), b = skeleton.dof_offset(to);
    if (skeleton.joint_type(from) == JointType::kSpherical) {
      // r_to = -M r_from
      const Vec3 r(q[a], q[a + 1], q[a + 2]);
      const Vec3 m = -(r - 2.0 * dot(n, r) * n);
      for (int c = 0; c < 3; ++c) q[b + c] = m[c];
    } else {
      q[b] = p.sign * q[a];
    }
  }
  clamp_to_limits(skeleton, q);
}

}  // namespace marionette
