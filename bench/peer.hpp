// One kinematics library behind the operations the benchmark times, all on one chain and one
// point (the chain's tip), so that the libraries can be timed and cross-checked side by side.
//
// The peer holds its own joint values q (in its own vector type) so no operation pays for
// conversions. Every library runs the same damped least-squares formula for its step:
//   dq = Jv^T (Jv Jv^T + d I)^-1 (target - tip),  Jv = the 3 x N linear rows at the tip.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bench_chains.hpp"

namespace marionette::bench {

// The damping of every benchmarked DLS step, metres^2.
constexpr double kBenchDamping = 1e-3;

class Peer {
 public:
  virtual ~Peer() = default;
  virtual std::string library() const = 0;
  // true when the library only offers the 6 x N (linear + angular) Jacobian
  virtual bool jacobian_is_6xn() const = 0;

  virtual void set_q(const std::vector<double>& q) = 0;
  virtual std::vector<double> q() const = 0;

  // forward kinematics at the current q
  virtual void fk() = 0;
  // the tip's world position from the last fk / jacobian / step
  virtual Vec3 tip() const = 0;
  // forward kinematics and the tip Jacobian at the current q
  virtual void jacobian() = 0;
  // the 3 x N linear rows of the last Jacobian, row-major
  virtual std::vector<double> jacobian_rows() const = 0;
  // one DLS step toward target (FK + Jacobian + solve + update of q)
  virtual void dls_step(const Vec3& target) = 0;
  // steps until |target - tip| <= tolerance or max_iterations; returns the iterations used
  virtual int solve(const Vec3& target, double tolerance, int max_iterations) = 0;
};

std::unique_ptr<Peer> make_ours(const ChainSpec& spec);
std::unique_ptr<Peer> make_kdl(const ChainSpec& spec);
// nullptr when the benchmark was built without Pinocchio
std::unique_ptr<Peer> make_pinocchio(const ChainSpec& spec);

}  // namespace marionette::bench
