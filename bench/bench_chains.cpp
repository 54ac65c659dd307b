#include "bench_chains.hpp"

#include <cmath>

namespace marionette::bench {
namespace {

// Per-joint seed angles: a fixed, irregular, non-singular pose (radians).
std::vector<double> seed_for(std::size_t n) {
  std::vector<double> q(n);
  for (std::size_t i = 0; i < n; ++i)
    q[i] = 0.3 * std::sin(1.7 * static_cast<double>(i) + 0.4) + 0.1;
  return q;
}

ChainSpec planar(const std::string& name, const std::vector<double>& lengths) {
  ChainSpec c;
  c.name = name;
  double previous = 0.0;
  for (double length : lengths) {
    c.offset.push_back({previous, 0, 0});
    c.axis.push_back({0, 1, 0});
    previous = length;
  }
  c.tip = {previous, 0, 0};
  c.seed = seed_for(lengths.size());
  return c;
}

}  // namespace

std::vector<ChainSpec> peer_chains() {
  std::vector<ChainSpec> chains;
  chains.push_back(planar("planar2", {1.0, 0.8}));
  chains.push_back(planar("planar10", std::vector<double>(10, 0.2)));

  // a 7-DOF arm with KUKA LBR iiwa 14 proportions: axes z y z y z y z, link lengths along z
  ChainSpec arm;
  arm.name = "arm7";
  const double d[] = {0.0, 0.36, 0.0, 0.42, 0.0, 0.40, 0.0};
  for (int i = 0; i < 7; ++i) {
    arm.offset.push_back({0, 0, d[i]});
    arm.axis.push_back(i % 2 == 0 ? Vec3(0, 0, 1) : Vec3(0, 1, 0));
  }
  arm.tip = {0, 0, 0.126};
  arm.seed = seed_for(7);
  chains.push_back(arm);

  // a 100-link spatial chain: 5 cm links, axes cycling x, y, z
  ChainSpec long_chain;
  long_chain.name = "chain100";
  for (int i = 0; i < 100; ++i) {
    long_chain.offset.push_back({0, 0, i == 0 ? 0.0 : 0.05});
    const Vec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    long_chain.axis.push_back(axes[i % 3]);
  }
  long_chain.tip = {0, 0, 0.05};
  long_chain.seed = seed_for(100);
  for (double& v : long_chain.seed) v *= 0.3;  // keep a 5 m chain from folding onto itself
  chains.push_back(long_chain);
  return chains;
}

Skeleton build_skeleton(const ChainSpec& spec) {
  std::vector<JointDesc> joints;
  Vec3 center(0.0);
  for (std::size_t i = 0; i < spec.offset.size(); ++i) {
    JointDesc d;
    d.name = "j" + std::to_string(i);
    d.parent = static_cast<int>(i) - 1;
    center += spec.offset[i];
    d.center = center;
    d.axis = spec.axis[i];
    const Vec3 to = i + 1 < spec.offset.size() ? spec.offset[i + 1] : spec.tip;
    Shape s;
    s.type = ShapeType::kCapsule;
    s.to = to;
    s.size = Vec3(0.02);
    d.link.shapes.push_back(s);
    joints.push_back(d);
  }
  return std::move(Skeleton::create(spec.name, joints)).value();
}

std::vector<double> solve_goal_q(const ChainSpec& spec) {
  std::vector<double> q = spec.seed;
  for (std::size_t i = 0; i < q.size(); ++i) q[i] += 0.2 * std::cos(0.9 * static_cast<double>(i));
  return q;
}

}  // namespace marionette::bench
