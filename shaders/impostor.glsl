// What capsule.frag and ellipsoid.frag share (each includes it after lighting.glsl): the ray of
// a pixel in the shape's frame, and the end of every ray cast: the edge anti-aliased by coverage
// (the ray's closest approach to the surface, in pixels, becomes alpha, which the multisampled
// target turns into a sample mask: GL_SAMPLE_ALPHA_TO_COVERAGE; rays that pass within half a
// pixel of the shape shade the surface point nearest them), the depth of the surface point, and
// its light. One shape kind per program: llvmpipe runs both sides of a branch.
in vec3 v_shape;
flat in vec3 v_eye;
flat in vec4 v_kind;
flat in vec4 v_color;
flat in mat4 v_world_from_shape;
flat in float v_order;

uniform mat4 u_view_projection;
uniform float u_pixel_angle;  // the width of a pixel at unit distance from the eye
uniform int u_samples;        // of the target; 0: no coverage to give, the edge is a hard one

out vec4 frag_color;

// Coincident surfaces (the end spheres of two links meeting at a joint) would fight per pixel, their
// depths computed in different frames; each instance is biased nearer than the one before by a
// couple of steps of a 24-bit depth buffer, so the later one wins throughout, as it does for meshes.
const float kOrderBias = 1.0 / 8388608.0;  // 2^-23

// The pixel's ray from the eye, shape frame, unit direction.
void pixel_ray(out vec3 origin, out vec3 direction) {
  origin = v_eye;
  direction = normalize(v_shape - v_eye);
}

// Drops rays that pass a pixel or more off the shape: nothing to shade. gap: the ray's closest
// approach to the surface, metres; along: the distance along the ray to it.
void discard_if_off(float gap, float along) {
  if (gap > along * u_pixel_angle) discard;
}

// Writes the pixel: the surface point p with unit normal n (shape frame).
void finish(vec3 p, vec3 n, float gap, float along) {
  float coverage = clamp(0.5 - gap / (max(along, 1e-6) * u_pixel_angle), 0.0, 1.0);
  if (u_samples == 0) coverage = step(0.5, coverage);
  if (coverage <= 0.0) discard;
  vec4 world = v_world_from_shape * vec4(p, 1.0);
  vec4 clip = u_view_projection * world;
  float depth = clip.z / clip.w;
  if (depth < -1.0) discard;  // nearer than the near plane, as a mesh would be clipped
  gl_FragDepth = 0.5 * depth + 0.5 - v_order * kOrderBias;
  vec3 normal = mat3(v_world_from_shape) * n;
  frag_color = vec4(shade(world.xyz, normal, v_color.rgb, v_color.a), coverage);
}
