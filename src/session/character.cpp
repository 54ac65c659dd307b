// The posed character: its model, pose, solvers, mode, clock and skin, and its frame update.
#include "marionette/session/character.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "marionette/kinematics/solvers.hpp"
#include "marionette/motion/clip.hpp"
#include "marionette/motion/skin.hpp"
#include "marionette/view/skin_picking.hpp"

namespace marionette {

Character::Character() = default;
Character::~Character() = default;
Character::Character(Character&&) noexcept = default;
Character& Character::operator=(Character&&) noexcept = default;

void Character::set_model(Model model) {
  other_solver_.reset();
  // the old solver refers to the old skeleton: replace it first
  solver_.reset();
  model_ = std::make_unique<Model>(std::move(model));
  solver_ = std::make_unique<DlsSolver>(model_->skeleton);
  solver_->settings().damping = std::clamp(model_->damping, kMinDamping, kMaxDamping);
  // the rest pull by default for a free-root character (it keeps the body grounded while a limb
  // is posed); off for a fixed base, whose redundant DOF would otherwise drift from a pose the
  // timeline set (the panel's checkbox turns it on)
  rest_pull_on_ =
      model_->skeleton.joint_count() > 0 && model_->skeleton.joint_type(0) == JointType::kFree;
  solver_->settings().rest_pull = rest_pull_on_ ? kRestPull : 0.0;
  pose_ = Pose(model_->skeleton);
  animation_time_ = 0.0;
  residual_ = 0.0;
  // a model's own mesh is shown; for the others, the skin as last chosen (S) for one of them
  skin_ = model_->mesh;
  skin_visible_ = model_->mesh ? true : skin_chosen_;
  skinned_.valid = false;
}

void Character::set_mode(PoseMode mode) {
  mode_ = mode;
  // inverse mode keeps the pose the animation reached; forward mode resumes the animation
  if (mode_ == PoseMode::kForward) pose_for_mode();
}

void Character::reset_pose() {
  animation_time_ = 0.0;
  pose_ = Pose(model_->skeleton);
  pose_for_mode();
  refresh_residual();
}

Result<void> Character::set_q(std::vector<double> q) {
  if (q.size() != static_cast<std::size_t>(model_->skeleton.dof_count()))
    return make_error("expected " + std::to_string(model_->skeleton.dof_count()) +
                      " joint values, got " + std::to_string(q.size()));
  for (double v : q)
    if (!std::isfinite(v)) return make_error("joint values must be finite");
  clamp_to_limits(model_->skeleton, q);
  pose_.q = std::move(q);
  forward_kinematics(model_->skeleton, pose_);
  refresh_residual();
  return {};
}

void Character::set_animation_time(double seconds) {
  animation_time_ = seconds;
  if (mode_ == PoseMode::kForward) pose_for_mode();
}

void Character::update(double dt, SupportBalance* support) {
  if (mode_ == PoseMode::kForward) {
    animation_time_ += dt;
    pose_for_mode();
    return;
  }
  if (solver_->constraints().rows() == 0) return;
  for (int i = 0; i < ik_steps_; ++i) step_solver(support);
}

void Character::step_solver(SupportBalance* support) {
  Constraints& c = solver_->constraints();
  if (support) {
    // the pulled pins' pull on the held COM rows (the last two rows) tells when to let them go
    const std::span<const double> pull = solver_->held_pull();
    const bool known = c.com.enabled && c.com.held && pull.size() == std::size_t(c.rows());
    update_support_balance(model_->skeleton, pose_, c, *support,
                           known ? &pull[pull.size() - 2] : nullptr);
  }
  if (!other_solver_) {
    residual_ = solver_->step(pose_);
    return;
  }
  // the other solver works on the same pins, weights and damping
  other_solver_->constraints() = c;
  other_solver_->set_weights(solver_->weights());
  other_solver_->settings().damping = damping();
  residual_ = other_solver_->step(pose_);
}

void Character::pose_for_mode() {
  if (mode_ == PoseMode::kForward) {
    sample_model_motion(*model_, animation_time_, pose_.q);
    forward_kinematics(model_->skeleton, pose_);
  }
}

void Character::refresh_residual() {
  residual_ = solver_->constraints().rows() == 0 ? 0.0 : solver_->residual(pose_);
}

// --- the solvers and their settings

void Character::set_damping(double delta) {
  if (!std::isfinite(delta)) return;
  solver_->settings().damping = std::clamp(delta, kMinDamping, kMaxDamping);
}

void Character::set_ik_steps_per_frame(int steps) {
  ik_steps_ = std::clamp(steps, kMinIkSteps, kMaxIkSteps);
}

Result<void> Character::set_solver(std::string_view name) {
  if (name == "dls") {
    other_solver_.reset();
    solver_name_ = "dls";
    return {};
  }
  Result<std::unique_ptr<Solver>> made = make_solver(name, model_->skeleton);
  if (!made) return make_error(made.error());
  other_solver_ = std::move(made).value();
  solver_name_ = std::string(name);
  return {};
}

Result<void> Character::reapply_solver() {
  if (solver_name_ == "dls") return {};
  const std::string wanted = solver_name_;
  other_solver_.reset();
  solver_name_ = "dls";
  return set_solver(wanted);
}

std::string Character::solver_limitations(bool walking) const {
  std::string notes;
  auto add = [&](const std::string& s) {
    if (!s.empty()) notes += (notes.empty() ? "" : "; ") + s;
  };
  if (walking) add("walking always uses dls");
  if (other_solver_) {
    // what the method cannot do with the current constraints (solvers.hpp's table)
    other_solver_->constraints() = solver_->constraints();
    add(other_solver_->unsupported());
    if (rest_pull()) add("rest pull is dls only");
    if (solver_name_ == "fabrik") add("fabrik ignores joint weights");
  }
  return notes;
}

void Character::set_joint_weight(int dof, double weight) {
  if (dof < 0 || dof >= model_->skeleton.dof_count() || !std::isfinite(weight)) return;
  std::vector<double> w = solver_->weights();
  w[static_cast<std::size_t>(dof)] = std::clamp(weight, kMinJointWeight, kMaxJointWeight);
  solver_->set_weights(std::move(w));
}

void Character::set_rest_pull(bool on) {
  rest_pull_on_ = on;
  solver_->settings().rest_pull = on ? kRestPull : 0.0;
}

// --- the skin

Result<void> Character::set_skin_visible(bool visible) {
  if (visible && !skin_) {
    Result<SkinMesh> made = make_skin(model_->skeleton);
    if (!made) {
      skin_visible_ = false;
      return make_error(made.error());
    }
    skin_ = std::make_shared<const SkinMesh>(std::move(made).value());
    skinned_.valid = false;
  }
  skin_visible_ = visible;
  if (!model_->mesh) skin_chosen_ = visible;
  return {};
}

PickHit Character::pick(const OrbitCamera& camera, const Viewport& viewport,
                        const Vec2& pixel) const {
  if (!skin_visible_ || !skin_) return pick_pixel(model_->skeleton, pose_, camera, viewport, pixel);
  // the bones and the chunks' boxes, again only when the pose changed
  if (!skinned_.valid || skinned_.q != pose_.q) {
    if (skinned_.index.serial != skin_->serial) skinned_.index = make_skin_pick_index(*skin_);
    skin_bone_transforms(model_->skeleton, pose_, skinned_.bones);
    skin_chunk_bounds(skinned_.index, skinned_.bones, skinned_.chunk_bounds);
    skinned_.vertices.reset(skin_->vertex_count());
    skinned_.q = pose_.q;
    skinned_.valid = true;
  }
  return pick_skin(*skin_, model_->skeleton, skinned_.bones, skinned_.chunk_bounds,
                   skinned_.vertices, pose_, pixel_ray(camera, viewport, pixel));
}

std::string model_stem(const Model& model) {
  std::string stem = std::filesystem::path(model.source).stem().string();
  if (stem.empty()) stem = model.skeleton.name();
  for (char& c : stem)
    if (c == '/' || c == '\\' || c == ' ') c = '_';
  return stem.empty() ? "model" : stem;
}

}  // namespace marionette
