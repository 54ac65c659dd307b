// Model: a skeleton plus what a character file says about using it (its FK animation, the
// recommended damping), and where it came from.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "marionette/kinematics/skeleton.hpp"
#include "marionette/motion/clip.hpp"
#include "marionette/motion/skin.hpp"

namespace marionette {

// One term of a joint-angle animation: q[dof] += offset + amplitude * sin(2 pi t / period + phase).
struct SineTerm {
  int dof = 0;
  double offset = 0.0;
  double amplitude = 0.0;  // radians, or metres for a translational DOF
  double period = 1.0;     // seconds, > 0
  double phase = 0.0;      // radians
};

struct Model {
  explicit Model(Skeleton s) : skeleton(std::move(s)) {}

  Skeleton skeleton;
  std::vector<SineTerm> animation;   // the forward-kinematics demo; empty = stands still
  double damping = kDefaultDamping;  // recommended delta for this character, length^2
  std::string source;                // the file it was loaded from ("" if built in code)
  std::vector<std::string> notes;    // one-line remarks from the loader (e.g. meshes replaced)
  // A keyframed motion that came with the file (a BVH's MOTION; none for .model files). When set,
  // the forward-kinematics demo plays it instead of `animation`: sample_model_motion() (below)
  // picks whichever the model has. format_model() does not write it (clips have their own files).
  std::optional<Clip> clip;
  std::string clip_name;  // the name the file gives that motion ("" if none)
  // The character's own mesh from its file, drawn instead of the link shapes (skin.hpp: rest
  // pose, world frame): an imported character's skin (bones and weights from the file) or a
  // URDF's mesh visuals (each vertex on its link with weight 1). Null when the file has none.
  std::shared_ptr<const SkinMesh> mesh;
  // The frames a user sees and gives, per link (link_frames.hpp): a URDF's link frames. Empty
  // when they are the body frames themselves.
  std::vector<Mat3> body_from_frame;

  static constexpr double kDefaultDamping = 1e-3;
};

// q at time t (seconds) of the model's animation: the sum of its sine terms (0 where none),
// clamped into the joint limits. q is resized to the DOF count.
void sample_animation(const Model& model, double seconds, std::vector<double>& q);

// The model's forward-kinematics motion at `seconds`: its clip if it carries one (Model::clip, e.g.
// a BVH's MOTION, sampled with the clip's own end mode), else its sine animation
// (sample_animation).
void sample_model_motion(const Model& model, double seconds, std::vector<double>& q);

}  // namespace marionette
