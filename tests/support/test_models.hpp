// Models and poses for tests: the bundled models, and small synthetic skeletons per joint type.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "marionette/formats/model.hpp"
#include "marionette/kinematics/pose.hpp"

namespace marionette::test {

// Every models/*.model and models/*.urdf file, sorted by name.
std::vector<std::string> bundled_model_paths();

// The files of models/bundled.list (the number keys' characters), in key order.
std::vector<std::string> bundled_list_files();

// Loads a bundled model by file name ("arm2.model", "panda_like.urdf"); aborts the test binary if
// it fails to load.
Model load_bundled(const std::string& file_name);

// q of the model's forward-kinematics motion at `seconds` (its clip, or its sine animation).
std::vector<double> animated_q(const Model& model, double seconds);

// A spatial chain of `links` joints of one type (revolute axes cycle x, y, z, and tilt), with a
// capsule per link so every link has mass.
Skeleton make_chain(JointType type, int links);

// A branching tree mixing every joint type (free root, spherical, revolute, prismatic, fixed).
Skeleton make_mixed_tree();

// Random q: uniform within `fraction` of each DOF's limits (around their middle), or in
// [-range, range] for unlimited DOF.
std::vector<double> random_q(const Skeleton& s, std::mt19937& rng, double range = 1.5,
                             double fraction = 1.0);

// A random point near link i (within its size), in the body frame.
Vec3 random_body_point(const Skeleton& s, int link, std::mt19937& rng);

}  // namespace marionette::test
