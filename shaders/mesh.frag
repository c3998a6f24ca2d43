// Surface shading for every mesh pass: lit (clay or texture), weight colours,
// one joint's heat map, or a flat colour (wireframe, bind ghost).

in vec3 v_world_position;
in vec3 v_world_normal;
in vec2 v_uv;
in vec3 v_weight_colour;
in float v_heat;

uniform int u_colouring;  // COLOURING_SHADED, _WEIGHTS, _HEATMAP, or _FLAT (u_flat_colour)
uniform int u_textured;
uniform sampler2D u_texture;
uniform vec4 u_flat_colour;
uniform vec3 u_base_colour;   // the material's colour, drawn where it has no texture (shown)
uniform vec3 u_texture_tint;  // what its texture is multiplied by
uniform vec3 u_eye;
uniform vec3 u_light_direction;  // towards the light, unit length

out vec4 frag_colour;

// Same ramp as gpu/palette.cpp heat_colour().
vec3 heat_colour(float w) {
  const vec3 c0 = vec3(0.05, 0.08, 0.40);
  const vec3 c1 = vec3(0.10, 0.45, 0.90);
  const vec3 c2 = vec3(0.20, 0.80, 0.30);
  const vec3 c3 = vec3(0.95, 0.85, 0.20);
  const vec3 c4 = vec3(0.85, 0.10, 0.10);
  float t = clamp(w, 0.0, 1.0) * 4.0;
  if (t < 1.0) return mix(c0, c1, t);
  if (t < 2.0) return mix(c1, c2, t - 1.0);
  if (t < 3.0) return mix(c2, c3, t - 2.0);
  return mix(c3, c4, t - 3.0);
}

void main() {
  if (u_colouring == COLOURING_FLAT) {
    frag_colour = u_flat_colour;
    return;
  }
  vec3 view = normalize(u_eye - v_world_position);
  vec3 n = normalize(v_world_normal);
  // Two-sided: the inside of an open tube is lit as seen.
  if (dot(n, view) < 0.0) n = -n;

  vec3 base;
  if (u_colouring == COLOURING_WEIGHTS) base = v_weight_colour;
  else if (u_colouring == COLOURING_HEATMAP) base = heat_colour(v_heat);
  else if (u_textured == 1) base = texture(u_texture, v_uv).rgb * u_texture_tint;
  else base = u_base_colour;

  float key = max(dot(n, u_light_direction), 0.0);
  float fill = max(dot(n, normalize(vec3(-u_light_direction.x, 0.3, -u_light_direction.z))), 0.0);
  float sky = 0.5 + 0.5 * n.y;
  vec3 halfway = normalize(u_light_direction + view);
  float specular = pow(max(dot(n, halfway), 0.0), 40.0) * 0.18;
  vec3 lit = base * (0.22 + 0.12 * sky + 0.70 * key + 0.18 * fill) + vec3(specular);
  frag_colour = vec4(lit, 1.0);
}
