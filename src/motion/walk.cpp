// The walking controller; the gait and the pins it drives are described in walk.hpp.
#include "marionette/motion/walk.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "marionette/kinematics/end_effectors.hpp"

namespace marionette {
namespace {

// A leaf link is a leg when its rest tip is this close to the floor, in character sizes.
constexpr double kFootHeightFraction = 0.1;
// Defaults as fractions of the character's size (characteristic_length).
constexpr double kSpeedFraction = 0.3;  // per second
constexpr double kStepHeightFraction = 0.05;
// The rest pull the controller gives the solver when it has none, so arms, spine and the joints of
// long legs drift back to a natural pose instead of wandering while the feet are pinned.
constexpr double kWalkRestPull = 0.05;
// The body pin gives way to the other pulled pins (swing feet, the head): the body may lag or dip
// a little when the legs cannot reach (it is pulled; the stance feet are held).
constexpr double kBodyWeight = 0.5;
// The COM rows while walking: pulled, as heavy as a stance foot (WalkSettings::stance_weight), so
// the body gives way to both.
constexpr double kBalanceRowWeight = 30.0;

// Walking starts from standing: the speed ramps up over this many gait cycles.
constexpr double kStartCycles = 1.0;

double smoothstep(double s) {
  return s * s * (3.0 - 2.0 * s);
}

// The bottom face of a box shape, in the body frame (the four corners with the lowest rest z).
std::vector<Vec3> sole_of(const Shape& box) {
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i) {
    const Vec3 local((i & 1 ? 1 : -1) * box.half_size.x, (i & 2 ? 1 : -1) * box.half_size.y,
                     (i & 4 ? 1 : -1) * box.half_size.z);
    corners.push_back(box.body_from_shape.apply(local));
  }
  std::sort(corners.begin(), corners.end(), [](const Vec3& a, const Vec3& b) { return a.z < b.z; });
  corners.resize(4);
  return corners;
}

}  // namespace

std::vector<WalkLeg> find_legs(const Skeleton& skeleton) {
  const Pose rest(skeleton);
  const double floor_band = kFootHeightFraction * skeleton.characteristic_length();
  std::vector<WalkLeg> legs;
  for (const EndEffector& e : end_effectors(skeleton)) {
    if (e.link == 0 || point_world(rest, e.link, e.p_body).z > floor_band) continue;
    WalkLeg leg;
    leg.link = e.link;
    leg.p_body = e.p_body;
    // a foot whose lowest shape is a box stands on that box's bottom face
    const Shape* lowest = nullptr;
    double lowest_z = INFINITY;
    for (const Shape& s : skeleton.link(e.link).shapes) {
      const double z = s.body_from_shape.translation.z - s.half_size.z;
      if (z < lowest_z) lowest_z = z, lowest = &s;
    }
    if (lowest && lowest->type == ShapeType::kBox) {
      leg.flat = true;
      leg.sole = sole_of(*lowest);
      leg.p_body = Vec3(0.0);
      for (const Vec3& c : leg.sole) leg.p_body += 0.25 * c;
    }
    legs.push_back(leg);
  }
  // alternate the groups around the body: two tripods for six legs, left and right for two
  const Vec3 centre = rest.world_from_body[0].translation;
  const auto angle = [&](const WalkLeg& l) {
    const Vec3 p = point_world(rest, l.link, l.p_body) - centre;
    return std::atan2(p.y, p.x);
  };
  std::sort(legs.begin(), legs.end(),
            [&](const WalkLeg& a, const WalkLeg& b) { return angle(a) < angle(b); });
  for (std::size_t i = 0; i < legs.size(); ++i) legs[i].group = static_cast<int>(i % 2);
  return legs;
}

