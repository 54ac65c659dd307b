// Marionette itself behind the Peer interface: forward_kinematics, point_jacobian, DlsSolver.
#include "marionette/kinematics/dls.hpp"
#include "peer.hpp"

namespace marionette::bench {
namespace {

class Ours final : public Peer {
 public:
  explicit Ours(const ChainSpec& spec)
      : skeleton_(build_skeleton(spec)), pose_(skeleton_), solver_(skeleton_), tip_(spec.tip) {
    solver_.settings().damping = kBenchDamping;
    solver_.constraints().pins.push_back({skeleton_.link_count() - 1, tip_, Vec3(0.0)});
    jacobian_.resize(static_cast<std::size_t>(3 * skeleton_.dof_count()));
  }

  std::string library() const override { return "ours"; }
  bool jacobian_is_6xn() const override { return false; }

  void set_q(const std::vector<double>& q) override {
    pose_.q = q;
    forward_kinematics(skeleton_, pose_);
  }
  std::vector<double> q() const override { return pose_.q; }
  void fk() override { forward_kinematics(skeleton_, pose_); }
  Vec3 tip() const override { return point_world(pose_, skeleton_.link_count() - 1, tip_); }
  void jacobian() override {
    forward_kinematics(skeleton_, pose_);
    point_jacobian(skeleton_, pose_, skeleton_.link_count() - 1, tip_, jacobian_.data());
  }
  std::vector<double> jacobian_rows() const override { return jacobian_; }
  void dls_step(const Vec3& target) override {
    solver_.constraints().pins[0].target = target;
    solver_.step(pose_);
  }
  int solve(const Vec3& target, double tolerance, int max_iterations) override {
    solver_.constraints().pins[0].target = target;
    solver_.settings().tolerance = tolerance;
    solver_.settings().max_iterations = max_iterations;
    return solver_.solve(pose_).iterations;
  }

 private:
  Skeleton skeleton_;
  Pose pose_;
  DlsSolver solver_;
  Vec3 tip_;
  std::vector<double> jacobian_;
};

}  // namespace

std::unique_ptr<Peer> make_ours(const ChainSpec& spec) {
  return std::make_unique<Ours>(spec);
}

}  // namespace marionette::bench
