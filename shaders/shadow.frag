#version 330 core
// Coverage: the pass's colour mask picks the channel (one light direction per channel).
out vec4 frag_color;

void main() {
  frag_color = vec4(1.0);
}
