// Q28: linear blend skinning on the GPU, p = sum_i w_i S_{j_i} p0, with the
// skinning matrices S_j = T_j B_j^-1 as a uniform array and each vertex's six
// (joint, weight) pairs as attributes.
//
// --- the inputs, declared before this file (lab/host/lab_shader.cpp writes them
// --- from the project's shader interface; MAX_JOINTS is the joint count):
// layout(location = 0) in vec3 a_position;  // p0, the rest position
// layout(location = 1) in vec3 a_normal;  // the rest normal
// layout(location = 3) in ivec4 a_joints_a;  // the joints of influences 0-3
// layout(location = 4) in ivec2 a_joints_b;  // of influences 4-5
// layout(location = 5) in vec4 a_weights_a;  // the weights of influences 0-3
// layout(location = 6) in vec2 a_weights_b;  // of influences 4-5
// uniform mat4 u_skinning[MAX_JOINTS];  // S_j = T_j B_j^-1
// uniform mat4 u_placement;  // model to world
// uniform mat4 u_view_projection;  // world to clip
// out vec3 tf_position;  // write: the skinned position, model space
// out vec3 tf_normal;  // write: the skinned unit normal
// ---

void main() {
  int joints[6] = int[6](a_joints_a.x, a_joints_a.y, a_joints_a.z, a_joints_a.w, a_joints_b.x, a_joints_b.y);
  float weights[6] = float[6](a_weights_a.x, a_weights_a.y, a_weights_a.z, a_weights_a.w, a_weights_b.x, a_weights_b.y);

  // The blended matrix sum_i w_i S_{j_i}, applied to the point (w = 1) and to the normal.
  mat4 blended = mat4(0.0);
  for (int i = 0; i < 6; ++i) blended += weights[i] * u_skinning[joints[i]];
  vec4 position = blended * vec4(a_position, 1.0);

  tf_position = position.xyz;
  tf_normal = normalize(mat3(blended) * a_normal);
  gl_Position = u_view_projection * u_placement * position;
}
