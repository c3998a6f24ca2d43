// Widens each line into a screen-space quad U_LINE_WIDTH pixels wide: core
// profiles need not draw lines wider than one pixel.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

in vec4 v_colour[];
uniform vec2 U_VIEWPORT_SIZE;
uniform float U_LINE_WIDTH;

out vec4 g_colour;
out float g_across;  // -1 .. 1 across the line

void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  // Keep both ends in front of the eye.
  if (a.w <= 1e-5 || b.w <= 1e-5) return;
  vec2 sa = a.xy / a.w * U_VIEWPORT_SIZE;
  vec2 sb = b.xy / b.w * U_VIEWPORT_SIZE;
  vec2 d = sb - sa;
  if (dot(d, d) < 1e-8) d = vec2(1.0, 0.0);
  vec2 n = normalize(vec2(-d.y, d.x)) * U_LINE_WIDTH / U_VIEWPORT_SIZE;
  g_colour = v_colour[0]; g_across = -1.0; gl_Position = vec4(a.xy - n * a.w, a.zw); EmitVertex();
  g_colour = v_colour[0]; g_across = 1.0;  gl_Position = vec4(a.xy + n * a.w, a.zw); EmitVertex();
  g_colour = v_colour[1]; g_across = -1.0; gl_Position = vec4(b.xy - n * b.w, b.zw); EmitVertex();
  g_colour = v_colour[1]; g_across = 1.0;  gl_Position = vec4(b.xy + n * b.w, b.zw); EmitVertex();
  EndPrimitive();
}
