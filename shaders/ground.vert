// A square on y = u_height, from gl_VertexID alone (no vertex buffer).
uniform mat4 u_view_projection;
uniform float u_height;
uniform vec2 u_center;
uniform float u_half_size;

out vec3 v_world_position;

void main() {
  const vec2 corners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(1.0, 1.0));
  vec2 xz = u_center + u_half_size * corners[gl_VertexID];
  v_world_position = vec3(xz.x, u_height, xz.y);
  gl_Position = u_view_projection * vec4(v_world_position, 1.0);
}
