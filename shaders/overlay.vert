#version 330 core
// Screen-space markers (joints, pins, the centre of mass) and lines, in pixels from the top-left
// corner, each vertex carrying the depth of the point it marks.
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in vec2 a_local;   // pixels from the marker's centre (across, for lines)
layout(location = 2) in float a_depth;  // normalised device depth, -1..1
layout(location = 3) in vec4 a_color;
layout(location = 4) in vec4 a_shape;   // radius, ring thickness (0: filled), outline, kind

uniform vec2 u_viewport;  // pixels

out vec2 v_local;
out vec4 v_color;
out vec4 v_shape;

void main() {
  v_local = a_local;
  v_color = a_color;
  v_shape = a_shape;
  vec2 ndc = vec2(a_pixel.x / u_viewport.x * 2.0 - 1.0, 1.0 - a_pixel.y / u_viewport.y * 2.0);
  gl_Position = vec4(ndc, a_depth, 1.0);
}
