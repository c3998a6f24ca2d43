// Skeleton overlay vertices: a world position and a colour each, for bones and
// axes (lines, widened by overlay_line.geom) and joints (points).
layout(location = A_OVERLAY_POSITION) in vec3 a_position;
layout(location = A_OVERLAY_COLOUR) in vec4 a_colour;

uniform mat4 U_VIEW_PROJECTION;
uniform float U_POINT_SIZE;

out vec4 v_colour;

void main() {
  v_colour = a_colour;
  gl_Position = U_VIEW_PROJECTION * vec4(a_position, 1.0);
  gl_PointSize = U_POINT_SIZE;
}
