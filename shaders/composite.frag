#version 330 core
// The character's image over the frame, premultiplied, for blending with (1, 1 - source alpha),
// drawn in its rectangle only (the image is that large): its 4 samples (Renderer::kWantedSamples)
// resolved here, their mean. The count is written out: llvmpipe neither unrolls a loop whose
// bound is a uniform nor skips the untaken side of a branch (composite_single.frag has the
// renderer's fallback without multisampling).
uniform sampler2DMS u_character;
uniform ivec2 u_origin;  // the pixel the character's image starts at

out vec4 frag_color;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy) - u_origin;
  frag_color = 0.25 * (texelFetch(u_character, pixel, 0) + texelFetch(u_character, pixel, 1) +
                       texelFetch(u_character, pixel, 2) + texelFetch(u_character, pixel, 3));
}
