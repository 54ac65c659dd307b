#version 330 core
// The stadium of shadow_splat.vert: the points within the radius of the flattened segment get the
// pass's channel (blended with GL_MAX, as shadow.frag's). In the segment's own coordinates, with
// no division or square root per pixel.
in vec2 v_local;
flat in vec2 v_stadium;  // half the segment's length, the radius squared
flat in vec4 v_channel;

out vec4 frag_color;

void main() {
  float along = max(abs(v_local.x) - v_stadium.x, 0.0);
  if (along * along + v_local.y * v_local.y > v_stadium.y) discard;
  frag_color = v_channel;
}
