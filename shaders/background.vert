#version 330 core
// A triangle covering the viewport at the far plane (from gl_VertexID alone, no vertex buffer).
// It is drawn after the floor and the character with the depth test on, so only pixels that
// nothing else covered run the fragment shader.
out vec2 v_uv;

void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  v_uv = p;
  gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
}
