#version 330 core
// An ellipsoid (or sphere) ray cast in its shape frame (exact silhouettes at any size, from a box
// of a dozen triangles: impostor.vert): semi-axes k, the unit sphere in coordinates divided by k.
#include "lighting.glsl"
#include "impostor.glsl"

void main() {
  vec3 ro, rd;
  pixel_ray(ro, rd);
  vec3 k = v_kind.xyz;
  vec3 o = ro / k, d = rd / k;
  float a = dot(d, d), b = dot(o, d), c = dot(o, o) - 1.0;
  float along = -b / a;
  vec3 nearest = o + along * d;
  float reach = length(nearest);
  vec3 toward = nearest / max(reach, 1e-12);
  float gap = (reach - 1.0) * length(k * toward);  // approximately, in metres
  discard_if_off(gap, along);
  float h = b * b - a * c;
  // the first hit, or within half a pixel of the edge the surface point nearest the ray
  vec3 p = h >= 0.0 ? ro + ((-b - sqrt(h)) / a) * rd : k * toward;
  finish(p, normalize(p / (k * k)), gap, along);
}
