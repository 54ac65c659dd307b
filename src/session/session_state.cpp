// The posing session's state as JSON: the character, its pins, the view, the settings and the
// animator's state, read through the session's public API.
#include "marionette/session/session_state.hpp"

#include <filesystem>

#include "marionette/session/posing_session.hpp"

namespace marionette {
namespace {

void write_vec(JsonWriter& json, const Vec3& v) {
  const double xyz[3] = {v.x, v.y, v.z};
  json.numbers(xyz);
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
    json.key("body_point");
    write_vec(json, pin.p_body);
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
  json.key("fov_y").value(c.fov_y).end_object();
  json.key("viewport").begin_array();
  json.value(session.viewport().width).value(session.viewport().height).end_array();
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
}

}  // namespace marionette
