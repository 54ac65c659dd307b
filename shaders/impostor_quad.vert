#version 330 core
// Spheres and ellipsoids ray cast (ellipsoid.frag) in the smallest screen rectangle that holds
// their outline, plus a pixel for the anti-aliased edge: the bounds of the projected quadric
// (Sigg et al., "GPU-based ray-casting of quadratic surfaces", 2006), where impostor.vert's box
// covers up to twice the outline's pixels. For shapes wholly in front of the eye only (the
// others take the box: ShapeBatch sorts them). The rectangle lies in the plane through the
// shape's centre square to the view, so v_shape, interpolated across it, is a point on each
// pixel's ray.
layout(location = 2) in mat4 i_world_from_shape;  // locations 2 to 5, rigid
layout(location = 6) in vec4 i_shape;             // semi-axes, 0
layout(location = 7) in vec4 i_color;             // linear RGB, highlight (0..1)

uniform mat4 u_view_projection;
uniform vec3 u_eye;        // world
uniform vec3 u_forward;    // unit, world: the view direction
uniform vec3 u_ray_right;  // world: the camera's right times tan(fov_y / 2) times the aspect
uniform vec3 u_ray_up;     // world: the camera's up times tan(fov_y / 2)
uniform vec2 u_viewport;   // pixels

out vec3 v_shape;          // this corner, shape frame
flat out vec3 v_eye;       // the eye, shape frame
flat out vec4 v_kind;      // i_shape
flat out vec4 v_color;
flat out mat4 v_world_from_shape;
flat out float v_order;  // the instance's place in the draw, for impostor.glsl's depth bias

const vec2 kCorners[6] = vec2[6](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1),
                                 vec2(0, 1));

// a^T D b for the dual of the unit sphere, D = diag(1, 1, 1, -1)
float dual(vec4 a, vec4 b) {
  return dot(a.xyz, b.xyz) - a.w * b.w;
}

void main() {
  // clip coordinates from the unit sphere's homogeneous points: T = VP M S; its rows x, y and w
  mat4 t = u_view_projection * i_world_from_shape *
           mat4(vec4(i_shape.x, 0, 0, 0), vec4(0, i_shape.y, 0, 0), vec4(0, 0, i_shape.z, 0),
                vec4(0, 0, 0, 1));
  vec4 rx = vec4(t[0][0], t[1][0], t[2][0], t[3][0]);
  vec4 ry = vec4(t[0][1], t[1][1], t[2][1], t[3][1]);
  vec4 rw = vec4(t[0][3], t[1][3], t[2][3], t[3][3]);
  // the plane x_ndc = X touches the quadric where (rx - X rw)^T D (rx - X rw) = 0
  float ww = dual(rw, rw);
  vec2 xy_w = vec2(dual(rx, rw), dual(ry, rw));
  vec2 xy_xy = vec2(dual(rx, rx), dual(ry, ry));
  vec2 root = sqrt(max(xy_w * xy_w - ww * xy_xy, 0.0));
  vec2 a = (xy_w - root) / ww, b = (xy_w + root) / ww;
  vec2 pixel = 2.0 / u_viewport;  // one pixel, in normalised device units
  vec2 lo = min(a, b) - pixel, hi = max(a, b) + pixel;
  vec2 ndc = mix(lo, hi, kCorners[gl_VertexID]);

  vec4 centre = t[3];  // the shape's centre, clip coordinates; its w is its depth along the view
  float depth = centre.w;
  vec3 world = u_eye + depth * (u_forward + ndc.x * u_ray_right + ndc.y * u_ray_up);
  gl_Position = vec4(ndc * depth, centre.z, depth);

  mat3 rotation = mat3(i_world_from_shape);
  v_shape = transpose(rotation) * (world - i_world_from_shape[3].xyz);
  v_eye = transpose(rotation) * (u_eye - i_world_from_shape[3].xyz);
  v_kind = i_shape;
  v_color = i_color;
  v_world_from_shape = i_world_from_shape;
  v_order = float(gl_InstanceID);
}
