#version 330 core
// The skin's lighting: lighting.glsl's, with the colour and the highlight per vertex from
// skin.vert.
in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;       // sRGB, 0..1
in float v_highlight;  // 0..1

out vec4 frag_color;

#include "lighting.glsl"

void main() {
  frag_color = vec4(shade(v_world, normalize(v_normal), pow(v_color, vec3(2.2)), v_highlight), 1.0);
}
