#version 330 core
// The resolved character, premultiplied by its coverage, pixel for pixel.
uniform sampler2D u_image;

out vec4 frag_color;

void main() {
  frag_color = texelFetch(u_image, ivec2(gl_FragCoord.xy), 0);
}
