#version 330 core
// A vertical gradient, lighter at the top, with a faint vignette. floor.frag fades into the same
// colours (keep the two in step).
in vec2 v_uv;

uniform vec3 u_top;     // sRGB
uniform vec3 u_bottom;  // sRGB

out vec4 frag_color;

void main() {
  vec3 c = mix(u_bottom, u_top, smoothstep(0.0, 1.0, v_uv.y));
  vec2 d = v_uv - 0.5;
  frag_color = vec4(c * (1.0 - 0.25 * dot(d, d)), 1.0);
}
