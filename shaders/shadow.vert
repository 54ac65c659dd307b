#version 330 core
// A primitive flattened onto the floor along a light direction (a planar shadow), seen from above
// into the shadow map: p' = p - p.z * slope, where slope is the light's xy offset per metre of
// height. Instanced: each shape comes kPasses times in a row, once per light direction, and the
// direction's channel of the map gets its coverage.
layout(location = 0) in vec3 a_position;
layout(location = 2) in mat4 i_world_from_mesh;  // locations 2 to 5

const int kPasses = 4;  // kShadowPasses in src/render/renderer.cpp: one per RGBA channel
uniform mat4 u_map_from_world;  // floor xy -> the map's -1..1
uniform vec2 u_slopes[kPasses];

flat out vec4 v_channel;

void main() {
  int pass = gl_InstanceID % kPasses;
  vec3 p = (i_world_from_mesh * vec4(a_position, 1.0)).xyz;
  vec2 flat_p = p.xy - max(p.z, 0.0) * u_slopes[pass];
  v_channel = vec4(equal(ivec4(pass), ivec4(0, 1, 2, 3)));
  gl_Position = u_map_from_world * vec4(flat_p, 0.0, 1.0);
}
