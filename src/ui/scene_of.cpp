#include "marionette/ui/scene_of.hpp"

namespace marionette::render {

Scene scene_of(const PosingSession& session) {
  Scene s;
  s.skeleton = &session.skeleton();
  s.pose = &session.pose();
  s.camera = session.camera();
  s.viewport = session.viewport();
  s.pins = session.pins();
  s.show_pins = session.mode() == PoseMode::kInverse;
  s.show_com = session.show_com();
  if (session.balance() != BalanceMode::kOff)
    for (const Point2& p : session.support()) s.support.emplace_back(p.x, p.y, 0.0);
  s.highlight_link = session.hovered_link();
  s.skin = session.skin_visible() ? session.skin() : nullptr;
  s.hot_pin = session.dragged_pin() >= 0 ? session.dragged_pin() : session.hovered_pin();
  s.selected_pin = s.show_pins ? session.selected_pin() : -1;
  s.hot_joint = session.posed_joint() >= 0 ? session.posed_joint() : session.hovered_joint();
  s.selected_joint = session.selected_joint();
  return s;
}

}  // namespace marionette::render
