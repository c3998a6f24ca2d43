// A grid that fades towards the edge of the square, over the background colour.
in vec3 v_world_position;

uniform vec2 U_CENTER;
uniform float U_HALF_SIZE;
uniform float U_CELL;
uniform vec3 U_BACKGROUND;

out vec4 frag_colour;

void main() {
  vec2 p = v_world_position.xz / U_CELL;
  vec2 width = fwidth(p);
  vec2 grid = abs(fract(p - 0.5) - 0.5) / max(width, vec2(1e-6));
  float line = 1.0 - min(min(grid.x, grid.y), 1.0);
  float r = length(v_world_position.xz - U_CENTER) / U_HALF_SIZE;
  float fade = 1.0 - smoothstep(0.45, 1.0, r);
  vec3 floor_colour = mix(U_BACKGROUND, vec3(0.36, 0.37, 0.40), 0.8);
  vec3 colour = mix(floor_colour, vec3(0.55, 0.56, 0.60), line * 0.6);
  frag_colour = vec4(mix(U_BACKGROUND, colour, fade), 1.0);
}
