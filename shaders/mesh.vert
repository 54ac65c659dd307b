#version 330 core
// Lit link primitives, instanced: a unit mesh (cube, sphere or cylinder) placed by each instance's
// world_from_mesh, which is world_from_shape times the primitive's scale. Normals go through the
// inverse transpose (the instance's normal matrix).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in mat4 i_world_from_mesh;  // locations 2 to 5
layout(location = 6) in mat3 i_normal_matrix;    // locations 6 to 8
layout(location = 9) in vec4 i_color;            // linear RGB, highlight (0..1)

uniform mat4 u_view_projection;

out vec3 v_world;
out vec3 v_normal;
flat out vec4 v_color;

void main() {
  vec4 world = i_world_from_mesh * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = i_normal_matrix * a_normal;
  v_color = i_color;
  gl_Position = u_view_projection * world;
}
