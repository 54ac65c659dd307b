// URDF link frames at the interface (link_frames.hpp): one rotation per link.
#include "marionette/formats/link_frames.hpp"

#include <glm/matrix.hpp>

namespace marionette {

Mat3 body_from_frame(const Model& model, int link) {
  if (link < 0 || static_cast<std::size_t>(link) >= model.body_from_frame.size()) return Mat3(1.0);
  return model.body_from_frame[static_cast<std::size_t>(link)];
}

Vec3 body_point_from_frame(const Model& model, int link, const Vec3& p_frame) {
  return body_from_frame(model, link) * p_frame;
}

Vec3 frame_point_from_body(const Model& model, int link, const Vec3& p_body) {
  return glm::transpose(body_from_frame(model, link)) * p_body;
}

Rigid world_from_frame(const Model& model, const Pose& pose, int link) {
  return pose.world_from_body[static_cast<std::size_t>(link)] *
         Rigid{body_from_frame(model, link), Vec3(0.0)};
}

Mat3 body_rotation_for_frame(const Model& model, int link, const Mat3& world_from_frame) {
  return world_from_frame * glm::transpose(body_from_frame(model, link));
}

}  // namespace marionette
