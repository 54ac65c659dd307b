// One joint posed by hand (joint_drag.hpp): the ring's linear turn, the arc's dial, the slide, the
// trackball and the free body's move in the view plane.
#include "marionette/session/joint_drag.hpp"

#include <cmath>

#include "marionette/view/joint_gizmo.hpp"

namespace marionette {
namespace {

// The bone's tip is taken this many pixels from the joint when finding its screen direction.
constexpr double kTipPixels = 40.0;
// Below this many pixels per radian the tip's screen motion gives no direction (the bone points
// at the eye): dragging up then turns it the positive way.
constexpr double kMinTipPixelsPerRadian = 1e-3;
// An axis within this angle's cosine of the line of sight gives no slide direction on screen.
constexpr double kMaxSlideFacing = 0.995;

// The parameter s of the point of the line o + s a (unit a) nearest the ray; false if they are
// (nearly) parallel.
bool nearest_on_line(const Vec3& o, const Vec3& a, const Ray& ray, double& s) {
  const double b = dot(a, ray.direction);
  const double denominator = 1.0 - b * b;
  if (denominator < 1.0 - kMaxSlideFacing * kMaxSlideFacing) return false;
  const Vec3 w = o - ray.origin;
  s = (b * dot(ray.direction, w) - dot(a, w)) / denominator;
  return true;
}

Mat3 parent_rotation(const Skeleton& skeleton, const Pose& pose, int joint) {
  const int parent = skeleton.parent(joint);
  return parent >= 0 ? pose.world_from_body[parent].rotation : Mat3(1.0);
}

}  // namespace

JointDrag::JointDrag(const Skeleton& skeleton, const Pose& pose, const OrbitCamera& camera,
                     const Viewport& viewport, int joint, const Vec2& press, int arc)
    : joint_(joint), press_(press), last_(press) {
  const int first = skeleton.dof_offset(joint);
  q0_.assign(pose.q.begin() + first, pose.q.begin() + skeleton.dof_offset(joint + 1));
  dof_ = first;
  const Vec3 c = pose.world_from_body[joint].translation;
  const Ray ray = pixel_ray(camera, viewport, press);
  const JointType type = skeleton.joint_type(joint);

  // the limit arc: a dial in its plane
  if (arc >= 0) {
    const std::vector<JointLimitMark> marks =
        joint_limit_marks(skeleton, pose, camera, viewport, joint);
    if (arc < static_cast<int>(marks.size()) && marks[static_cast<std::size_t>(arc)].rotation) {
      const JointLimitMark& m = marks[static_cast<std::size_t>(arc)];
      Vec3 hit;
      if (intersect_plane(ray, m.center, m.axis, hit) && norm(hit - m.center) > 0.0) {
        arc_ = true;
        dof_ = m.dof;
        arc_axis_ = m.axis;
        arc_center_ = m.center;
        arc_from_ = hit;
        return;
      }
    }
  }
  switch (type) {
    case JointType::kRevolute: {
      // the screen direction the bone's tip moves in for a growing angle
      const Vec3 axis = parent_rotation(skeleton, pose, joint) * skeleton.axis(joint);
      const Projection at = world_to_pixel(camera, viewport, c);
      const double length =
          kTipPixels * world_per_pixel(camera, viewport, at.in_front ? at.depth : 1.0);
      const Vec3 tip = c + length * bone_direction(skeleton, pose, joint);
      const Vec3 velocity = cross(axis, tip - c);  // per radian
      const Projection a = world_to_pixel(camera, viewport, tip);
      const Projection b = world_to_pixel(camera, viewport, tip + 1e-3 * velocity);
      const Vec2 moved = (b.pixel - a.pixel) / 1e-3;
      if (a.in_front && b.in_front && glm::length(moved) > kMinTipPixelsPerRadian)
        tangent_ = moved / glm::length(moved);
      break;
    }
    case JointType::kPrismatic:
      slide_origin_ = c;
      slide_axis_ = parent_rotation(skeleton, pose, joint) * skeleton.axis(joint);
      if (!nearest_on_line(slide_origin_, slide_axis_, ray, slide_s0_)) slide_axis_ = Vec3(0.0);
      break;
    case JointType::kFree:
      if (!intersect_plane(ray, c, camera.forward(), press_hit_)) press_hit_ = c;
      break;
    case JointType::kSpherical:
    case JointType::kFixed:
      break;
  }
}

void JointDrag::drag_to(const Skeleton& skeleton, const Pose& pose, const OrbitCamera& camera,
                        const Viewport& viewport, const Vec2& pixel, std::vector<double>& q) {
  const int first = skeleton.dof_offset(joint_);
  const Ray ray = pixel_ray(camera, viewport, pixel);
  const Vec2 step = pixel - last_;
  last_ = pixel;
  if (arc_) {
    // the dial: the angle swept about the axis since the last point, unwrapped
    Vec3 hit;
    if (intersect_plane(ray, arc_center_, arc_axis_, hit) && norm(hit - arc_center_) > 0.0) {
      const Vec3 u0 = arc_from_ - arc_center_, u1 = hit - arc_center_;
      turned_ += std::atan2(dot(arc_axis_, cross(u0, u1)), dot(u0, u1));
      arc_from_ = hit;
    }
    q[dof_] = q0_[static_cast<std::size_t>(dof_ - first)] + turned_;
    clamp_to_limits(skeleton, q);
    return;
  }
  switch (skeleton.joint_type(joint_)) {
    case JointType::kRevolute:
      q[first] = q0_[0] + kRadiansPerPixel * dot(pixel - press_, tangent_);
      break;
    case JointType::kPrismatic: {
      double s = 0.0;
      if (norm(slide_axis_) > 0.0 && nearest_on_line(slide_origin_, slide_axis_, ray, s)) {
        q[first] = q0_[0] + (s - slide_s0_);
      } else {
        // the axis points at the eye: up the screen slides it the positive way
        const Projection at = world_to_pixel(camera, viewport, slide_origin_);
        q[first] = q0_[0] - (pixel.y - press_.y) *
                                world_per_pixel(camera, viewport, at.in_front ? at.depth : 1.0);
      }
      break;
    }
    case JointType::kSpherical: {
      // the trackball, a step at a time in the world
      const double pixels = glm::length(step);
      if (pixels <= 0.0) return;
      const Vec3 w = (step.x * camera.up() + step.y * camera.right()) / pixels;
      const Mat3 parent = parent_rotation(skeleton, pose, joint_);
      const Mat3 body = exp_so3(Vec3(q[first], q[first + 1], q[first + 2]));
      const Mat3 turned = glm::transpose(parent) *
                          rotation_about_axis(w, kRadiansPerPixel * pixels) * parent * body;
      const Vec3 r = log_so3(turned);
      for (int a = 0; a < 3; ++a) q[first + a] = r[a];
      break;
    }
    case JointType::kFree: {
      // the body under the cursor in the view plane through the joint (the parent's frame)
      Vec3 hit;
      if (!intersect_plane(ray, press_hit_, camera.forward(), hit)) return;
      const Vec3 moved =
          glm::transpose(parent_rotation(skeleton, pose, joint_)) * (hit - press_hit_);
      for (int a = 0; a < 3; ++a) q[first + a] = q0_[static_cast<std::size_t>(a)] + moved[a];
      break;
    }
    case JointType::kFixed:
      return;
  }
  clamp_to_limits(skeleton, q);
}

}  // namespace marionette
