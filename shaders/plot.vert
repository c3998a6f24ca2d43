// Flat coloured triangles given in pixels (y down), for headless plots (gpu/line_plot.cpp).
layout(location = A_PLOT_PIXEL) in vec2 a_pixel;
layout(location = A_PLOT_COLOUR) in vec3 a_colour;

uniform vec2 U_PLOT_SIZE;  // the target's size in pixels

out vec3 v_colour;

void main() {
  vec2 ndc = vec2(2.0 * a_pixel.x / U_PLOT_SIZE.x - 1.0, 1.0 - 2.0 * a_pixel.y / U_PLOT_SIZE.y);
  gl_Position = vec4(ndc, 0.0, 1.0);
  v_colour = a_colour;
}
