#version 330 core
// The shadows' factor, fading out with the floor toward its edge (as floor.frag fades).
#include "floor_shadow.glsl"

in vec2 v_floor;

uniform float u_fade_from;  // the fade's start, in floor half sizes from its centre

out vec4 frag_color;

void main() {
  float fade = smoothstep(u_fade_from, 1.0, length(v_floor));
  frag_color = vec4(vec3(mix(shadow_factor(), 1.0, fade)), 1.0);
}
