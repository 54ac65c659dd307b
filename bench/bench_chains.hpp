// The chains every library is benchmarked on, described once and built identically in each.
//
// A chain is a list of revolute joints: joint i sits at offset[i] from joint i-1 (from the world
// origin for i = 0) and turns about axis[i]; at q = 0 every frame is aligned with the world (so an
// axis is the same vector in the world and in the parent's frame). The benchmarked point is `tip`
// in the last link's frame.
#pragma once

#include <string>
#include <vector>

#include "marionette/formats/model.hpp"

namespace marionette::bench {

struct ChainSpec {
  std::string name;          // planar2, planar10, arm7, chain100
  std::vector<Vec3> offset;  // from the previous joint, metres
  std::vector<Vec3> axis;    // unit, axis-aligned (each library's fastest joint type applies)
  Vec3 tip{0.0};             // in the last link's frame
  std::vector<double> seed;  // the fixed start pose of the benchmarks, radians
};

// The four peer-comparable chains.
std::vector<ChainSpec> peer_chains();

// Our skeleton for a chain (a capsule per link so the COM is defined).
Skeleton build_skeleton(const ChainSpec& spec);

// A reachable target for the full-solve benchmark: the tip at `seed + delta` (fixed).
std::vector<double> solve_goal_q(const ChainSpec& spec);

}  // namespace marionette::bench
