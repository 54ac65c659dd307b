// The seeded target paths and small helpers shared by the solver studies (marionette compare,
// marionette damping-study): where a character's end effectors go over random poses, targets that
// move on fixed sinusoids through that region, and unreachable targets beyond it.
//
// Pin l's moving target is  t_l(T) = mu_l + sum_a kAmplitude s_a e_a sin(w_la T + p_la),  where
// mu_l, e_a and s_a^2 are the mean, principal axes and variances of where pin l goes over
// kSpreadSamples random poses with a free root held at rest (so the targets explore what the limbs
// reach, and a planar chain's targets stay in its plane); at kAmplitude = 1 deviation they stay
// mostly within reach. Its unreachable target is mu_l pushed kFarLengths characteristic lengths
// farther from the root. Every random draw starts from kSeed, so the paths are the same on every
// run.
#pragma once

#include <array>
#include <random>
#include <string>
#include <vector>

#include "marionette/kinematics/end_effectors.hpp"
#include "marionette/kinematics/pose.hpp"
#include "marionette/media/plot.hpp"

namespace marionette::cli {

namespace plot = media::plot;

constexpr double kFrameTime = 1.0 / 60.0;  // seconds of target motion per frame
constexpr unsigned kSeed = 20050701;       // every random draw of the protocols starts here
constexpr double kFarLengths = 2.0;        // unreachable targets this many lengths beyond the mean

// A random pose: within `fraction` of each limited DOF's range around its middle, within
// +-0.5 (radians or metres) for unlimited ones; a free root's DOF stay at 0 when `hold_root`.
std::vector<double> random_pose(const Skeleton& s, std::mt19937& rng, double fraction,
                                bool hold_root);

// The moving targets of each pin, and the unreachable ones.
struct TargetPaths {
  std::vector<Vec3> mean, far;
  std::vector<std::array<Vec3, 3>> axes;  // amplitude * deviation * principal axis
  std::vector<std::array<double, 3>> frequency, phase;

  // Pin l's moving target at time t (seconds).
  Vec3 at(std::size_t l, double t) const;
  // Sum of the variances of pin l's positions: how far it roams, m^2.
  double spread(std::size_t l) const;
};

// The paths of every pin in `pins`, from kSeed.
TargetPaths make_paths(const Skeleton& s, const std::vector<EndEffector>& pins);

// "a,b,,c" -> {"a", "b", "c"} (empty items dropped).
std::vector<std::string> split_commas(const std::string& text);

// A CSV cell: %.6g, or empty for a non-finite value.
std::string csv_number(double v);

// Line colours for one line per model on the study plots (10, then they repeat).
extern const plot::Color kModelColors[10];

}  // namespace marionette::cli
