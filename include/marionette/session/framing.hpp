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
// model_view_bounds(model) in the whole viewport, or in `region` of it (the lens shifted so the
// character's centre is the region's).
OrbitCamera default_camera(const Model& model, const Viewport& viewport);
OrbitCamera default_camera(const Model& model, const Viewport& viewport, const PixelRect& region);

// The part of the viewport a panel at `panel` (empty: none) leaves free for the character: the
// full-height strip right of it in a landscape viewport, the full-width strip below it in a
// portrait one; the whole viewport without a panel, or when the strip would be narrower than
// kMinFreeFraction of the viewport. It depends on the panel's width only (landscape) or height
// only (portrait), so a panel that grows the other way does not move the character.
inline constexpr double kMinFreeFraction = 0.3;
PixelRect free_area(const Viewport& viewport, const PixelRect& panel);

}  // namespace marionette
