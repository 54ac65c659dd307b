#version 330 core
// A sphere's or capsule's shadow in the shadow map as one quad: its segment's ends flattened onto
// the floor along the light (p' = p - p.z * slope, as shadow.vert flattens meshes), and the quad
// around the stadium of the shape's radius about them (a sphere: a disc). The flattening slants
// a sphere's outline into an ellipse only a few per cent longer than the disc, which the map's
// blur hides. Instanced kPasses times per shape, once per light direction.
layout(location = 2) in mat4 i_world_from_shape;  // locations 2 to 5
layout(location = 6) in vec4 i_shape;             // radius, radius, half the segment, 1

const int kPasses = 4;  // kShadowPasses in src/render/renderer.cpp: one per RGBA channel
uniform mat4 u_map_from_world;  // floor xy -> the map's -1..1
uniform vec2 u_slopes[kPasses];

out vec2 v_local;            // the floor point along and across the flattened segment, from its middle
flat out vec2 v_stadium;     // half the segment's length, the radius squared
flat out vec4 v_channel;

const vec2 kCorners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1),
                                 vec2(-1, 1));

void main() {
  int pass = gl_InstanceID % kPasses;
  vec2 slope = u_slopes[pass];
  float r = i_shape.x, l = i_shape.z;
  vec3 a3 = (i_world_from_shape * vec4(0.0, 0.0, -l, 1.0)).xyz;
  vec3 b3 = (i_world_from_shape * vec4(0.0, 0.0, l, 1.0)).xyz;
  vec2 a = a3.xy - max(a3.z, 0.0) * slope, b = b3.xy - max(b3.z, 0.0) * slope;
  vec2 d = b - a;
  float len = length(d);
  vec2 u = len > 1e-9 ? d / len : vec2(1.0, 0.0);
  vec2 n = vec2(-u.y, u.x);
  vec2 c = kCorners[gl_VertexID];
  v_local = vec2(c.x * (0.5 * len + r), c.y * r);
  v_stadium = vec2(0.5 * len, r * r);
  v_channel = vec4(equal(ivec4(pass), ivec4(0, 1, 2, 3)));
  vec2 floor_point = 0.5 * (a + b) + u * v_local.x + n * v_local.y;
  gl_Position = u_map_from_world * vec4(floor_point, 0.0, 1.0);
}
