// BalanceControl: the posing session's balance (B), on the character's COM constraint.
//
// It owns the balance mode, the last one used and the support balance's state. kSupport (B's
// first choice) keeps the centre of mass inside the support polygon of the pins on the floor as
// the character is solved, taking it to the polygon's centre first when it starts outside
// (balance.hpp); kFixed holds its floor projection where it was when switched on (the
// assignment's simple balance); kOff frees it. The COM rows are held constraints either way.
#pragma once

#include <optional>
#include <vector>

#include "marionette/kinematics/balance.hpp"
#include "marionette/session/character.hpp"
#include "marionette/session/modes.hpp"
#include "marionette/session/status_line.hpp"

namespace marionette {

class BalanceControl {
 public:
  // Pins whose targets are this close to the floor, as a share of the character's size, are feet
  // on the floor for the support polygon.
  static constexpr double kFloorShare = 0.1;

  BalanceMode mode() const { return mode_; }
  // Sets the mode on the character's COM constraint (kFixed: over the COM as it is now) and
  // refreshes its residual; the line says what it does.
  void set(BalanceMode mode, Character& character, StatusLine& line);
  // What B switches to: off <-> the last mode used (kSupport at first).
  BalanceMode toggled() const {
    return mode_ == BalanceMode::kOff ? last_mode_ : BalanceMode::kOff;
  }
  // Off, without touching the constraints (a new character's or the walker's replaced them).
  void turn_off() { mode_ = BalanceMode::kOff; }

  // The support polygon (floor xy, counter-clockwise) of the pins on the floor: targets within
  // floor_height() of z = 0. Fewer than 3 points: no polygon.
  std::vector<Point2> support(const Character& character) const;
  static double floor_height(const Skeleton& skeleton);
  // In kSupport, the support balance each IK step keeps the COM inside the polygon with (and its
  // state); else nullptr.
  SupportBalance* support_settings(const Skeleton& skeleton);
  // The pose was set from elsewhere (playback, the timeline): in kFixed the COM's target moves
  // to where the COM now is.
  void hold_com(Character& character) const;

 private:
  BalanceMode mode_ = BalanceMode::kOff;
  BalanceMode last_mode_ = BalanceMode::kSupport;
  SupportBalance support_;
};

}  // namespace marionette
