// The character's shadows as a factor the floor's colour is multiplied by, shared by
// floor_shadow.frag and floor_shadow_fade.frag (each includes it): the shadow map's (the mean of
// its four channels, one per light direction, bilinear) and a soft contact shadow under the
// character.
in vec2 v_map;
in vec2 v_blob;

uniform float u_blob_strength;
uniform sampler2D u_shadow_map;
uniform float u_shadow_opacity;

float shadow_factor() {
  float shadow = dot(texture(u_shadow_map, v_map), vec4(0.25));
  return (1.0 - u_blob_strength * exp2(-dot(v_blob, v_blob))) * (1.0 - u_shadow_opacity * shadow);
}
