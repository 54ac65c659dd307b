#version 330 core
// The shadows' factor where the floor does not fade (the square lies within u_fade_from of its
// centre; the renderer picks this program then, and floor_shadow_fade.frag otherwise).
#include "floor_shadow.glsl"

out vec4 frag_color;

void main() {
  frag_color = vec4(vec3(shadow_factor()), 1.0);
}
