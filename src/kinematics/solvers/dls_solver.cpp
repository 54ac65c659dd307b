// Damped least squares behind the Solver interface: DlsSolver (dls.hpp, where its math is) with
// this interface's settings, constraints and weights copied in before each step. It is the only
// method here with an error-decrease guard (Levenberg-Marquardt), so the only one that settles
// without jitter on unreachable targets whatever the damping. Honours everything: pins,
// orientation pins, the COM, weights and limits; solve() has DlsSolver's random restarts only
// when settings().restart_budget_ms > 0 (off by default, unlike DlsSettings, so that results do
// not depend on how fast the machine is).
#include "solver_internal.hpp"

namespace marionette::solvers {
namespace {

class DlsAdapter final : public Solver {
 public:
  explicit DlsAdapter(const Skeleton& skeleton) : Solver(skeleton), dls_(skeleton) {}
  const char* name() const override { return "dls"; }

  double step(Pose& pose) override {
    sync();
    const double r = dls_.step(pose);
    last_joint_step_ = dls_.last_step().max_joint_step;
    return r;
  }

  // DlsSolver's own solve: it also resets the guard's damping at the start
  SolveResult solve(Pose& pose) override {
    sync();
    const SolveResult r = dls_.solve(pose);
    last_joint_step_ = dls_.last_step().max_joint_step;
    return r;
  }

 private:
  // copies without allocating once the sizes have been seen
  void sync() {
    DlsSettings& d = dls_.settings();
    d.damping = settings_.damping;
    d.max_target_step = settings_.max_target_step;
    d.max_joint_step =
        settings_.max_joint_step > 0.0 ? settings_.max_joint_step : DlsSettings{}.max_joint_step;
    d.max_iterations = settings_.max_iterations;
    d.tolerance = settings_.tolerance;
    d.respect_limits = settings_.respect_limits;
    d.adaptive_damping = settings_.adaptive_damping;
    d.restarts = settings_.restart_budget_ms > 0.0;
    d.budget_ms = settings_.restart_budget_ms;
    dls_.constraints().pins.assign(constraints_.pins.begin(), constraints_.pins.end());
    dls_.constraints().com = constraints_.com;
    dls_.set_weights(std::vector<double>(weights_.begin(), weights_.end()));
  }

  DlsSolver dls_;
};

}  // namespace

std::unique_ptr<Solver> make_dls(const Skeleton& skeleton) {
  return std::make_unique<DlsAdapter>(skeleton);
}

}  // namespace marionette::solvers
