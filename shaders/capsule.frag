#version 330 core
// A capsule ray cast in its shape frame (exact silhouettes at any size, from a box of a dozen
// triangles: impostor.vert): radius r around the segment from (0, 0, -l) to (0, 0, l).
#include "lighting.glsl"
#include "impostor.glsl"

void main() {
  vec3 ro, rd;
  pixel_ray(ro, rd);
  float r = v_kind.x, l = v_kind.z;
  // the segment's point nearest the ray's line: the nearest points of the two lines, the
  // segment's clamped to its ends (the distance is convex along the segment)
  float denom = 1.0 - rd.z * rd.z;
  float s = denom > 1e-8 ? (ro.z - rd.z * dot(rd, ro)) / denom : ro.z;
  vec3 q = vec3(0.0, 0.0, clamp(s, -l, l));
  float along = dot(q - ro, rd);
  vec3 nearest = ro + along * rd;
  float gap = length(nearest - q) - r;
  discard_if_off(gap, along);
  // the first hit: the side of the tube if the ray meets it within the segment, else the nearer
  // of the two end spheres
  vec2 o = ro.xy, d = rd.xy;
  float a = dot(d, d), b = dot(o, d), c = dot(o, o) - r * r;
  float h = b * b - a * c;
  float t = -1.0;
  if (h >= 0.0 && a > 1e-12) {
    float side = (-b - sqrt(h)) / a;
    if (abs(ro.z + side * rd.z) <= l) t = side;
  }
  if (t < 0.0) {
    for (int e = 0; e < 2; ++e) {
      vec3 oc = ro - vec3(0.0, 0.0, e == 0 ? -l : l);
      float bb = dot(rd, oc), cc = dot(oc, oc) - r * r, hh = bb * bb - cc;
      if (hh >= 0.0) {
        float ts = -bb - sqrt(hh);
        if (ts > 0.0 && (t < 0.0 || ts < t)) t = ts;
      }
    }
  }
  vec3 p, n;
  if (t > 0.0) {
    p = ro + t * rd;
    n = normalize(p - vec3(0.0, 0.0, clamp(p.z, -l, l)));
  } else {  // within half a pixel of the edge: the surface point nearest the ray
    n = normalize(nearest - q);
    p = q + r * n;
  }
  finish(p, n, gap, along);
}
