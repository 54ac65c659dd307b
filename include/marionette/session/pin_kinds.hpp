// PinKinds: which of the window's pins are held and which pulled (constraints.hpp), as posing
// changes them.
//
// A pin made by a click is held. The pin being dragged is pulled, so every other (held) pin stays
// where it is while the dragged one goes as far as they let it; on release it stays pulled until
// its point is within kSettled of its target and then becomes held again, so a drag released out
// of reach leaves a pulled pin, which moves no held one. A pin the user made pulled (T) stays
// pulled after its drags. The marker shows the kind (render: held pins are drawn blue, pulled ones
// red).
#pragma once

#include <vector>

#include "marionette/kinematics/constraints.hpp"
#include "marionette/kinematics/pose.hpp"

namespace marionette {

class PinKinds {
 public:
  // A released pin becomes held again once its point is this close to its target, metres.
  static constexpr double kSettled = 1e-3;

  // Pin `index` is being dragged: pulled for the drag.
  void drag_started(std::vector<Pin>& pins, int index);
  // Its drag ended: a held pin settles back to held (see update()).
  void drag_ended(std::vector<Pin>& pins, int index);
  // After the frame's IK steps: a settling pin within kSettled of its target is held again.
  void update(std::vector<Pin>& pins, const Pose& pose);
  // T: pulled <-> held; the pin stops settling. False if there is no such pin.
  bool toggle(std::vector<Pin>& pins, int index);
  // Pin `index` was removed (later indices shift down); every pin was removed.
  void pin_removed(int index);
  void cleared();
  // The pin being dragged, and the one waiting to be held again; -1 for none.
  int dragged() const { return dragged_; }
  int settling() const { return settling_; }

 private:
  int dragged_ = -1;
  bool dragged_was_held_ = false;
  int settling_ = -1;
};

}  // namespace marionette
