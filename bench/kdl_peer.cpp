// Orocos KDL (Debian's liborocos-kdl) behind the Peer interface: ChainFkSolverPos_recursive,
// ChainJntToJacSolver (6 x N only), and the DLS formula of peer.hpp with Eigen.
#include <Eigen/Cholesky>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "peer.hpp"

namespace marionette::bench {
namespace {

KDL::Joint joint_for(const Vec3& axis) {
  if (axis == Vec3(1, 0, 0)) return KDL::Joint(KDL::Joint::RotX);
  if (axis == Vec3(0, 1, 0)) return KDL::Joint(KDL::Joint::RotY);
  if (axis == Vec3(0, 0, 1)) return KDL::Joint(KDL::Joint::RotZ);
  return KDL::Joint(KDL::Vector::Zero(), KDL::Vector(axis.x, axis.y, axis.z), KDL::Joint::RotAxis);
}

KDL::Chain build_chain(const ChainSpec& spec) {
  // a KDL segment is a joint at the segment's start followed by a fixed frame to its end: the
  // first segment carries no joint and moves to joint 0; segment i carries joint i and the offset
  // to joint i+1 (the tip for the last one)
  KDL::Chain chain;
  const Vec3& o0 = spec.offset[0];
  chain.addSegment(
      KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Vector(o0.x, o0.y, o0.z))));
  for (std::size_t i = 0; i < spec.axis.size(); ++i) {
    const Vec3& to = i + 1 < spec.axis.size() ? spec.offset[i + 1] : spec.tip;
    chain.addSegment(
        KDL::Segment(joint_for(spec.axis[i]), KDL::Frame(KDL::Vector(to.x, to.y, to.z))));
  }
  return chain;
}

class Kdl final : public Peer {
 public:
  explicit Kdl(const ChainSpec& spec)
      : chain_(build_chain(spec)),
        fk_(chain_),
        jac_(chain_),
        q_(chain_.getNrOfJoints()),
        jacobian_(chain_.getNrOfJoints()) {}

  std::string library() const override { return "KDL"; }
  bool jacobian_is_6xn() const override { return true; }

  void set_q(const std::vector<double>& q) override {
    for (std::size_t i = 0; i < q.size(); ++i) q_(static_cast<unsigned>(i)) = q[i];
  }
  std::vector<double> q() const override {
    return std::vector<double>(q_.data.data(), q_.data.data() + q_.rows());
  }
  void fk() override { fk_.JntToCart(q_, frame_); }
  Vec3 tip() const override { return {frame_.p.x(), frame_.p.y(), frame_.p.z()}; }
  void jacobian() override {
    // JntToJac does its own forward pass; the tip frame needs JntToCart as well
    fk_.JntToCart(q_, frame_);
    jac_.JntToJac(q_, jacobian_);
  }
  std::vector<double> jacobian_rows() const override {
    const unsigned n = q_.rows();
    std::vector<double> rows(3 * n);
    for (unsigned r = 0; r < 3; ++r)
      for (unsigned c = 0; c < n; ++c) rows[r * n + c] = jacobian_(r, c);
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
    return {t.x - frame_.p.x(), t.y - frame_.p.y(), t.z - frame_.p.z()};
  }
  // q += Jv^T (Jv Jv^T + d I)^-1 e
  void update(const Eigen::Vector3d& e) {
    const auto jv = jacobian_.data.topRows<3>();
    const Eigen::Matrix3d a = jv * jv.transpose() + kBenchDamping * Eigen::Matrix3d::Identity();
    q_.data += jv.transpose() * a.llt().solve(e);
  }

  KDL::Chain chain_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainJntToJacSolver jac_;
  KDL::JntArray q_;
  KDL::Jacobian jacobian_;
  KDL::Frame frame_;
};

}  // namespace

std::unique_ptr<Peer> make_kdl(const ChainSpec& spec) {
  return std::make_unique<Kdl>(spec);
}

}  // namespace marionette::bench
