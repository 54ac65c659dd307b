// The shadow pass: the character's shadow map (its shapes, splats and skin flattened onto the
// floor from a few light directions) and the floor shadows the map and a soft contact shadow cast
// onto the target's floor.
#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "renderer_impl.hpp"

namespace marionette::render {
namespace {

// The shadow on the floor: the shapes flattened onto z = 0 along four light directions spread over
// a small disc (radius in units of the light's height), one per channel of a small texture, which
// the floor samples (bilinear) and averages: a soft penumbra that widens away from contact, at a
// fill cost of a few thousand texels instead of the screen.
constexpr int kShadowMapSize = 256;  // texels per side
constexpr int kShadowPasses = 4;     // one per RGBA channel; kPasses in shaders/shadow.vert
constexpr double kShadowSpread = 0.10;
constexpr float kShadowOpacity = 0.34f;
constexpr float kBlobStrength = 0.35f;  // darkening of the soft contact shadow at its centre
// the contact shadow is drawn out to this many of its radii, where it darkens by
// kBlobStrength * exp(-2.5 * 1.5^2) = 0.1% (a third of a level of 255)
constexpr double kBlobReach = 1.5;

// Whether any link has a shape.
bool has_shapes(const Skeleton& skeleton) {
  for (int i = 0; i < skeleton.link_count(); ++i)
    if (!skeleton.link(i).shapes.empty()) return true;
  return false;
}

}  // namespace

bool Renderer::Impl::create_shadow_map() {
  GL_CHECK(glGenTextures(1, &shadow_map));
  GL_CHECK(glBindTexture(GL_TEXTURE_2D, shadow_map));
  GL_CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kShadowMapSize, kShadowMapSize, 0, GL_RGBA,
                        GL_UNSIGNED_BYTE, nullptr));
  GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
  GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR));
  GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE));
  GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE));
  GL_CHECK(glBindTexture(GL_TEXTURE_2D, 0));
  GL_CHECK(glGenFramebuffers(1, &shadow_fbo));
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo));
  GL_CHECK(
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, shadow_map, 0));
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) return false;
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, 0));
  return true;
}

FloorShadow Renderer::Impl::draw_shadow_map(const Frame& frame, const Aabb& bounds) {
  const Scene& scene = frame.scene;
  const double size = frame.size;
  // the shadow map: the shapes flattened from four light directions, on a square of floor
  // around the character and where its shadow falls
  const Vec3 c = bounds.center();
  const Vec3 half = 0.5 * (bounds.hi - bounds.lo);
  const double reach =
      std::max(bounds.hi.z, 0.0) * (glm::length(frame.shadow_slope) + kShadowSpread);
  const double map_half = std::max(half.x, half.y) + reach + 0.05 * size;
  glm::dmat4 map_from_world(1.0);
  map_from_world[0][0] = map_from_world[1][1] = 1.0 / map_half;
  map_from_world[3][0] = -c.x / map_half;
  map_from_world[3][1] = -c.y / map_half;
  map_from_world[2][2] = 0.0;
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo));
  GL_CHECK(glViewport(0, 0, kShadowMapSize, kShadowMapSize));
  GL_CHECK(glClearColor(0, 0, 0, 0));
  GL_CHECK(glClear(GL_COLOR_BUFFER_BIT));
  const glm::mat4 mf = to_float(map_from_world);
  // a Vogel disc of directions (even coverage for any number of passes), one per channel, all
  // drawn at once: each shape instanced once per direction, the channels blended with GL_MAX
  float slopes[2 * kShadowPasses];
  for (int k = 0; k < kShadowPasses; ++k) {
    const double radius = kShadowSpread * std::sqrt((k + 0.5) / kShadowPasses);
    const double angle = k * 2.39996322972865332;  // the golden angle, radians
    slopes[2 * k] = float(frame.shadow_slope.x + radius * std::cos(angle));
    slopes[2 * k + 1] = float(frame.shadow_slope.y + radius * std::sin(angle));
  }
  GL_CHECK(glEnable(GL_BLEND));
  GL_CHECK(glBlendEquation(GL_MAX));
  GL_CHECK(glBlendFunc(GL_ONE, GL_ONE));
  // the shapes' shadows; a skin made from the link shapes casts theirs (its smooth union of them,
  // flattened and blurred, is the same shadow), which costs a few hundred primitives where the
  // skin's own would cost its tens of thousands of triangles four times over (on llvmpipe, 75
  // of the skinned hand's 200 ms frame); a skin without shapes casts its own
  const bool own_skin_shadow = frame.skinned && !has_shapes(*scene.skeleton);
  const bool with_shapes = !own_skin_shadow || frame.shapes;
  if (with_shapes) shapes->collect(scene, /*lit=*/false, own_skin_shadow ? scene.skin : nullptr);
  for (const Program* sh :
       {own_skin_shadow ? &skin_shadow : nullptr, with_shapes ? &shadow : nullptr,
        with_shapes ? &shadow_splat : nullptr}) {
    if (!sh) continue;
    GL_CHECK(glUseProgram(sh->id()));
    GL_CHECK(glUniformMatrix4fv(sh->uniform("u_map_from_world"), 1, GL_FALSE, glm::value_ptr(mf)));
    GL_CHECK(glUniform2fv(sh->uniform("u_slopes"), kShadowPasses, slopes));
    if (sh == &skin_shadow)
      skin_drawn->draw(kShadowPasses);
    else if (sh == &shadow)
      shapes->draw(kShadowPasses);
    else
      shapes->draw_splats(kShadowPasses);
  }
  GL_CHECK(glBlendEquation(GL_FUNC_ADD));
  GL_CHECK(glDisable(GL_BLEND));
  GL_CHECK(glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE));

  // the shadows the composite multiplies onto the floor: the map's and a soft contact shadow
  // under the character, fading with the contact as it rises off the floor
  const double blob_min = 0.08 * size;
  const Vec2 blob(std::max(half.x, blob_min) * 1.3, std::max(half.y, blob_min) * 1.3);
  const float lift = float(std::clamp(bounds.lo.z / (0.5 * size), 0.0, 1.0));
  return {Vec2(c.x, c.y),
          blob,
          Vec2(c.x - map_half, c.y - map_half),
          std::max({map_half, kBlobReach * blob.x, kBlobReach * blob.y}),
          2.0 * map_half,
          kBlobStrength * (1.0f - lift)};
}

