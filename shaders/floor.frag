#version 330 core
// The floor, opaque: anti-aliased grid lines (minor and major spacing, the x and y axes tinted);
// toward its edge it fades into the background's colours (as background.frag computes them), so
// nothing needs blending. The character's shadows are multiplied on later (floor_shadow.frag).
in vec2 v_floor;

uniform vec2 u_viewport;     // pixels
uniform vec3 u_top;          // background, sRGB
uniform vec3 u_bottom;
uniform vec2 u_center;       // world xy of the floor's centre
uniform float u_half_size;   // metres
uniform float u_minor;       // grid spacing, metres; the major spacing is 10 times it
uniform vec3 u_floor_color;  // sRGB
uniform vec3 u_line_color;   // sRGB
uniform float u_fade_from;   // where it starts fading, in half sizes from its centre

out vec4 frag_color;

// Coverage of grid lines `width` pixels wide at integer coordinates, given the coordinates'
// change per pixel; lines thinner than a pixel's footprint fade instead of shimmering.
float lines(vec2 coord, vec2 per_pixel, float width) {
  vec2 d = abs(fract(coord - 0.5) - 0.5) / per_pixel;
  float line = 1.0 - clamp(min(d.x, d.y) - 0.5 * width + 0.5, 0.0, 1.0);
  return line * (1.0 - clamp(max(per_pixel.x, per_pixel.y) * 3.0 - 0.5, 0.0, 1.0));
}

void main() {
  vec2 p = v_floor;
  vec2 coord = p / u_minor;
  vec2 per_pixel = max(fwidth(coord), vec2(1e-6));  // one derivative serves every line below
  vec3 c = u_floor_color;
  c = mix(c, u_line_color, 0.14 * lines(coord, per_pixel, 1.0));
  c = mix(c, u_line_color, 0.45 * lines(coord * 0.1, per_pixel * 0.1, 1.4));
  vec2 axis = 1.0 - clamp(abs(coord) / per_pixel - 0.3, 0.0, 1.0);  // 1.6 pixels wide
  c = mix(c, vec3(0.75, 0.33, 0.30), 0.55 * axis.y);  // the x axis (y = 0)
  c = mix(c, vec3(0.40, 0.65, 0.33), 0.55 * axis.x);  // the y axis (x = 0)

  vec2 uv = gl_FragCoord.xy / u_viewport;
  vec2 d = uv - 0.5;
  vec3 background = mix(u_bottom, u_top, smoothstep(0.0, 1.0, uv.y)) * (1.0 - 0.25 * dot(d, d));
  float r = length(p - u_center) / u_half_size;
  frag_color = vec4(mix(c, background, smoothstep(u_fade_from, 1.0, r)), 1.0);
}
