#version 330 core
// Linear blend skinning (the assignment's eq. 4): p' = sum_b w_b T_b p over a vertex's four
// bones, T_b = world_from_body_b(pose) * inverse(world_from_body_b(rest)), from a uniform block.
// Normals go through the cofactor of the blended 3x3 matrix (its inverse transpose up to scale),
// so they stay perpendicular to the deformed surface. The CPU reference is skin_vertices() in
// src/core/skin_deform.cpp; skin_shadow.vert repeats the blend for the shadow pass.
layout(location = 0) in vec3 a_position;  // rest pose, world
layout(location = 1) in vec3 a_normal;    // rest pose, world, unit
layout(location = 2) in vec3 a_color;     // sRGB, 0..1
layout(location = 3) in uvec4 a_bones;    // link indices
layout(location = 4) in vec4 a_weights;   // >= 0, sum 1

const int kMaxBones = 256;  // kMaxSkinBones in include/marionette/skin.hpp
layout(std140) uniform Bones {
  mat4 u_bones[kMaxBones];
};
uniform mat4 u_view_projection;
uniform int u_highlight_bone;  // the link under the cursor, -1 for none

out vec3 v_world;
out vec3 v_normal;
out vec3 v_color;  // linear RGB
out float v_highlight;

void main() {
  mat4 m = a_weights.x * u_bones[a_bones.x] + a_weights.y * u_bones[a_bones.y] +
           a_weights.z * u_bones[a_bones.z] + a_weights.w * u_bones[a_bones.w];
  vec4 world = m * vec4(a_position, 1.0);
  mat3 r = mat3(m);
  mat3 cofactor = mat3(cross(r[1], r[2]), cross(r[2], r[0]), cross(r[0], r[1]));
  v_world = world.xyz;
  v_normal = normalize(cofactor * a_normal);
  v_color = pow(a_color, vec3(2.2));  // per vertex: llvmpipe pays for pow per pixel
  // lifted toward white as much as the hovered link owns the vertex
  v_highlight = dot(a_weights, vec4(equal(ivec4(a_bones), ivec4(u_highlight_bone))));
  gl_Position = u_view_projection * world;
}
