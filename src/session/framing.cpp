#include "marionette/session/framing.hpp"

#include <algorithm>

namespace marionette {
namespace {

// Samples of the motion taken for the view bounds, and how many of a sine animation's longest
// periods they cover (several, so sums of terms with different periods show most of their range).
constexpr int kAnimationSamples = 128;
constexpr double kAnimationPeriodsSampled = 4.0;
// A model whose lowest point is within this fraction of its height above the floor "stands" on
// it, and the framing includes the floor under it.
constexpr double kStandingFraction = 0.25;

}  // namespace

Aabb model_view_bounds(const Model& model) {
  const Skeleton& s = model.skeleton;
  Pose pose(s);
  // the link shapes, and the model's own mesh where it has one (posed by its bone transforms)
  std::vector<Rigid> bones;
  const auto bounds_at = [&](const Pose& p) {
    Aabb b = posed_bounds(s, p);
    if (model.mesh) {
      skin_bone_transforms(s, p, bones);
      b.add(posed_skin_bounds(*model.mesh, bones));
    }
    return b;
  };
  Aabb box = bounds_at(pose);
  // the span of time the motion covers: a clip's keys, or a few of the longest sine periods
  double start = 0.0, span = 0.0;
  if (model.clip) {
    start = model.clip->start_time();
    span = model.clip->duration();
  } else {
    for (const SineTerm& t : model.animation)
      span = std::max(span, kAnimationPeriodsSampled * t.period);
  }
  if (span > 0.0) {
    for (int k = 0; k <= kAnimationSamples; ++k) {
      sample_model_motion(model, start + span * k / kAnimationSamples, pose.q);
      forward_kinematics(s, pose);
      box.add(bounds_at(pose));
    }
  }
  if (box.empty()) return box;
  // include the floor under a character that stands on (or near) it
  const double height = box.hi.z - box.lo.z;
  if (box.lo.z > 0.0 && box.lo.z <= kStandingFraction * height) box.lo.z = 0.0;
  return box;
}

OrbitCamera default_camera(const Model& model, const Viewport& viewport) {
  return default_camera(model, viewport, whole_viewport(viewport));
}

OrbitCamera default_camera(const Model& model, const Viewport& viewport, const PixelRect& region) {
  OrbitCamera camera;
  frame_bounds_in(camera, viewport, region.empty() ? whole_viewport(viewport) : region,
                  model_view_bounds(model));
  return camera;
}

PixelRect free_area(const Viewport& viewport, const PixelRect& panel) {
  const PixelRect whole = whole_viewport(viewport);
  if (panel.empty()) return whole;
  PixelRect free = whole;
  if (viewport.width >= viewport.height) {
    free.x = std::clamp(panel.x + panel.width, 0.0, whole.width);
    free.width = whole.width - free.x;
    if (free.width < kMinFreeFraction * whole.width) return whole;
  } else {
    free.y = std::clamp(panel.y + panel.height, 0.0, whole.height);
    free.height = whole.height - free.y;
    if (free.height < kMinFreeFraction * whole.height) return whole;
  }
  return free;
}

}  // namespace marionette
