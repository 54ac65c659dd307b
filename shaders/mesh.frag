#version 330 core
// Lit link primitives (boxes, cylinders, and spheres and capsules where ray casting is off):
// lighting.glsl's, with the shape's colour (linear) and highlight per instance.
in vec3 v_world;
in vec3 v_normal;
flat in vec4 v_color;  // linear RGB; alpha 0..1: the link under the cursor is lifted toward white

out vec4 frag_color;

#include "lighting.glsl"

void main() {
  frag_color = vec4(shade(v_world, normalize(v_normal), v_color.rgb, v_color.a), 1.0);
}
