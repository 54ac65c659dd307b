// Framing a character: the view bounds of everything it shows while it plays, and the camera the
// posing window starts with (the view layer's frame_bounds over those bounds).
#pragma once

#include "marionette/formats/model.hpp"
#include "marionette/view/camera.hpp"

namespace marionette {

// Bounds of everything the model shows while it plays: its rest pose and its forward-kinematics
// motion (sample_model_motion: its clip, or its sine animation over a few of its longest periods).
// The floor point under the model is included, so the framed view shows where the character stands.
Aabb model_view_bounds(const Model& model);

// The camera the window starts with for a model: default yaw and pitch, framing
// model_view_bounds(model).
OrbitCamera default_camera(const Model& model, const Viewport& viewport);

}  // namespace marionette
