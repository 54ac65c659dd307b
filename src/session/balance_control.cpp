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
    line.note(support(character).size() >= 3
                  ? "balance: the centre of mass stays inside the feet's support polygon"
                  : "balance: pin at least three points on the floor to make a support polygon");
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

std::optional<SupportBalance> BalanceControl::support_settings(const Skeleton& skeleton) const {
  if (mode_ != BalanceMode::kSupport) return std::nullopt;
  SupportBalance settings;
  settings.floor_height = floor_height(skeleton);
  return settings;
}

void BalanceControl::hold_com(Character& character) const {
  if (mode_ != BalanceMode::kFixed) return;
  const Vec3 com = center_of_mass(character.skeleton(), character.pose());
  character.constraints().com.x = com.x;
  character.constraints().com.y = com.y;
}

}  // namespace marionette
