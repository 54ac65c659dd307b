// The posing session's walking: the walking controller started, stepped, steered and stopped.
#include "marionette/session/walk_control.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "marionette/motion/walk.hpp"

namespace marionette {

// The walking controller, the pose it drives and the user's pins from before it.
struct WalkControl::WalkRun {
  Pose pose;
  std::optional<WalkController> controller;
  std::vector<Pin> user_pins;
  std::vector<double> user_weights;  // the solver's joint weights before the walk
};

WalkControl::WalkControl() = default;
WalkControl::~WalkControl() = default;
WalkControl::WalkControl(WalkControl&&) noexcept = default;
WalkControl& WalkControl::operator=(WalkControl&&) noexcept = default;

Result<Constraints> WalkControl::start(Character& character) {
  auto run = std::make_unique<WalkRun>();
  run->pose = Pose(character.skeleton());
  // the controller replaces the constraints: keep the user's until it is made
  const Constraints before = character.constraints();
  run->user_weights = character.joint_weights();
  // the user's held pins ride along (the controller keeps those it does not drive)
  std::vector<Pin> held;
  for (const Pin& pin : before.pins)
    if (pin.held) held.push_back(pin);
  Result<WalkController> made = WalkController::create(character.skeleton(), character.solver(),
                                                       run->pose, WalkSettings{}, held);
  if (!made) {
    character.constraints() = before;
    return make_error(made.error());
  }
  run->controller.emplace(std::move(made).value());
  run->user_pins = before.pins;
  run_ = std::move(run);
  return before;
}

double WalkControl::stop(Character& character) {
  const double covered = distance();
  std::vector<Pin> pins = run_ ? std::move(run_->user_pins) : std::vector<Pin>{};
  if (run_) character.solver().set_weights(run_->user_weights);  // the walker capped them
  run_.reset();
  // the user's pins back, holding the pose the walk ended in
  character.constraints() = Constraints{};
  for (Pin& pin : pins) pin.target = point_world(character.pose(), pin.link, pin.p_body);
  character.constraints().pins = std::move(pins);
  return covered;
}

void WalkControl::drop() {
  run_.reset();
}

const Pose& WalkControl::walk_pose() const {
  return run_->pose;
}

Vec3 WalkControl::update(double dt, Character& character) {
  const Vec3 before = run_->pose.world_from_body[0].translation;
  run_->controller->update(dt);
  character.pose() = run_->pose;
  const Vec3 moved = run_->pose.world_from_body[0].translation - before;
  character.refresh_residual();
  return Vec3(moved.x, moved.y, 0.0);
}

void WalkControl::steer(int steps) {
  if (!run_) return;
  double& rate = run_->controller->settings().turn_rate;
  rate = std::clamp(rate + kTurnStep * steps, -kMaxTurnRate, kMaxTurnRate);
}

void WalkControl::change_speed(int steps, double size) {
  if (!run_) return;
  double& speed = run_->controller->settings().speed;
  speed = std::clamp(speed * std::pow(kSpeedFactor, steps), kMinSpeedShare * size,
                     kMaxSpeedShare * size);
}

double WalkControl::speed() const {
  return run_ ? run_->controller->settings().speed : 0.0;
}

double WalkControl::turn_rate() const {
  return run_ ? run_->controller->settings().turn_rate : 0.0;
}

double WalkControl::distance() const {
  return run_ ? run_->controller->distance() : 0.0;
}

}  // namespace marionette
