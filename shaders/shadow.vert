#version 330 core
// A primitive flattened onto the floor along a light direction (a planar shadow), seen from above
// into the shadow map: p' = p - p.z * slope, where slope is the light's xy offset per metre of
// height.
layout(location = 0) in vec3 a_position;

uniform mat4 u_world_from_mesh;
uniform mat4 u_map_from_world;  // floor xy -> the map's -1..1
uniform vec2 u_slope;

void main() {
  vec3 p = (u_world_from_mesh * vec4(a_position, 1.0)).xyz;
  vec2 flat_p = p.xy - max(p.z, 0.0) * u_slope;
  gl_Position = u_map_from_world * vec4(flat_p, 0.0, 1.0);
}
