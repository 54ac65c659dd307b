// Grounding: standing characters and the held pins that plant their feet (grounding.hpp).
#include "marionette/session/grounding.hpp"

#include <algorithm>
#include <array>

#include "marionette/motion/walk.hpp"

namespace marionette {
namespace {

// The middles of a rectangular sole's two short edges (heel and toe), from its four corners.
std::array<Vec3, 2> heel_and_toe(const std::vector<Vec3>& sole) {
  // the two shortest of the six corner pairs that share no corner are the short edges
  std::array<std::pair<int, int>, 6> pairs = {{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};
  const auto length = [&](const std::pair<int, int>& p) {
    return norm(sole[p.first] - sole[p.second]);
  };
  std::sort(pairs.begin(), pairs.end(),
            [&](const auto& a, const auto& b) { return length(a) < length(b); });
  const std::pair<int, int> first = pairs[0];
  for (const auto& p : pairs) {
    if (p.first == first.first || p.first == first.second || p.second == first.first ||
        p.second == first.second)
      continue;
    return {0.5 * (sole[first.first] + sole[first.second]), 0.5 * (sole[p.first] + sole[p.second])};
  }
  return {sole[0], sole[1]};  // not reached for four distinct corners
}

}  // namespace

bool is_standing(const Skeleton& skeleton) {
  return skeleton.joint_count() > 0 && skeleton.joint_type(0) == JointType::kFree &&
         find_legs(skeleton).size() >= 2;
}

std::vector<Pin> foot_pins(const Skeleton& skeleton, const Pose& pose) {
  std::vector<Pin> pins;
  if (!is_standing(skeleton)) return pins;
  // a leg's foot rests on the floor (find_legs); one the pose has lifted goes down onto it
  const auto plant = [&](int link, const Vec3& p_body) {
    Vec3 at = point_world(pose, link, p_body);
    at.z = 0.0;
    pins.push_back({link, p_body, at, 1.0, true});
  };
  for (const WalkLeg& leg : find_legs(skeleton)) {
    if (leg.flat && leg.sole.size() == 4) {
      for (const Vec3& p : heel_and_toe(leg.sole)) plant(leg.link, p);
    } else {
      plant(leg.link, leg.p_body);
    }
  }
  return pins;
}

bool on_a_foot(const Skeleton& skeleton, const Pin& pin) {
  if (!is_standing(skeleton)) return false;
  for (const WalkLeg& leg : find_legs(skeleton))
    if (leg.link == pin.link) return true;
  return false;
}

}  // namespace marionette
