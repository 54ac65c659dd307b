#include "marionette/model.hpp"

#include <cmath>

#include "marionette/pose.hpp"

namespace marionette {

void sample_animation(const Model& model, double seconds, std::vector<double>& q) {
  q.assign(static_cast<std::size_t>(model.skeleton.dof_count()), 0.0);
  for (const SineTerm& t : model.animation)
    q[t.dof] += t.offset + t.amplitude * std::sin(2.0 * kPi * seconds / t.period + t.phase);
  clamp_to_limits(model.skeleton, q);
}

}  // namespace marionette
