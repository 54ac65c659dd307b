// The posing session's state as JSON: the character, its pins, the view, the settings and the
// animator's state, read through the session's public API.
#include "marionette/session/session_state.hpp"

#include <filesystem>

#include "marionette/formats/link_frames.hpp"
#include "marionette/session/posing_session.hpp"

namespace marionette {
namespace {

void write_vec(JsonWriter& json, const Vec3& v) {
  const double xyz[3] = {v.x, v.y, v.z};
  json.numbers(xyz);
}

// A rectangle of window pixels, origin top left.
void write_rect(JsonWriter& json, const PixelRect& r) {
  json.key("x").value(r.x).key("y").value(r.y);
  json.key("width").value(r.width).key("height").value(r.height);
}

}  // namespace

void write_session_state(JsonWriter& json, const PosingSession& session) {
  const Model& model = session.model();
  json.key("mode").value(pose_mode_name(session.mode()));
  json.key("model").value(std::filesystem::path(model.source).stem().string());
  json.key("model_name").value(model.skeleton.name());
  json.key("model_file").value(model.source);
  json.key("q").numbers(session.pose().q);
  json.key("pins").begin_array();
  for (int i = 0; i < static_cast<int>(session.pins().size()); ++i) {
    const Pin& pin = session.pins()[i];
    json.begin_object().key("link").value(model.skeleton.link(pin.link).name);
    // in the link's own frame (a URDF link frame), as --pin takes it
    json.key("body_point");
    write_vec(json, frame_point_from_body(model, pin.link, pin.p_body));
    json.key("target");
    write_vec(json, pin.target);
    json.key("reached");
    write_vec(json, session.reached(i));
    json.key("held").value(pin.held);
    json.key("miss").value(pin_miss_text(session.pin_miss(i)));
    json.end_object();
  }
  json.end_array();
  const OrbitCamera& c = session.camera();
  json.key("camera").begin_object();
  json.key("yaw").value(c.yaw).key("pitch").value(c.pitch).key("distance").value(c.distance);
  json.key("target");
  write_vec(json, c.target);
  json.key("fov_y").value(c.fov_y);
  const double shift[2] = {c.shift.x, c.shift.y};
  json.key("shift").numbers(shift);
  json.key("framed").value(session.camera_framed()).end_object();
  json.key("viewport").begin_array();
  json.value(session.viewport().width).value(session.viewport().height).end_array();
  // the panel as last drawn, the part of the window it leaves free, the character's projection
  json.key("panel").begin_object();
  write_rect(json, session.panel());
  json.key("visible").value(session.ui_visible() && !session.panel().empty()).end_object();
  json.key("free_area").begin_object();
  write_rect(json, session.free_area());
  json.end_object();
  json.key("screen_box").begin_object();
  write_rect(json, session.screen_box());
  json.end_object();
  json.key("ui_visible").value(session.ui_visible());
  json.key("help_visible").value(session.help_visible());
  // the selection
  const int joint = session.selected_joint();
  json.key("selected_joint").value(joint >= 0 ? session.skeleton().joint_name(joint) : "");
  json.key("selected_pin").value(session.selected_pin());
  json.key("can_mirror").value(session.can_mirror());
  json.key("damping").value(session.damping());
  json.key("ik_steps_per_frame").value(session.ik_steps_per_frame());
  json.key("animation_time").value(session.animation_time());
  json.key("residual").value(session.residual());
  json.key("skin").value(session.skin_visible());
  // the animator's state
  const Clip& clip = session.clip();
  json.key("clip").begin_object();
  json.key("path").value(session.clip_path().string());
  json.key("modified").value(session.clip_modified());
  json.key("keys").begin_array();
  for (const ClipKey& key : clip.keys) {
    json.begin_object().key("time").value(key.time);
    json.key("q").numbers(key.q);
    json.end_object();
  }
  json.end_array().end_object();
  json.key("playhead").value(session.playhead());
  json.key("playing").value(session.playing());
  json.key("selected_key").value(session.selected_key());
  json.key("key_step").value(session.key_step());
  json.key("undo_depth").value(session.undo_depth());
  json.key("redo_depth").value(session.redo_depth());
  json.key("balance").value(balance_mode_name(session.balance()));
  json.key("walking").value(session.walking());
  json.key("solver").value(session.solver_name());
  json.key("rest_pull").value(session.rest_pull());
  json.key("standing").value(session.standing());
  json.key("recording").value(session.recording());
  json.key("recorded_frames").value(session.recorded_frames());
  json.key("status").value(session.status());
  json.key("info").value(session.info());
  json.key("message_age").value(session.message_age());
  json.key("message_opacity").value(session.message_opacity());
}

}  // namespace marionette
