#include "marionette/formats/model.hpp"

#include <cmath>

#include "marionette/kinematics/pose.hpp"

namespace marionette {

void sample_animation(const Model& model, double seconds, std::vector<double>& q) {
  q.assign(static_cast<std::size_t>(model.skeleton.dof_count()), 0.0);
  for (const SineTerm& t : model.animation)
    q[t.dof] += t.offset + t.amplitude * std::sin(2.0 * kPi * seconds / t.period + t.phase);
  clamp_to_limits(model.skeleton, q);
}

void sample_model_motion(const Model& model, double seconds, std::vector<double>& q) {
  if (model.clip)
    sample_clip(model.skeleton, *model.clip, seconds, q);
  else
    sample_animation(model, seconds, q);
}

}  // namespace marionette