void Renderer::Impl::draw_floor_shadows(const Frame& frame, const FloorShadow& shadow) {
  const double size = frame.size;
  const Vec3& root = frame.root;
  GL_CHECK(glEnable(GL_BLEND));
  GL_CHECK(glBlendFunc(GL_ZERO, GL_SRC_COLOR));
  // the fade's program only where the square reaches the floor's fading edge (its farthest
  // point is a corner): elsewhere the fade is exactly 0, and computing it per pixel would cost
  // a fifth of the pass
  const Vec2 from_floor = glm::abs(shadow.center - Vec2(root.x, root.y)) + shadow.half_size;
  const bool fades = glm::length(from_floor) > kFloorFadeFrom * kFloorHalfSize * size;
  const Program& fs = fades ? floor_shadow_fade : floor_shadow;
  GL_CHECK(glUseProgram(fs.id()));
  if (fades) GL_CHECK(glUniform1f(fs.uniform("u_fade_from"), kFloorFadeFrom));
  GL_CHECK(glUniformMatrix4fv(fs.uniform("u_view_projection"), 1, GL_FALSE,
                              glm::value_ptr(frame.view_projection_f)));
  GL_CHECK(glUniform2f(fs.uniform("u_center"), float(shadow.center.x), float(shadow.center.y)));
  GL_CHECK(glUniform1f(fs.uniform("u_half_size"), float(shadow.half_size)));
  GL_CHECK(glUniform2f(fs.uniform("u_floor_center"), float(root.x), float(root.y)));
  GL_CHECK(glUniform1f(fs.uniform("u_floor_half_size"), float(kFloorHalfSize * size)));
  GL_CHECK(glUniform2f(fs.uniform("u_blob_radius"), float(shadow.blob.x), float(shadow.blob.y)));
  GL_CHECK(glUniform1f(fs.uniform("u_blob_strength"), shadow.blob_strength));
  GL_CHECK(glUniform2f(fs.uniform("u_map_origin"), float(shadow.map_origin.x),
                       float(shadow.map_origin.y)));
  GL_CHECK(glUniform1f(fs.uniform("u_map_size"), float(shadow.map_size)));
  GL_CHECK(glUniform1f(fs.uniform("u_shadow_opacity"), kShadowOpacity));
  GL_CHECK(glUniform1i(fs.uniform("u_shadow_map"), 0));  // unit 0, active since the copy
  GL_CHECK(glBindTexture(GL_TEXTURE_2D, shadow_map));
  draw_outside_cover(frame, [&] { floor_quad.draw(); });
  GL_CHECK(glBindTexture(GL_TEXTURE_2D, 0));
  GL_CHECK(glDisable(GL_BLEND));
}

}  // namespace marionette::render
