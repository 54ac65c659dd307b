// Picking: which link a ray (from the camera through a pixel) hits first, and where on its body.
//
// Pure math against the link primitives in world space, no GL readback. Each shape is tested in
// its own frame (world_from_shape = world_from_body * body_from_shape, a rigid motion, so ray
// distances are the same in both frames): boxes by slabs, spheres and ellipsoids as quadrics
// (an ellipsoid is a unit sphere after scaling by 1 / semi-axes), cylinders as an infinite
// cylinder about z clipped to |z| <= h plus the two end discs, capsules as the clipped cylinder
// plus the spheres on its two ends. A ray that starts inside a shape hits it where it leaves.
#pragma once

#include <optional>

#include "marionette/kinematics/pose.hpp"
#include "marionette/view/camera.hpp"

namespace marionette {

// The first surface crossing of a ray (given in the shape's frame, unit direction) with a
// primitive centred on that frame's origin (see Shape::half_size): the ray parameter t >= 0, or
// nullopt for a miss.
std::optional<double> intersect_shape(const Ray& ray_shape, ShapeType type, const Vec3& half_size);

struct PickHit {
  int link = -1;          // -1: nothing was hit
  int shape = -1;         // index into skeleton.link(link).shapes
  double distance = 0.0;  // along the ray, metres
  Vec3 p_world{0.0};
  Vec3 p_body{0.0};  // the same point in the link's body frame, e.g. for an IK pin

  bool hit() const { return link >= 0; }
};

// The nearest hit of `ray_world` over every shape of every link at `pose` (forward kinematics
// current). link = -1 if the ray misses them all.
PickHit pick(const Skeleton& skeleton, const Pose& pose, const Ray& ray_world);

// pick() for the ray through a pixel.
PickHit pick_pixel(const Skeleton& skeleton, const Pose& pose, const OrbitCamera& camera,
                   const Viewport& viewport, const Vec2& pixel);

}  // namespace marionette
