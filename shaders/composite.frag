#version 330 core
// The character's image over the frame, premultiplied, for blending with (1, 1 - source alpha),
// drawn in its rectangle only (the image is that large): its samples resolved here (their mean).
uniform sampler2DMS u_character_samples;  // when u_samples > 0
uniform sampler2D u_character;            // when u_samples == 0
uniform int u_samples;
uniform ivec2 u_origin;  // the pixel the character's image starts at

out vec4 frag_color;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy) - u_origin;
  vec4 c = vec4(0.0);
  if (u_samples > 0) {
    for (int s = 0; s < u_samples; ++s) c += texelFetch(u_character_samples, pixel, s);
    c /= float(u_samples);
  } else {
    c = texelFetch(u_character, pixel, 0);
  }
  frag_color = c;
}
