#version 330 core
// The character's shadows as a factor the floor's colour is multiplied by: the shadow map's (the
// mean of its four channels, one per light direction, bilinear) and a soft contact shadow under
// the character; both fade out with the floor toward its edge (as floor.frag fades).
in vec2 v_floor;

uniform vec2 u_floor_center;     // world xy of the floor's centre
uniform float u_floor_half_size;  // metres
uniform vec2 u_center;           // world xy under the character
uniform vec2 u_blob_radius;      // metres, per axis
uniform float u_blob_strength;
uniform sampler2D u_shadow_map;
uniform vec2 u_map_origin;  // world xy of the map's corner (texture coordinate 0, 0)
uniform float u_map_size;   // metres the map spans on each side
uniform float u_shadow_opacity;

out vec4 frag_color;

void main() {
  vec2 p = v_floor;
  vec2 b = (p - u_center) / u_blob_radius;
  float shadow = dot(texture(u_shadow_map, (p - u_map_origin) / u_map_size), vec4(0.25));
  float factor = (1.0 - u_blob_strength * exp(-2.5 * dot(b, b))) * (1.0 - u_shadow_opacity * shadow);
  float fade = smoothstep(0.55, 1.0, length(p - u_floor_center) / u_floor_half_size);
  frag_color = vec4(vec3(mix(factor, 1.0, fade)), 1.0);
}
