// Character: the posed character and its update, the part of the posing session the others share.
//
// It owns the model (on the heap: the solvers refer to its skeleton), the pose, the DLS solver
// (whose constraints hold the pins, pins.hpp) and the other solver when one is chosen, the mode,
// the forward-kinematics clock, the IK settings, the residual and the skin. update() is one frame
// of forward kinematics (the model's motion) or of IK steps toward the constraints.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/formats/model.hpp"
#include "marionette/kinematics/balance.hpp"
#include "marionette/kinematics/dls.hpp"
#include "marionette/numerics/aabb.hpp"
#include "marionette/numerics/result.hpp"
#include "marionette/session/modes.hpp"
#include "marionette/view/camera.hpp"
#include "marionette/view/picking.hpp"
#include "marionette/view/skin_picking.hpp"

namespace marionette {

class Solver;
struct SkinMesh;

class Character {
 public:
  // IK steps per frame: the default and the range the window's slider allows.
  static constexpr int kDefaultIkSteps = 5;
  static constexpr int kMinIkSteps = 1;
  static constexpr int kMaxIkSteps = 50;
  // Range of the damping delta the window's slider allows, length^2.
  static constexpr double kMinDamping = 1e-8;
  static constexpr double kMaxDamping = 1.0;
  static constexpr double kMinJointWeight = 0.05;
  static constexpr double kMaxJointWeight = 20.0;
  static constexpr double kRestPull = 0.05;  // the rest pull's gain when on (dls.hpp), the default

  Character();
  ~Character();
  Character(Character&&) noexcept;
  Character& operator=(Character&&) noexcept;

  // Replaces the model: a new DLS solver (damping: the model's recommendation, clamped), no
  // constraints, the rest pose, the clock at 0, residual 0, no skin made (the mode stays). The
  // chosen solver's name stays; reapply_solver() makes it for the new skeleton. A model with a
  // mesh of its own (Model::mesh: an imported character's skin, a URDF's meshes) shows it as its
  // skin; any other shows the skin if it was last chosen (S) for a character without such a mesh.
  void set_model(Model model);
  bool has_model() const { return model_ != nullptr; }
  const Model& model() const { return *model_; }
  const Skeleton& skeleton() const { return model_->skeleton; }
  const Pose& pose() const { return pose_; }
  Pose& pose() { return pose_; }

  // Sets the mode; forward mode resumes the animation, inverse mode keeps the pose it has. The
  // caller refreshes the residual if it needs it.
  void set_mode(PoseMode mode);
  PoseMode mode() const { return mode_; }
  // The clock at 0 and the rest pose, or the animation's first pose in forward mode.
  void reset_pose();
  // In forward mode, poses the model as its motion has it at the clock; nothing in inverse mode.
  void pose_for_mode();
  // Sets q (one value per DOF, clamped into the limits) and runs forward kinematics.
  Result<void> set_q(std::vector<double> q);
  // The forward-kinematics clock, seconds; setting it in forward mode poses the model.
  double animation_time() const { return animation_time_; }
  void set_animation_time(double seconds);

  // One frame of dt seconds (already clamped): forward mode advances the clock and samples the
  // model's motion (its clip if it has one, else its sine animation: sample_model_motion);
  // inverse mode takes ik_steps_per_frame() solver steps toward the constraints, if any. With
  // `support`, each step first moves the COM target into the support polygon (balance.hpp).
  void update(double dt, SupportBalance* support);

  // The constraints the solvers work toward: the pins, the COM.
  Constraints& constraints() { return solver_->constraints(); }
  const Constraints& constraints() const { return solver_->constraints(); }
  // The largest constraint error after the last update or refresh_residual(), metres.
  double residual() const { return residual_; }
  // Measures the residual for the current pose and constraints (0 without constraints).
  void refresh_residual();
  void clear_residual() { residual_ = 0.0; }

  // --- the solvers and their settings
  const DlsSolver& solver() const { return *solver_; }
  DlsSolver& solver() { return *solver_; }
  double damping() const { return solver_->settings().damping; }
  void set_damping(double delta);  // clamped into [kMinDamping, kMaxDamping]
  int ik_steps_per_frame() const { return ik_steps_; }
  void set_ik_steps_per_frame(int steps);  // clamped into [kMinIkSteps, kMaxIkSteps]
  // "dls" (the default) or any of solver_names(); on failure (fabrik on a tree) the current one
  // stays and the error says why.
  const std::string& solver_name() const { return solver_name_; }
  Result<void> set_solver(std::string_view name);
  // Makes the chosen solver again for the current skeleton; if it does not apply, dls is used
  // and the error says why.
  Result<void> reapply_solver();
  // What the chosen solver cannot honour of the current constraints or settings, or "".
  std::string solver_limitations(bool walking) const;
  const std::vector<double>& joint_weights() const { return solver_->weights(); }
  void set_joint_weight(int dof, double weight);  // weight > 0, clamped into [kMin, kMax]
  bool rest_pull() const { return solver_->settings().rest_pull > 0.0; }
  void set_rest_pull(bool on);

  // --- the skin (skin.hpp)
  // Showing it makes the skin the first time; if the character cannot have one, that fails (the
  // error says why) and it stays hidden.
  bool skin_visible() const { return skin_visible_; }
  Result<void> set_skin_visible(bool visible);
  // The skin, nullptr if not made (yet).
  const SkinMesh* skin() const { return skin_.get(); }
  // What is under `pixel`: the skin when visible, else the links.
  PickHit pick(const OrbitCamera& camera, const Viewport& viewport, const Vec2& pixel) const;

 private:
  void step_solver(SupportBalance* support);

  std::unique_ptr<Model> model_;  // on the heap: the solver refers to its skeleton
  std::unique_ptr<DlsSolver> solver_;
  std::unique_ptr<Solver> other_solver_;  // the chosen solver when it is not dls
  std::string solver_name_ = "dls";
  Pose pose_;
  PoseMode mode_ = PoseMode::kForward;
  double animation_time_ = 0.0;
  int ik_steps_ = kDefaultIkSteps;
  double residual_ = 0.0;
  bool skin_visible_ = false;
  bool skin_chosen_ = false;  // the skin as last shown or hidden on a model without its own mesh
  std::shared_ptr<const SkinMesh> skin_;  // the model's own mesh, or one made for it
  // the skin's chunks for picking, their boxes at the pose last picked and the vertices skinned
  // there so far: a pick skins only the chunks its ray meets, and a hover on a still pose (the
  // mouse moving over the character) skins none again
  struct SkinnedForPicking {
    SkinPickIndex index;
    std::vector<double> q;
    std::vector<Rigid> bones;
    std::vector<Aabb> chunk_bounds;
    SkinPickVertices vertices;
    bool valid = false;
  };
  mutable SkinnedForPicking skinned_;
  bool rest_pull_on_ = true;  // on by default: redundant DOF drift back to rest (dls.hpp)
};

// The character's name in file names: the file stem of its model's source, or its skeleton's name
// for a built-in one, with '/', '\\' and ' ' made '_' ("model" if that is empty).
std::string model_stem(const Model& model);

}  // namespace marionette
