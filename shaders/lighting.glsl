// The characters' lighting, shared by mesh.frag, skin.frag and impostor.frag (each includes it):
// Blinn-Phong with soft touches, in linear light: hemisphere ambient (sky above, ground bounce
// below), a wrapped-diffuse key light with a broad specular, a cool fill light, a faint rim; the
// link under the cursor lifted toward white; then back to sRGB.
uniform vec3 u_eye;       // world
uniform vec3 u_key_dir;   // unit, world, toward the key light
uniform vec3 u_fill_dir;  // unit, world, toward the fill light

const vec3 kSky = vec3(0.34, 0.37, 0.42);
const vec3 kGround = vec3(0.09, 0.08, 0.075);
const vec3 kKey = vec3(1.0, 0.96, 0.90);
const vec3 kFill = vec3(0.35, 0.42, 0.55);
const float kWrap = 0.3;        // diffuse wrap: softens the terminator
// Blinn-Phong exponent: 40 (power40)
const float kSpecular = 0.22;
const float kRim = 0.12;

// x^40 by squaring (pow is an exp2 and a log2 per pixel on a software rasteriser).
float power40(float x) {
  float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;
  return x16 * x16 * x8;
}

// c^(1/2.2) for c in [0, 1], within 0.53/255 (least squares on square roots, which are cheap
// where pow is not).
vec3 to_srgb(vec3 c) {
  vec3 r2 = sqrt(c), r4 = sqrt(r2), r8 = sqrt(r4);
  return 0.8621815 * r2 + 0.2208881 * r4 - 0.0576061 * r8 - 0.0255868 * c;
}

// The sRGB colour of a surface point at `world` with unit normal n, linear albedo and highlight
// (0..1).
vec3 shade(vec3 world, vec3 n, vec3 albedo, float highlight) {
  vec3 v = normalize(u_eye - world);
  vec3 ambient = mix(kGround, kSky, 0.5 + 0.5 * n.z);
  float key = max((dot(n, u_key_dir) + kWrap) / (1.0 + kWrap), 0.0);
  float fill = max(dot(n, u_fill_dir), 0.0);
  vec3 h = normalize(u_key_dir + v);
  float spec = kSpecular * power40(max(dot(n, h), 0.0)) * step(0.0, dot(n, u_key_dir));
  float facing = 1.0 - max(dot(n, v), 0.0);
  float rim = kRim * facing * facing * facing;

  vec3 c = albedo * (ambient + kKey * key + kFill * fill) + vec3(spec) + rim * kSky;
  c = mix(c, vec3(1.0), 0.22 * highlight);
  return to_srgb(clamp(c, 0.0, 1.0));
}
