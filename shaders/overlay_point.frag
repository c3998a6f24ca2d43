// Joints: round points with a dark rim.
in vec4 v_colour;

out vec4 frag_colour;

void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  float r = length(p);
  if (r > 1.0) discard;
  float rim = smoothstep(0.6, 0.75, r);
  frag_colour = vec4(mix(v_colour.rgb, vec3(0.05), rim), v_colour.a);
}
