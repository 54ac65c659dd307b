// WalkControl: the posing session's walking (G, arrow keys).
//
// It owns the walking controller (walk.hpp) and the pose it drives, both on the heap so they stay
// put when the session moves (the controller keeps references to them and to the character's
// DLS solver). While it walks, the controller's pins (and the user's held pins on the hands and
// head, which ride along) are the character's constraints and each update() steps the solver and
// hands the character the pose. Stopping gives the user's pins back, holding the pose the walk
// ended in.
#pragma once

#include <memory>

#include "marionette/kinematics/constraints.hpp"
#include "marionette/numerics/result.hpp"
#include "marionette/session/character.hpp"

namespace marionette {

class WalkControl {
 public:
  static constexpr double kTurnStep = 0.25;     // rad/s added per arrow key press
  static constexpr double kMaxTurnRate = 1.0;   // rad/s
  static constexpr double kSpeedFactor = 1.25;  // per Up/Down press
  // The speed's range, as multiples of the character's size per second (a tenth to three times
  // the controller's default of 0.3).
  static constexpr double kMinSpeedShare = 0.03;  // x characteristic length per second
  static constexpr double kMaxSpeedShare = 0.9;   // x characteristic length per second

  WalkControl();
  ~WalkControl();
  WalkControl(WalkControl&&) noexcept;
  WalkControl& operator=(WalkControl&&) noexcept;

  bool walking() const { return run_ != nullptr; }
  // Starts the controller from the rest pose: its pins replace the character's constraints,
  // which it returns (the user's, for undo); the user's held pins it does not drive (hands, head)
  // ride along. On failure (a character it cannot walk) the constraints stay and the error says
  // why. The character's pose is walk_pose() from here on.
  Result<Constraints> start(Character& character);
  // Stops: the controller and its constraints removed, the user's pins back (with their kinds,
  // their targets where their points now are), the pose kept; returns the metres covered.
  double stop(Character& character);
  // Forgets the controller without touching the character (the character is being replaced).
  void drop();
  // The pose the controller drives (walking only).
  const Pose& walk_pose() const;
  // One frame of dt seconds: the controller sets its pins and steps the solver, the character
  // takes the pose (and its residual). Returns how far the body moved on the floor (z = 0).
  Vec3 update(double dt, Character& character);

  // Left/Right: turn rate +-kTurnStep (positive: left); Up/Down: speed x/÷ kSpeedFactor, within
  // the range for a character of `size`. Only while walking.
  void steer(int steps);
  void change_speed(int steps, double size);
  double speed() const;      // m/s, 0 when not walking
  double turn_rate() const;  // rad/s
  double distance() const;   // metres covered since start()

 private:
  struct WalkRun;
  std::unique_ptr<WalkRun> run_;
};

}  // namespace marionette
