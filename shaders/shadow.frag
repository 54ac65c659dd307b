#version 330 core
// Coverage, in the channel of the pass's light direction (the map is blended with GL_MAX, so
// the four directions build up in one draw).
flat in vec4 v_channel;

out vec4 frag_color;

void main() {
  frag_color = v_channel;
}
