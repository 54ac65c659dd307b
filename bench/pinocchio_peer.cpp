// Pinocchio (C++, from the `pin` wheel) behind the Peer interface: forwardKinematics,
// computeFrameJacobian (6 x N only, LOCAL_WORLD_ALIGNED), and the DLS formula of peer.hpp.
#include <Eigen/Cholesky>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/multibody.hpp>

#include "peer.hpp"

namespace marionette::bench {
namespace {

pinocchio::JointIndex add_joint(pinocchio::Model& model, pinocchio::JointIndex parent,
                                const Vec3& axis, const Vec3& offset, const std::string& name) {
  const pinocchio::SE3 placement(Eigen::Matrix3d::Identity(),
                                 Eigen::Vector3d(offset.x, offset.y, offset.z));
  // the specialised aligned joints are Pinocchio's fastest; others use the general revolute
  if (axis == Vec3(1, 0, 0))
    return model.addJoint(parent, pinocchio::JointModelRX(), placement, name);
  if (axis == Vec3(0, 1, 0))
    return model.addJoint(parent, pinocchio::JointModelRY(), placement, name);
  if (axis == Vec3(0, 0, 1))
    return model.addJoint(parent, pinocchio::JointModelRZ(), placement, name);
  return model.addJoint(parent, pinocchio::JointModelRevoluteUnaligned(axis.x, axis.y, axis.z),
                        placement, name);
}

class Pinocchio final : public Peer {
 public:
  explicit Pinocchio(const ChainSpec& spec) {
    pinocchio::JointIndex parent = 0;
    for (std::size_t i = 0; i < spec.axis.size(); ++i)
      parent = add_joint(model_, parent, spec.axis[i], spec.offset[i], "j" + std::to_string(i));
    tip_frame_ = model_.addFrame(
        pinocchio::Frame("tip", parent,
                         pinocchio::SE3(Eigen::Matrix3d::Identity(),
                                        Eigen::Vector3d(spec.tip.x, spec.tip.y, spec.tip.z)),
                         pinocchio::OP_FRAME));
    data_ = pinocchio::Data(model_);
    q_ = Eigen::VectorXd::Zero(model_.nq);
    jacobian_ = pinocchio::Data::Matrix6x::Zero(6, model_.nv);
  }

  std::string library() const override { return "Pinocchio"; }
  bool jacobian_is_6xn() const override { return true; }

  void set_q(const std::vector<double>& q) override {
    for (std::size_t i = 0; i < q.size(); ++i) q_[static_cast<Eigen::Index>(i)] = q[i];
  }
  std::vector<double> q() const override {
    return std::vector<double>(q_.data(), q_.data() + q_.size());
  }
  void fk() override {
    pinocchio::forwardKinematics(model_, data_, q_);
    pinocchio::updateFramePlacement(model_, data_, tip_frame_);
  }
  Vec3 tip() const override {
    const Eigen::Vector3d& p = data_.oMf[tip_frame_].translation();
    return {p.x(), p.y(), p.z()};
  }
  void jacobian() override {
    // forward kinematics along the tip's support, the frame placement and its Jacobian
    pinocchio::computeFrameJacobian(model_, data_, q_, tip_frame_, pinocchio::LOCAL_WORLD_ALIGNED,
                                    jacobian_);
  }
  std::vector<double> jacobian_rows() const override {
    const Eigen::Index n = model_.nv;
    std::vector<double> rows(static_cast<std::size_t>(3 * n));
    for (Eigen::Index r = 0; r < 3; ++r)
      for (Eigen::Index c = 0; c < n; ++c)
        rows[static_cast<std::size_t>(r * n + c)] = jacobian_(r, c);
    return rows;
  }
  void dls_step(const Vec3& target) override {
    jacobian();
    update(error_to(target));
  }
  int solve(const Vec3& target, double tolerance, int max_iterations) override {
    for (int i = 0; i < max_iterations; ++i) {
      jacobian();
      const Eigen::Vector3d e = error_to(target);
      if (e.norm() <= tolerance) return i;
      update(e);
    }
    return max_iterations;
  }

 private:
  Eigen::Vector3d error_to(const Vec3& t) const {
    return Eigen::Vector3d(t.x, t.y, t.z) - data_.oMf[tip_frame_].translation();
  }
  // q += Jv^T (Jv Jv^T + d I)^-1 e
  void update(const Eigen::Vector3d& e) {
    const auto jv = jacobian_.topRows<3>();
    const Eigen::Matrix3d a = jv * jv.transpose() + kBenchDamping * Eigen::Matrix3d::Identity();
    q_ += jv.transpose() * a.llt().solve(e);
  }

  pinocchio::Model model_;
  pinocchio::Data data_;
  pinocchio::FrameIndex tip_frame_ = 0;
  Eigen::VectorXd q_;
  pinocchio::Data::Matrix6x jacobian_;
};

}  // namespace

std::unique_ptr<Peer> make_pinocchio(const ChainSpec& spec) {
  return std::make_unique<Pinocchio>(spec);
}

}  // namespace marionette::bench
