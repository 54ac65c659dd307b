#version 330 core
// composite.frag for a character's image of one sample (the context had no 4x multisampling).
uniform sampler2D u_character;
uniform ivec2 u_origin;  // the pixel the character's image starts at

out vec4 frag_color;

void main() {
  frag_color = texelFetch(u_character, ivec2(gl_FragCoord.xy) - u_origin, 0);
}
