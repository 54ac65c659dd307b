#version 330 core
// A square of floor (z = 0) around the character, where its shadows fall.
layout(location = 0) in vec2 a_corner;  // -1..1

uniform mat4 u_view_projection;
uniform vec2 u_center;      // world xy
uniform float u_half_size;  // metres

out vec2 v_floor;  // world xy

void main() {
  v_floor = u_center + a_corner * u_half_size;
  gl_Position = u_view_projection * vec4(v_floor, 0.0, 1.0);
}
