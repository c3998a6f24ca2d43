// A square on y = U_HEIGHT, from gl_VertexID alone (no vertex buffer).
uniform mat4 U_VIEW_PROJECTION;
uniform float U_HEIGHT;
uniform vec2 U_CENTER;
uniform float U_HALF_SIZE;

out vec3 v_world_position;

void main() {
  const vec2 corners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(1.0, 1.0));
  vec2 xz = U_CENTER + U_HALF_SIZE * corners[gl_VertexID];
  v_world_position = vec3(xz.x, U_HEIGHT, xz.y);
  gl_Position = U_VIEW_PROJECTION * vec4(v_world_position, 1.0);
}
