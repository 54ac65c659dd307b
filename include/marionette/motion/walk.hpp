// A walking controller: legged characters walk at a set speed and heading, their feet following
// swing arcs between stance footholds, with the damped least-squares solver doing the posing.
//
// It is a controller driving the solver, not a clip: every update it advances the gait clock,
// sets the pins' targets and runs a few IK steps. The constraints it owns (the solver's are
// replaced by create()), all pulled (one priority level: held feet conflicted with the held COM
// and orientation rows and slid, constraints.hpp):
//   body        the root link's origin follows the body path (speed along the heading, at its rest
//               height) and its orientation stays level, turned to the heading (weight 0.5: the
//               body gives way to the feet and the balance);
//   feet        each leg's foot point: in stance fixed at its foothold (weight stance_weight, so
//               feet do not slide), in swing moving from lift-off to the next foothold along an
//               arc step_height high (smoothstep across, a sine up); flat feet (a foot with a sole)
//               also hold their orientation level;
//   upright     the topmost link that is not on a leg (the humanoid's head) and the trunk links
//               between it and the root keep their rest orientation, turned to the heading
//               (weight upright_weight), so the trunk stays upright and the head level;
//   balance     with `balance` on (bipeds), the centre of mass is kept over the support polygon of
//               the stance feet's soles (balance.hpp's COM rows, weight stance_weight);
//   kept pins   pins the caller hands create() on links no leg or the body carries (hands, head)
//               ride along with the body: their targets keep their place in the heading
//               frame.
// Gait: the legs form two groups that swing half a cycle apart (a tripod gait for six legs, left
// and right for two); `duty` is the share of the cycle a leg is in stance (> 0.5: both groups
// touch down together briefly). Footholds are placed where the foot's rest position relative to
// the body will be at touchdown, half a stride ahead.
#pragma once

#include <vector>

#include "marionette/kinematics/balance.hpp"
#include "marionette/kinematics/dls.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

struct WalkLeg {
  int link = 0;
  Vec3 p_body{0.0};        // the foot point held in stance (a leg tip, or a sole's centre)
  int group = 0;           // 0 or 1
  bool flat = false;       // the foot has a sole: hold it level
  std::vector<Vec3> sole;  // body-frame corners of the sole (the support polygon), may be empty
};

// The legs of a character: its leaf links whose rest-pose tips are within a tenth of its size of
// the floor, sorted around the body and given alternating groups (so six legs make two tripods,
// two legs alternate). A leg whose lowest shape is a box gets a flat sole.
std::vector<WalkLeg> find_legs(const Skeleton& skeleton);

struct WalkSettings {
  double speed = 0.0;           // metres per second along the heading; 0 = 0.3 x size per second
  double cycle = 0.0;           // seconds per gait cycle; 0 = sqrt(size) seconds
  double step_height = 0.0;     // metres; 0 = 0.05 x size
  double turn_rate = 0.0;       // radians per second, positive turns left (counter-clockwise)
  double duty = 0.6;            // share of the cycle each leg is in stance
  int ik_steps = 6;             // solver steps per update
  double upright_weight = 1.0;  // the head's level orientation pin
  double stance_weight = 60.0;  // a stance foot's pin (and the COM rows)
  bool balance = true;          // keep the COM over the stance feet (used when there are soles)
};

class WalkController {
 public:
  // Needs a free root joint (the body must be able to travel) and at least two legs; the pose
  // should be standing (the rest pose). Replaces the solver's constraints and takes the cube
  // roots of its joint weights (the caller restores them after the walk); of `keep`, the pins on
  // links that neither a leg nor the root is (hands, head) stay, riding along with the body.
  static Result<WalkController> create(const Skeleton& skeleton, DlsSolver& solver, Pose& pose,
                                       WalkSettings settings = {},
                                       const std::vector<Pin>& keep = {});

  // Advances the gait by dt seconds, sets every target and runs settings().ik_steps IK steps.
  void update(double dt);

  WalkSettings& settings() { return settings_; }
  const std::vector<WalkLeg>& legs() const { return legs_; }
  // whether leg i is in stance now
  bool in_stance(int leg) const;
  // distance the body path has covered, metres
  double distance() const { return distance_; }
  // the worst stance-foot pin error after any update so far, metres
  double max_stance_error() const { return max_stance_error_; }
  // the support polygon of the stance feet now (empty without soles)
  const std::vector<Point2>& support() const { return support_; }
  // how many of create()'s `keep` pins ride along (they follow the walker's own pins)
  int kept_pins() const { return static_cast<int>(kept_.size()); }
  // the link kept level as the head, or -1
  int head() const { return head_; }

 private:
  WalkController(const Skeleton& skeleton, DlsSolver& solver, Pose& pose, WalkSettings settings,
                 std::vector<WalkLeg> legs, const std::vector<Pin>& keep);
  Vec3 forward() const;  // the heading's direction on the floor
  Mat3 heading_rotation() const;
  Vec3 foothold(int leg, double time_ahead) const;  // where leg lands if it touches down then

  const Skeleton& skeleton_;
  DlsSolver& solver_;
  Pose& pose_;
  WalkSettings settings_;
  std::vector<WalkLeg> legs_;
  std::vector<Vec3> home_;      // foot offsets from the body at rest, heading frame
  std::vector<Vec3> lift_off_;  // where each swinging foot left the floor
  std::vector<char> stance_;    // per leg, the phase at the last update
  std::vector<Point2> support_;
  std::vector<Vec3> kept_;    // kept pins' targets from the root's origin, in the heading frame
  int head_ = -1;             // the head link, or -1
  std::vector<int> upright_;  // the orientation pins of the head and the trunk under it
  std::vector<Mat3> upright_rest_;  // their links' rest orientations
  SupportBalance balance_;          // the COM rows' state
  Vec3 body_{0.0};                  // body path position (floor point under the root)
  double body_height_ = 0.0;        // the root's rest height
  double heading_ = 0.0;            // radians; 0 = the rest facing (-y)
  double phase_ = 0.0;              // gait clock in cycles, [0, 1)
  double time_ = 0.0;               // seconds since create()
  double distance_ = 0.0;
  double max_stance_error_ = 0.0;
  int body_pin_ = 0;  // index of the body pin in the constraints
};

}  // namespace marionette
