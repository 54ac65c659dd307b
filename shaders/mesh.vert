#version 330 core
// Lit link primitives: a unit mesh (cube, sphere or cylinder) placed by world_from_mesh, which is
// world_from_shape times the primitive's scale. Normals go through the inverse transpose.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_view_projection;
uniform mat4 u_world_from_mesh;
uniform mat3 u_normal_matrix;

out vec3 v_world;
out vec3 v_normal;

void main() {
  vec4 world = u_world_from_mesh * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_view_projection * world;
}
