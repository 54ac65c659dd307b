#version 330 core
// The skin flattened onto the floor for the shadow map: skin.vert's blend of bone matrices, then
// shadow.vert's projection along the light (p' = p - p.z * slope), drawn kPasses instances, one
// per light direction.
layout(location = 0) in vec3 a_position;  // rest pose, world
layout(location = 3) in uvec4 a_bones;
layout(location = 4) in vec4 a_weights;

const int kMaxBones = 256;  // kMaxSkinBones in include/marionette/skin.hpp
layout(std140) uniform Bones {
  mat4 u_bones[kMaxBones];
};
const int kPasses = 4;  // kShadowPasses in src/render/renderer.cpp: one per RGBA channel
uniform mat4 u_map_from_world;  // floor xy -> the map's -1..1
uniform vec2 u_slopes[kPasses];

flat out vec4 v_channel;

void main() {
  mat4 m = a_weights.x * u_bones[a_bones.x] + a_weights.y * u_bones[a_bones.y] +
           a_weights.z * u_bones[a_bones.z] + a_weights.w * u_bones[a_bones.w];
  vec3 p = (m * vec4(a_position, 1.0)).xyz;
  int pass = gl_InstanceID % kPasses;
  vec2 flat_p = p.xy - max(p.z, 0.0) * u_slopes[pass];
  v_channel = vec4(equal(ivec4(pass), ivec4(0, 1, 2, 3)));
  gl_Position = u_map_from_world * vec4(flat_p, 0.0, 1.0);
}
