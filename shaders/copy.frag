#version 330 core
// A copy of an image the size of the target, pixel for pixel (nearest texels at the pixel
// centres): the environment onto the frame.
in vec2 v_uv;

uniform sampler2D u_image;

out vec4 frag_color;

void main() {
  frag_color = texture(u_image, v_uv);
}
