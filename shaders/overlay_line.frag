// Bones and axes: the line's colour with a dark rim, so it reads over any surface.
in vec4 g_colour;
in float g_across;

out vec4 frag_colour;

void main() {
  float rim = smoothstep(0.55, 0.85, abs(g_across));
  frag_colour = vec4(mix(g_colour.rgb, g_colour.rgb * 0.2, rim), g_colour.a);
}
