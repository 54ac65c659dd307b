// A small chain with a pose and pins, lent to the animator (and the parts that use it) as the
// posing session lends its character: for the session's part tests.
#pragma once

#include <vector>

#include "marionette/session/animator.hpp"
#include "test_models.hpp"

namespace marionette::test {

struct KeyedChain {
  Skeleton skeleton;
  Pose pose;
  std::vector<Pin> pins;
  Animator animator;
  StatusLine line;

  explicit KeyedChain(int links = 3)
      : skeleton(make_chain(JointType::kRevolute, links)), pose(skeleton) {
    animator.reset(skeleton);
  }
  AnimatedCharacter character() { return {skeleton, pose, pins}; }
  // Every joint value v, posed.
  void set_q(double v) {
    pose.q.assign(pose.q.size(), v);
    forward_kinematics(skeleton, pose);
  }
};

}  // namespace marionette::test
