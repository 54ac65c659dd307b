#include "marionette/kinematics/end_effectors.hpp"

namespace marionette {

std::vector<EndEffector> end_effectors(const Skeleton& skeleton) {
  std::vector<EndEffector> out;
  for (int i = 0; i < skeleton.link_count(); ++i) {
    if (!skeleton.children(i).empty()) continue;
    // carried by a moving joint: this one or an ancestor
    bool moves = false;
    for (int j = i; j >= 0 && !moves; j = skeleton.parent(j))
      moves = skeleton.joint_type(j) != JointType::kFixed;
    if (!moves) continue;
    // the farthest shape placement point from the origin
    EndEffector e{i, Vec3(0.0)};
    double best = 0.0;
    auto consider = [&](const Vec3& p) {
      const double d = norm(p);
      if (d > best) best = d, e.p_body = p;
    };
    for (const Shape& s : skeleton.link(i).shapes) {
      if (s.type == ShapeType::kCapsule || s.type == ShapeType::kCylinder) {
        consider(s.from);
        consider(s.to);
      } else {
        consider(s.center);
      }
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace marionette
