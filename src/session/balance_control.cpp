// The posing session's balance modes on the character's COM constraint.
#include "marionette/session/balance_control.hpp"

namespace marionette {

void BalanceControl::set(BalanceMode mode, Character& character, StatusLine& line) {
  mode_ = mode;
  ComConstraint& com = character.constraints().com;
  com = ComConstraint{};
  if (mode != BalanceMode::kOff) last_mode_ = mode;
  if (mode == BalanceMode::kFixed) {
    const Vec3 c = center_of_mass(character.skeleton(), character.pose());
    com = {true, c.x, c.y, kBalanceWeight, true};  // held rows: before every pulled pin
    line.note("balance: the centre of mass stays over (" + format_metres(c.x) + ", " +
              format_metres(c.y) + ")");
  } else if (mode == BalanceMode::kSupport) {
    const std::vector<Point2> hull = support(character);
    support_ = SupportBalance{};
    support_.floor_height = floor_height(character.skeleton());
    support_.release_on_pull = true;
    const Vec3 c = center_of_mass(character.skeleton(), character.pose());
    support_.centre = hull.size() >= 3 && depth_in_polygon(hull, {c.x, c.y}) < 0.0;
    line.note(hull.size() < 3
                  ? "balance: pin at least three points on the floor to make a support polygon"
              : support_.centre
                  ? "balance: the centre of mass goes to the middle of the feet, then stays "
                    "inside their support polygon"
                  : "balance: the centre of mass stays inside the feet's support polygon");
  } else {
    line.note("balance off");
  }
  character.refresh_residual();
}

double BalanceControl::floor_height(const Skeleton& skeleton) {
  return kFloorShare * skeleton.characteristic_length();
}

std::vector<Point2> BalanceControl::support(const Character& character) const {
  return support_polygon(character.constraints(), floor_height(character.skeleton()));
}

SupportBalance* BalanceControl::support_settings(const Skeleton& skeleton) {
  if (mode_ != BalanceMode::kSupport) return nullptr;
  support_.floor_height = floor_height(skeleton);
  return &support_;
}

void BalanceControl::hold_com(Character& character) const {
  if (mode_ != BalanceMode::kFixed) return;
  const Vec3 com = center_of_mass(character.skeleton(), character.pose());
  character.constraints().com.x = com.x;
  character.constraints().com.y = com.y;
}

}  // namespace marionette
