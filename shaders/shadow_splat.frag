#version 330 core
// The stadium of shadow_splat.vert: the points within the radius of the flattened segment get the
// pass's channel (blended with GL_MAX, as shadow.frag's).
in vec2 v_floor;
flat in vec4 v_segment;
flat in float v_radius;
flat in vec4 v_channel;

out vec4 frag_color;

void main() {
  vec2 a = v_segment.xy, ab = v_segment.zw - v_segment.xy;
  float t = clamp(dot(v_floor - a, ab) / max(dot(ab, ab), 1e-18), 0.0, 1.0);
  if (length(v_floor - (a + t * ab)) > v_radius) discard;
  frag_color = v_channel;
}
