#version 330 core
// The skin's lighting: lighting.glsl's, with the colour and the highlight per vertex from
// skin.vert.
in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;       // linear RGB (skin.vert converts the vertex colours)
in float v_highlight;  // 0..1

out vec4 frag_color;

#include "lighting.glsl"

void main() {
  frag_color = vec4(shade(v_world, normalize(v_normal), v_color, v_highlight), 1.0);
}