Result<WalkController> WalkController::create(const Skeleton& skeleton, DlsSolver& solver,
                                              Pose& pose, WalkSettings settings,
                                              const std::vector<Pin>& keep) {
  if (skeleton.joint_type(0) != JointType::kFree)
    return make_error("walking needs a free root joint (the body must travel); '" +
                      skeleton.joint_name(0) + "' is " + joint_type_name(skeleton.joint_type(0)));
  std::vector<WalkLeg> legs = find_legs(skeleton);
  if (legs.size() < 2)
    return make_error("walking needs at least two legs (leaf links touching the floor); found " +
                      std::to_string(legs.size()));
  const double size = skeleton.characteristic_length();
  if (!(settings.speed > 0.0)) settings.speed = kSpeedFraction * size;
  if (!(settings.cycle > 0.0)) settings.cycle = std::sqrt(size);
  if (!(settings.step_height > 0.0)) settings.step_height = kStepHeightFraction * size;
  settings.duty = std::clamp(settings.duty, 0.5, 0.95);
  return WalkController(skeleton, solver, pose, settings, std::move(legs), keep);
}

WalkController::WalkController(const Skeleton& skeleton, DlsSolver& solver, Pose& pose,
                               WalkSettings settings, std::vector<WalkLeg> legs,
                               const std::vector<Pin>& keep)
    : skeleton_(skeleton),
      solver_(solver),
      pose_(pose),
      settings_(settings),
      legs_(std::move(legs)) {
  forward_kinematics(skeleton_, pose_);
  const Vec3 root = pose_.world_from_body[0].translation;
  body_ = Vec3(root.x, root.y, 0.0);
  body_height_ = root.z;
  // the links the walker drives: the root and every link of a leg (those a foot hangs from)
  std::vector<char> driven(static_cast<std::size_t>(skeleton_.link_count()), 0);
  driven[0] = 1;
  for (const WalkLeg& leg : legs_)
    for (int j = leg.link; j > 0; j = skeleton_.parent(j)) driven[j] = 1;
  // body pin (pulled) and orientation (held) first, then one held pin (and for flat feet a held
  // orientation) per leg
  Constraints& c = solver_.constraints();
  c = Constraints{};
  c.pins.push_back({0, Vec3(0.0), root, kBodyWeight});
  c.orientations.push_back({0, pose_.world_from_body[0].rotation, 0.0, kBodyWeight});
  for (const WalkLeg& leg : legs_) {
    const Vec3 foot = point_world(pose_, leg.link, leg.p_body);
    home_.push_back(foot - body_);
    lift_off_.push_back(foot);
    stance_.push_back(1);
    c.pins.push_back({leg.link, leg.p_body, foot, settings_.stance_weight});
    if (leg.flat)
      c.orientations.push_back({leg.link, pose_.world_from_body[leg.link].rotation, 0.0, 1.0});
  }
  // the kept pins, in the heading frame (the heading is 0 at the start)
  for (const Pin& pin : keep) {
    if (pin.link < 0 || pin.link >= skeleton_.link_count() || driven[pin.link]) continue;
    kept_.push_back(pin.target - body_);
    Pin riding = pin;
    riding.held = false;  // one level with the feet: a hand must not make a stance foot slide
    c.pins.push_back(riding);
  }
  // the head: the highest leaf at rest that is not on a leg, kept level
  double highest = -INFINITY;
  for (const EndEffector& e : end_effectors(skeleton_)) {
    const double z = point_world(pose_, e.link, e.p_body).z;
    if (!driven[e.link] && z > highest) highest = z, head_ = e.link;
  }
  // the head and the trunk links under it (not the root: it has its own) kept as they stand,
  // turned with the heading
  for (int j = head_; j > 0; j = skeleton_.parent(j)) {
    upright_.push_back(static_cast<int>(c.orientations.size()));
    upright_rest_.push_back(pose_.world_from_body[j].rotation);
    c.orientations.push_back(
        {j, pose_.world_from_body[j].rotation, 0.0, settings_.upright_weight, false});
  }
  balance_.weight = kBalanceRowWeight;
  balance_.hysteresis = 0.0;
  if (solver_.settings().rest_pull <= 0.0) solver_.settings().rest_pull = kWalkRestPull;
  // the posing weights keep a body on the ground (the bundled humanoid's root is 1000 times a
  // hand's); a walker's root must travel: their cube roots (10, the trunk 3-4, the legs 2)
  std::vector<double> weights = solver_.weights();
  for (double& w : weights) w = std::cbrt(w);
  solver_.set_weights(weights);
}

Mat3 WalkController::heading_rotation() const {
  return rotation_about_axis({0, 0, 1}, heading_);
}

