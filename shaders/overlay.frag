#version 330 core
// Marker shapes as signed distances in pixels, anti-aliased over one pixel:
//   kind 0  disc (thickness 0) or ring, with a dark outline
//   kind 1  line: v_local.y is the distance across it, v_shape.x its half width
//   kind 2  the centre-of-mass symbol: a disc in alternating quadrants
in vec2 v_local;
in vec4 v_color;
in vec4 v_shape;

uniform float u_alpha;  // whole-pass opacity (hidden markers are drawn fainter)

out vec4 frag_color;

const vec3 kOutline = vec3(0.05, 0.06, 0.08);

void main() {
  float radius = v_shape.x;
  float thickness = v_shape.y;
  float outline = v_shape.z;
  int kind = int(v_shape.w + 0.5);
  vec4 c = v_color;
  float d;  // signed distance to the shape's edge, pixels, negative inside
  if (kind == 1) {
    d = abs(v_local.y) - radius;
  } else {
    float r = length(v_local);
    d = thickness > 0.0 ? abs(r - radius) - 0.5 * thickness : r - radius;
    if (kind == 2 && v_local.x * v_local.y > 0.0) c.rgb = kOutline;
  }
  float inside = clamp(0.5 - d, 0.0, 1.0);
  float edge = clamp(0.5 - (d - outline), 0.0, 1.0);
  if (edge <= 0.0) discard;
  vec3 rgb = mix(kOutline, c.rgb, inside);
  float a = c.a * max(inside, 0.8 * edge);
  frag_color = vec4(rgb, a * u_alpha);
}
