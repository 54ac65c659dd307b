// .model animation lines: 'animate DOF sine ...', one sine term of the forward-kinematics demo
// (model.hpp's SineTerm) on a DOF named by its joint (joint.x for a spherical joint's, joint.tx
// ... joint.rz for a free joint's).
#include <string>

#include "model_file_parser.hpp"

namespace marionette::model_format {

// animate DOF sine amplitude A period P [phase PH] [offset O]
bool Parser::parse_animate() {
  if (tok_.size() < 3 || tok_[2] != "sine")
    return fail("expected 'animate DOF sine amplitude A period P [phase PH] [offset O]'");
  const std::string dof_name(tok_[1]);
  // DOF names: a 1-DOF joint's name, or joint.x / .y / .z, joint.tx ... .rz
  int joint = -1, local = 0;
  const auto it = index_.find(dof_name);
  if (it != index_.end()) {
    joint = it->second;
    if (joint_dof_count(joints_[joint].desc.type) != 1)
      return fail("joint " + in_quotes(dof_name) + " has " +
                  std::to_string(joint_dof_count(joints_[joint].desc.type)) + " DOF: name one as " +
                  dof_name + ".x (spherical) or .tx/.rx (free)");
  } else {
    const std::size_t dot_at = dof_name.rfind('.');
    if (dot_at != std::string::npos) {
      const auto jt = index_.find(dof_name.substr(0, dot_at));
      const std::string suffix = dof_name.substr(dot_at + 1);
      if (jt != index_.end()) {
        const JointType t = joints_[jt->second].desc.type;
        const char* const spherical[] = {"x", "y", "z"};
        const char* const free_names[] = {"tx", "ty", "tz", "rx", "ry", "rz"};
        if (t == JointType::kSpherical)
          for (int k = 0; k < 3; ++k)
            if (suffix == spherical[k]) joint = jt->second, local = k;
        if (t == JointType::kFree)
          for (int k = 0; k < 6; ++k)
            if (suffix == free_names[k]) joint = jt->second, local = k;
      }
    }
  }
  if (joint < 0 || joint_dof_count(joints_[joint].desc.type) == 0)
    return fail("animate: " + in_quotes(dof_name) + " is not a DOF of a joint defined above");

  SineTerm term;
  term.dof = local;  // local index, resolved to a global DOF index in finish()
  const bool angle = rotational_dof(joints_[joint].desc, local);
  bool have_amplitude = false, have_period = false;
  std::size_t i = 3;
  while (i < tok_.size()) {
    const std::string_view k = tok_[i++];
    if (i >= tok_.size()) return fail("expected a number after " + in_quotes(k));
    double* target = k == "amplitude" ? &term.amplitude
                     : k == "period"  ? &term.period
                     : k == "phase"   ? &term.phase
                     : k == "offset"  ? &term.offset
                                      : nullptr;
    if (!target)
      return fail("unexpected " + in_quotes(k) +
                  " in animate (expected amplitude, period, phase, offset)");
    const bool is_angle = k == "phase" || (angle && k != "period");
    if (!number_at(i++, *target, is_angle, is_angle ? "an angle" : "a number")) return false;
    if (k == "amplitude") have_amplitude = true;
    if (k == "period") {
      have_period = true;
      if (!(term.period > 0.0))
        return fail("period must be positive, got " + in_quotes(tok_[i - 1]));
    }
  }
  if (!have_amplitude || !have_period) return fail("animate needs 'amplitude A period P'");
  animation_.push_back({joint, line_, term});
  return true;
}

}  // namespace marionette::model_format
