// The posing session's state as JSON: the window's --state-out file, and what tests read.
#pragma once

#include "marionette/formats/json_writer.hpp"

namespace marionette {

class PosingSession;

// Writes the session as fields of an open JSON object: mode, model (file stem), model_name,
// model_file, q, pins (link, body_point, target, reached), camera (yaw, pitch, distance, target,
// fov_y), viewport [w, h], damping, ik_steps_per_frame, animation_time, residual; the animator's
// state: clip (path, modified, keys [{time, q}]), playhead, playing, selected_key, key_step,
// undo_depth, redo_depth, balance, walking, solver, rest_pull, recording, status, info; skin.
void write_session_state(JsonWriter& json, const PosingSession& session);

}  // namespace marionette
