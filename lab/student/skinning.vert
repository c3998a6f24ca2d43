// Q28: linear blend skinning on the GPU. Write p = sum_i w_i S_{j_i} p0 for the
// vertex's six (joint, weight) pairs, with S_j the skinning matrices, then remove
// the #define below: while it is there, the grader reports Q28 "not started".
#define LAB_NOT_STARTED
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
  // Not skinned yet: the rest position and normal.
  tf_position = a_position;
  tf_normal = a_normal;
  gl_Position = u_view_projection * u_placement * vec4(a_position, 1.0);
}