Vec3 WalkController::forward() const {
  return heading_rotation() * Vec3(0, -1, 0);
}

bool WalkController::in_stance(int leg) const {
  return stance_[leg] != 0;
}

Vec3 WalkController::foothold(int leg, double time_ahead) const {
  // the body and heading at touchdown, the foot's rest offset there, half a stride ahead
  const double heading = heading_ + settings_.turn_rate * time_ahead;
  const Mat3 turn = rotation_about_axis({0, 0, 1}, heading);
  const Vec3 ahead = turn * Vec3(0, -1, 0);
  const double half_stride = 0.5 * settings_.speed * settings_.duty * settings_.cycle;
  const Vec3 body = body_ + forward() * (settings_.speed * time_ahead);
  return body + turn * home_[leg] + ahead * half_stride;
}

void WalkController::update(double dt) {
  // the gait clock and the body path (accelerating from standing over the first cycle)
  time_ += dt;
  const double speed = settings_.speed * std::min(1.0, time_ / (kStartCycles * settings_.cycle));
  phase_ = std::fmod(phase_ + dt / settings_.cycle, 1.0);
  heading_ += settings_.turn_rate * dt;
  body_ += forward() * (speed * dt);
  distance_ += speed * dt;
  Constraints& c = solver_.constraints();
  c.pins[0].target = body_ + Vec3(0, 0, body_height_);
  c.orientations[0].target = heading_rotation();
  for (std::size_t u = 0; u < upright_.size(); ++u)
    c.orientations[static_cast<std::size_t>(upright_[u])].target =
        heading_rotation() * upright_rest_[u];
  // the kept pins ride along in the heading frame
  for (std::size_t k = 0; k < kept_.size(); ++k)
    c.pins[1 + legs_.size() + k].target = body_ + heading_rotation() * kept_[k];

  // each foot: held at its foothold in stance, along its arc in swing
  const double swing_time = (1.0 - settings_.duty) * settings_.cycle;
  std::size_t orientation = 1;
  support_.clear();
  for (std::size_t l = 0; l < legs_.size(); ++l) {
    Pin& pin = c.pins[1 + l];
    const double u = std::fmod(phase_ + 0.5 * legs_[l].group, 1.0);
    const bool stance = u < settings_.duty;
    if (!stance) {
      const double s = (u - settings_.duty) / (1.0 - settings_.duty);
      if (stance_[l]) lift_off_[l] = pin.target;  // the foot leaves the floor here
      const Vec3 land = foothold(static_cast<int>(l), (1.0 - s) * swing_time);
      const double e = smoothstep(s);
      pin.target = lift_off_[l] + (land - lift_off_[l]) * e;
      pin.target.z = home_[l].z + settings_.step_height * std::sin(kPi * s);
      pin.weight = 1.0;
    } else {
      pin.target.z = home_[l].z;  // touched down: stays put
      pin.weight = settings_.stance_weight;
    }
    stance_[l] = stance ? 1 : 0;
    if (legs_[l].flat) {
      // a flat foot keeps the orientation it landed with (held); in swing it turns with the
      // heading (pulled)
      if (!stance) c.orientations[orientation].target = heading_rotation();
      ++orientation;
      if (stance)
        for (const Vec3& corner : legs_[l].sole) {
          const Vec3 w = point_world(pose_, legs_[l].link, corner);
          support_.push_back({w.x, w.y});
        }
    }
  }
  support_ = convex_hull(support_);

  // pose: a few IK steps, keeping the COM over the stance soles (pulled rows, as heavy as the
  // stance feet)
  for (int i = 0; i < settings_.ik_steps; ++i) {
    if (settings_.balance && !support_.empty()) {
      hold_com_in_polygon(skeleton_, pose_, support_, c.com, balance_);
      c.com.held = false;
    } else {
      c.com.enabled = false;
    }
    solver_.step(pose_);
  }
  for (std::size_t l = 0; l < legs_.size(); ++l)
    if (stance_[l]) {
      const Pin& pin = c.pins[1 + l];
      max_stance_error_ =
          std::max(max_stance_error_, norm(pin.target - point_world(pose_, pin.link, pin.p_body)));
    }
}

}  // namespace marionette
