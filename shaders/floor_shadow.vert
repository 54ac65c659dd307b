#version 330 core
// A square of floor (z = 0) around the character, where its shadows fall. Every coordinate the
// fragments need is affine in the floor's point, so it is interpolated rather than computed per
// pixel (a division per pixel costs llvmpipe more than the interpolation).
layout(location = 0) in vec2 a_corner;  // -1..1

uniform mat4 u_view_projection;
uniform vec2 u_center;            // world xy, the square's and the contact shadow's
uniform float u_half_size;        // metres
uniform vec2 u_blob_radius;       // metres, per axis
uniform vec2 u_map_origin;        // world xy of the map's corner (texture coordinate 0, 0)
uniform float u_map_size;         // metres the map spans on each side
uniform vec2 u_floor_center;      // world xy of the floor's centre
uniform float u_floor_half_size;  // metres

out vec2 v_map;    // the shadow map's texture coordinate
out vec2 v_blob;   // exp2(-|v_blob|^2) = exp(-2.5 |(p - centre) / radius|^2), the contact shadow
out vec2 v_floor;  // (p - floor's centre) / floor's half size, for the fade at its edge

const float kBlobScale = 1.8991413;  // sqrt(2.5 log2(e))

void main() {
  vec2 p = u_center + a_corner * u_half_size;
  v_map = (p - u_map_origin) / u_map_size;
  v_blob = a_corner * (u_half_size * kBlobScale) / u_blob_radius;
  v_floor = (p - u_floor_center) / u_floor_half_size;
  gl_Position = u_view_projection * vec4(p, 0.0, 1.0);
}
