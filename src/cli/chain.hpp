// The chain a command solves on (solve and ik-protocol's --base and --tip), private to cli: as
// TRAC-IK's chain_start and chain_end, the joints on the path from the base link down to the tip
// link, the base's own joint excluded; every DOF outside the chain is held still
// (Constraints::held, constraints.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "marionette/kinematics/skeleton.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette::cli {

struct Chain {
  int base = 0;            // link
  int tip = 0;             // link
  int dof = 0;             // DOF on the chain
  std::vector<char> held;  // per DOF: 1 outside the chain (empty when the chain is everything)
};

// The default end link: the leaf link with the most DOF between it and the root (the first in
// file order among equals); -1 if no DOF moves any link.
int deepest_tip(const Skeleton& s);

// The chain from --base (default: the root link) to --tip (default: `default_tip`). Errors are one
// line naming the option: an unknown link, a base that is not above the tip, or a tip that no DOF
// of the chain moves ("--tip 'base': no DOF between --base 'world' and it moves it").
Result<Chain> chain_from_args(const Skeleton& s, const std::optional<std::string>& base,
                              const std::optional<std::string>& tip, int default_tip);

}  // namespace marionette::cli
