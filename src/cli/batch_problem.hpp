// One problem of `marionette solve --batch FILE`, a JSON object on one line (README, solve):
//   {"pins": [{"link": "tool0", "point": [0, 0, 0], "target": [0.4, 0.2, 0.5], "weight": 1}],
//    "orientations": [{"link": "tool0", "rotation": [0, 3.14, 0]}], "com_xy": [0, 0],
//    "q0": [...], "hold": ["shoulder_pan_joint"], "base": "shoulder_link", "tip": "tool0"}
// Every key but one constraint is optional: "point" (in the link's frame) defaults to its origin,
// "weight" to 1, "q0" to the rest pose; "hold" names DOF held still (Skeleton::dof_name), "base"
// and "tip" pick a chain as solve's --base and --tip do (chain.hpp). Private to cli.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "marionette/formats/model.hpp"
#include "marionette/kinematics/constraints.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette::cli {

struct BatchProblem {
  Constraints constraints;  // pins, orientations, com, held
  std::vector<double> q0;   // empty: the rest pose
};

// What parsing a line needs of the model: its link frames (points and rotations are given in them,
// as solve's --pin and --orient are: link_frames.hpp), the skeleton and its DOF by name.
struct BatchModel {
  explicit BatchModel(const Model& model);
  const Model& model;
  const Skeleton& skeleton;
  std::unordered_map<std::string, int> dof_by_name;
};

// The problem on one line, or a one-line error without the file:line prefix
// ("pins[0].target: expected 3 numbers, got 2").
Result<BatchProblem> parse_batch_problem(std::string_view line, const BatchModel& model);

}  // namespace marionette::cli
