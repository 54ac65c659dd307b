// The environment pass: the background gradient and the floor grid, drawn into their own
// viewport-sized target only when the view changes, and copied into the target framebuffer every
// frame (the large floor is what a software rasteriser would pay for again and again).
#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "renderer_impl.hpp"

namespace marionette::render {
namespace {

// --- look (colours are sRGB) ---
const glm::vec3 kBackgroundTop(0.45, 0.49, 0.55);
const glm::vec3 kBackgroundBottom(0.16, 0.17, 0.20);
const glm::vec3 kFloorColor(0.27, 0.285, 0.31);
const glm::vec3 kGridColor(0.60, 0.63, 0.68);

// 10^k nearest below x: the grid's major spacing for a character of size x.
double decade_below(double x) {
  return std::pow(10.0, std::floor(std::log10(std::max(x, 1e-6))));
}

}  // namespace

void Renderer::Impl::draw_environment(const Frame& frame) {
  const OrbitCamera& cam = frame.scene.camera;
  const int w = frame.width, h = frame.height;
  const bool posed = frame.posed;
  const EnvironmentKey key{
      {cam.yaw, cam.pitch, cam.distance, cam.target.x, cam.target.y, cam.target.z, cam.fov_y,
       cam.shift.x, cam.shift.y},
      {w, h},
      {posed ? frame.root.x : 0.0, posed ? frame.root.y : 0.0, posed ? frame.size : 0.0}};
  if (targets.env_valid && key == env_key) return;
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, targets.env_fbo));
  GL_CHECK(glViewport(0, 0, w, h));
  GL_CHECK(glUseProgram(background.id()));
  GL_CHECK(glUniform3fv(background.uniform("u_top"), 1, glm::value_ptr(kBackgroundTop)));
  GL_CHECK(glUniform3fv(background.uniform("u_bottom"), 1, glm::value_ptr(kBackgroundBottom)));
  GL_CHECK(glBindVertexArray(empty_vao));
  GL_CHECK(glDrawArrays(GL_TRIANGLES, 0, 3));
  if (posed) {
    const Program& fl = floor;
    GL_CHECK(glUseProgram(fl.id()));
    GL_CHECK(glUniformMatrix4fv(fl.uniform("u_view_projection"), 1, GL_FALSE,
                                glm::value_ptr(frame.view_projection_f)));
    GL_CHECK(glUniform2f(fl.uniform("u_viewport"), float(w), float(h)));
    GL_CHECK(glUniform3fv(fl.uniform("u_top"), 1, glm::value_ptr(kBackgroundTop)));
    GL_CHECK(glUniform3fv(fl.uniform("u_bottom"), 1, glm::value_ptr(kBackgroundBottom)));
    GL_CHECK(glUniform2f(fl.uniform("u_center"), float(frame.root.x), float(frame.root.y)));
    GL_CHECK(glUniform1f(fl.uniform("u_half_size"), float(kFloorHalfSize * frame.size)));
    GL_CHECK(glUniform1f(fl.uniform("u_minor"), float(decade_below(frame.size) / 10.0)));
    GL_CHECK(glUniform3fv(fl.uniform("u_floor_color"), 1, glm::value_ptr(kFloorColor)));
    GL_CHECK(glUniform3fv(fl.uniform("u_line_color"), 1, glm::value_ptr(kGridColor)));
    GL_CHECK(glUniform1f(fl.uniform("u_fade_from"), kFloorFadeFrom));
    floor_quad.draw();
  }
  env_key = key;
  targets.env_valid = true;
}

void Renderer::Impl::copy_environment(const Frame& frame) {
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, frame.target_framebuffer));
  GL_CHECK(glViewport(0, 0, frame.width, frame.height));
  GL_CHECK(glBindVertexArray(empty_vao));
  GL_CHECK(glActiveTexture(GL_TEXTURE0));
  GL_CHECK(glUseProgram(copy.id()));
  GL_CHECK(glUniform1i(copy.uniform("u_image"), 0));
  GL_CHECK(glBindTexture(GL_TEXTURE_2D, targets.env_color));
  draw_outside_cover(frame, [] { GL_CHECK(glDrawArrays(GL_TRIANGLES, 0, 3)); });
  GL_CHECK(glBindTexture(GL_TEXTURE_2D, 0));
}

}  // namespace marionette::render
