// The URDF tree assembled into a Model: the links in Marionette's order, parents before children
// (depth first from the one root link, children in file order) so that parent[i] < i, a second
// root or a cycle of joints being an error naming them; then the skeleton built from the baked
// frames (urdf_frames.cpp), the damping, the animation and the loader's notes.
#include <algorithm>
#include <string>
#include <vector>

#include "urdf_parser.hpp"

namespace marionette::urdf {
namespace {

// Without <marionette damping>: delta = this * L^2, L the characteristic length (delta has units
// of length^2; marionette damping-study finds about 0.005 to 0.04 L^2 for the bundled arms)
constexpr double kDampingPerSquareLength = 0.01;

}  // namespace

// Parents before children: depth first from the root, children in file order. Fails on cycles.
bool UrdfParser::order_links(std::vector<int>& order) {
  const int n = static_cast<int>(links_.size());
  int root = -1;
  for (int i = 0; i < n; ++i) {
    if (links_[i].parent_joint >= 0) continue;
    if (root >= 0)
      return fail(links_[i].line, "two root links, " + in_quotes(links_[root].name) + " (line " +
                                      std::to_string(links_[root].line) + ") and " +
                                      in_quotes(links_[i].name) +
                                      ": expected every link but one to be a joint's child");
    root = i;
  }
  std::vector<std::vector<int>> child_joints(static_cast<std::size_t>(n));
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j)
    child_joints[joints_[j].parent].push_back(j);
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  if (root >= 0) {
    std::vector<int> stack{root};
    while (!stack.empty()) {
      const int link = stack.back();
      stack.pop_back();
      seen[link] = 1;
      order.push_back(link);
      const std::vector<int>& kids = child_joints[link];
      for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back(joints_[*it].child);
    }
  }
  if (static_cast<int>(order.size()) == n) return true;

  // an unreached link has a parent chain that never reaches the root: follow it into the loop
  int link = 0;
  while (seen[link]) ++link;
  std::vector<char> on_path(static_cast<std::size_t>(n), 0);
  while (!on_path[link]) {
    on_path[link] = 1;
    link = joints_[links_[link].parent_joint].parent;
  }
  std::vector<int> cycle;  // joint indices, in file order
  int at = link;
  do {
    cycle.push_back(links_[at].parent_joint);
    at = joints_[links_[at].parent_joint].parent;
  } while (at != link);
  std::sort(cycle.begin(), cycle.end());
  std::string names;
  for (const int j : cycle) names += (names.empty() ? "" : ", ") + in_quotes(joints_[j].name);
  const int first_line = joints_[cycle.front()].line;
  return fail(first_line, "joints " + names + " form a cycle (link " +
                              in_quotes(links_[link].name) + " is its own ancestor)");
}

Result<Model> UrdfParser::build() {
  std::vector<int> order;
  if (!order_links(order)) return make_error(error_);
  BakedJoints baked = bake_frames(order);
  // the mesh files, read before the skeleton is built: their boxes stand in for them
  const LoadedMeshes meshes = load_meshes(baked, file_, options_);
  fit_mesh_boxes(baked, meshes);

  int failed = -1;
  Result<Skeleton> skeleton =
      Skeleton::create(name_, std::move(baked.descs), Skeleton::kDefaultDensity, &failed);
  if (!skeleton) {
    fail(failed >= 0 ? baked.lines[failed] : 1, skeleton.error());
    return make_error(error_);
  }
  Model model(std::move(skeleton).value());
  model.source = std::string(file_);
  const double size = model.skeleton.characteristic_length();
  model.damping = damping_given_ ? damping_ : kDampingPerSquareLength * size * size;
  for (const PendingAnimation& a : animation_) {
    SineTerm t = a.term;
    const int link = joints_[joint_index_.at(a.joint)].child;
    t.dof = model.skeleton.dof_offset(baked.index_of[link]);
    model.animation.push_back(t);
  }
  model.body_from_frame = baked.world_from_link;
  if (baked.mesh_count > 0) attach_meshes(model, baked, meshes);
  if (!baked.mimic_joints.empty())
    model.notes.push_back(
        std::string(file_) +
        ": <mimic> ignored, these joints move on their own: " + baked.mimic_joints);
  return model;
}

}  // namespace marionette::urdf
