#version 330 core
// The composite's quads: the tiles of the character's rectangle that hold something, in GL's
// bottom-up pixels.
layout(location = 0) in vec2 a_pixel;

uniform vec2 u_viewport;  // pixels

void main() {
  gl_Position = vec4(a_pixel / u_viewport * 2.0 - 1.0, 0.0, 1.0);
}
