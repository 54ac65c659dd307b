#version 330 core
// Spheres, ellipsoids and capsules ray cast (ellipsoid.frag, capsule.frag) in a screen rectangle
// that holds their outline, plus a pixel for the anti-aliased edge, where impostor.vert's box
// covers up to twice the outline's pixels. The outline's extent along a direction comes from
// the projected quadric (Sigg et al., "GPU-based ray-casting of quadratic surfaces", 2006): an
// ellipsoid's, or for a capsule its two end spheres' (the capsule is their convex hull), along
// its axis on screen and across it. For shapes wholly in front of the eye only (the others take
// the box: ShapeBatch sorts them). The rectangle lies in the plane through the shape's centre
// square to the view, so v_shape, interpolated across it, is a point on each pixel's ray.
layout(location = 2) in mat4 i_world_from_shape;  // locations 2 to 5, rigid
layout(location = 6) in vec4 i_shape;  // ellipsoid: semi-axes, 0; capsule: radius, radius,
                                       // half the segment, 1
layout(location = 7) in vec4 i_color;  // linear RGB, highlight (0..1)

uniform mat4 u_view_projection;
uniform vec3 u_eye;        // world
uniform vec3 u_forward;    // world: the ray through ndc (0, 0), its component along the view 1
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

// The extent [lo, hi], pixels from the screen's centre, along the unit direction d of the
// outline of the unit sphere mapped by t (clip from its homogeneous points): the lines
// d . pixel = s that touch it, (rd - s rw)^T D (rd - s rw) = 0, rd the row of d . pixel.
vec2 extent(mat4 t, vec2 d) {
  vec2 half_size = 0.5 * u_viewport;
  vec4 rd = d.x * half_size.x * vec4(t[0][0], t[1][0], t[2][0], t[3][0]) +
            d.y * half_size.y * vec4(t[0][1], t[1][1], t[2][1], t[3][1]);
  vec4 rw = vec4(t[0][3], t[1][3], t[2][3], t[3][3]);
  float ww = dual(rw, rw), dw = dual(rd, rw), dd = dual(rd, rd);
  float root = sqrt(max(dw * dw - ww * dd, 0.0));
  float a = (dw - root) / ww, b = (dw + root) / ww;
  return vec2(min(a, b), max(a, b));
}

void main() {
  bool capsule = i_shape.w > 0.5;
  mat4 clip_from_shape = u_view_projection * i_world_from_shape;
  // the ends' unit spheres (an ellipsoid: both its own), scaled and placed
  vec3 scale = capsule ? vec3(i_shape.x) : i_shape.xyz;
  float end = capsule ? i_shape.z : 0.0;
  mat4 s = mat4(vec4(scale.x, 0, 0, 0), vec4(0, scale.y, 0, 0), vec4(0, 0, scale.z, 0),
                vec4(0, 0, 0, 1));
  s[3].z = -end;
  mat4 t0 = clip_from_shape * s;
  s[3].z = end;
  mat4 t1 = clip_from_shape * s;
  // the axis on screen, and across it
  vec2 half_size = 0.5 * u_viewport;
  vec2 axis = (t1[3].xy / t1[3].w - t0[3].xy / t0[3].w) * half_size;
  float length_pixels = length(axis);
  vec2 u = length_pixels > 1e-3 ? axis / length_pixels : vec2(1.0, 0.0);
  vec2 v = vec2(-u.y, u.x);
  vec2 along = extent(t0, u), across = extent(t0, v);
  if (capsule) {
    vec2 a1 = extent(t1, u), c1 = extent(t1, v);
    along = vec2(min(along.x, a1.x), max(along.y, a1.y));
    across = vec2(min(across.x, c1.x), max(across.y, c1.y));
  }
  along += vec2(-1.0, 1.0);  // a pixel more each way
  across += vec2(-1.0, 1.0);
  vec2 k = kCorners[gl_VertexID];
  vec2 ndc = (mix(along.x, along.y, k.x) * u + mix(across.x, across.y, k.y) * v) / half_size;

  vec4 centre = clip_from_shape[3];  // clip coordinates; w is the depth along the view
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
