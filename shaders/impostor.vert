#version 330 core
// Spheres, ellipsoids and capsules, ray cast (capsule.frag, ellipsoid.frag) inside a box around
// each: the box is the unit cube scaled to the shape's extent and placed by the shape's rigid
// frame, and only its far faces are drawn (front faces culled), so every pixel the box covers is
// shaded once, even with the eye inside the box.
layout(location = 0) in vec3 a_position;          // a corner of the unit cube
layout(location = 2) in mat4 i_world_from_shape;  // locations 2 to 5, rigid
layout(location = 6) in vec4 i_shape;  // ellipsoid: semi-axes, 0; capsule: radius, radius,
                                       // half the segment, 1
layout(location = 7) in vec4 i_color;  // linear RGB, highlight (0..1)

uniform mat4 u_view_projection;
uniform vec3 u_eye;  // world

out vec3 v_shape;          // this point of the box, shape frame
flat out vec3 v_eye;       // the eye, shape frame
flat out vec4 v_kind;      // i_shape
flat out vec4 v_color;
flat out mat4 v_world_from_shape;
flat out float v_order;  // the instance's place in the draw, for impostor.glsl's depth bias

void main() {
  bool capsule = i_shape.w > 0.5;
  vec3 extent = capsule ? vec3(i_shape.x, i_shape.x, i_shape.z + i_shape.x) : i_shape.xyz;
  v_shape = a_position * extent;
  mat3 rotation = mat3(i_world_from_shape);
  v_eye = transpose(rotation) * (u_eye - i_world_from_shape[3].xyz);
  v_kind = i_shape;
  v_color = i_color;
  v_world_from_shape = i_world_from_shape;
  v_order = float(gl_InstanceID);
  gl_Position = u_view_projection * (i_world_from_shape * vec4(v_shape, 1.0));
}
