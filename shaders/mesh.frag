// Surface shading for every mesh pass: lit (clay or texture), weight colours,
// one joint's heat map, or a flat colour (wireframe, bind ghost).

in vec3 v_world_position;
in vec3 v_world_normal;
in vec2 v_uv;
in vec3 v_weight_colour;
in float v_heat;

uniform int U_COLOURING;  // COLOURING_SHADED, _WEIGHTS, _HEATMAP, _FLAT (U_FLAT_COLOUR) or _GIVEN
uniform int U_TEXTURED;
uniform sampler2D U_TEXTURE;
uniform vec4 U_FLAT_COLOUR;
uniform vec3 U_BASE_COLOUR;   // the material's colour, drawn where it has no texture (shown)
uniform vec3 U_TEXTURE_TINT;  // what its texture is multiplied by
uniform vec3 U_EYE;
uniform vec3 U_LIGHT_DIRECTION;  // towards the light, unit length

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
  if (U_COLOURING == COLOURING_FLAT) {
    frag_colour = U_FLAT_COLOUR;
    return;
  }
  vec3 view = normalize(U_EYE - v_world_position);
  vec3 n = normalize(v_world_normal);
  // Two-sided: the inside of an open tube is lit as seen.
  if (dot(n, view) < 0.0) n = -n;

  vec3 base;
  if (U_COLOURING == COLOURING_WEIGHTS || U_COLOURING == COLOURING_GIVEN) base = v_weight_colour;
  else if (U_COLOURING == COLOURING_HEATMAP) base = heat_colour(v_heat);
  else if (U_TEXTURED == 1) base = texture(U_TEXTURE, v_uv).rgb * U_TEXTURE_TINT;
  else base = U_BASE_COLOUR;

  float key = max(dot(n, U_LIGHT_DIRECTION), 0.0);
  float fill = max(dot(n, normalize(vec3(-U_LIGHT_DIRECTION.x, 0.3, -U_LIGHT_DIRECTION.z))), 0.0);
  float sky = 0.5 + 0.5 * n.y;
  vec3 halfway = normalize(U_LIGHT_DIRECTION + view);
  float specular = pow(max(dot(n, halfway), 0.0), 40.0) * 0.18;
  vec3 lit = base * (0.22 + 0.12 * sky + 0.70 * key + 0.18 * fill) + vec3(specular);
  frag_colour = vec4(lit, 1.0);
}
