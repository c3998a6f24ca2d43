// The mesh vertex shader. With SKINNING defined it is linked with one skinning
// method's file (shaders/skin_lbs.glsl, skin_dqs.glsl, skin_cor.glsl: the row of
// core/skin/skinning_method.hpp names it), whose skin() moves the rest position
// and normal by the vertex's MAX_INFLUENCES (joint, weight) pairs, with its joint
// arrays sized for the model (MAX_JOINTS is defined to its joint count). Without
// SKINNING: the static shader, for positions already skinned on the CPU.
// All compute the weight colours, so the CPU path draws the same picture.
// Attribute locations, uniform names (U_PLACEMENT: u_placement), the influence
// count and other shared constants are #defines from gpu/shader_interface.hpp,
// inserted before this file at compile time.

layout(location = A_POSITION) in vec3 a_position;
layout(location = A_NORMAL) in vec3 a_normal;
layout(location = A_UV) in vec2 a_uv;
layout(location = A_JOINTS_A) in ivec4 a_joints_a;          // influences 0-3
layout(location = A_JOINTS_B) in JOINTS_B_TYPE a_joints_b;  // influences 4 to MAX_INFLUENCES - 1
layout(location = A_WEIGHTS_A) in vec4 a_weights_a;
layout(location = A_WEIGHTS_B) in WEIGHTS_B_TYPE a_weights_b;

uniform mat4 U_PLACEMENT;        // model to world (rigid or uniformly scaled)
uniform mat4 U_VIEW_PROJECTION;
uniform int U_HEAT_JOINT;
uniform int U_COLOURING;  // COLOURING_GIVEN: the weights' first three slots are the colour

#ifdef SKINNING
// The method's: p0 and n0 moved by the (joint, weight) pairs, the weights summing to 1.
void skin(int joints[MAX_INFLUENCES], float weights[MAX_INFLUENCES], vec3 rest_position, vec3 rest_normal,
          out vec3 position, out vec3 normal);
#endif

out vec3 v_world_position;
out vec3 v_world_normal;
out vec2 v_uv;
out vec3 v_weight_colour;  // joints' colours blended by the weights
out float v_heat;          // weight of U_HEAT_JOINT

// Captured by transform feedback: the skinned position and unit normal in model
// space, before the placement.
out vec3 tf_position;
out vec3 tf_normal;

// Same formula as gpu/palette.cpp joint_colour() (tests/gpu checks them equal).
vec3 joint_colour(int joint) {
  float h = fract(float(joint) * 0.61803398875);
  vec3 k = clamp(abs(fract(h + vec3(0.0, 2.0 / 3.0, 1.0 / 3.0)) * 6.0 - 3.0) - 1.0, 0.0, 1.0);
  return 0.95 * mix(vec3(1.0), k, 0.8);
}

void main() {
  int joints[MAX_INFLUENCES];
  float weights[MAX_INFLUENCES];
  for (int i = 0; i < 4; ++i) {
    joints[i] = a_joints_a[i];
    weights[i] = a_weights_a[i];
  }
  for (int i = 4; i < MAX_INFLUENCES; ++i) {
    joints[i] = a_joints_b[i - 4];
    weights[i] = a_weights_b[i - 4];
  }

#ifdef SKINNING
  vec3 position, normal;
  skin(joints, weights, a_position, a_normal, position, normal);
#else
  vec3 position = a_position;
  vec3 normal = a_normal;
#endif
  tf_position = position;
  tf_normal = normal;

  vec3 colour = vec3(0.0);
  float heat = 0.0;
  for (int i = 0; i < MAX_INFLUENCES; ++i) {
    colour += weights[i] * joint_colour(joints[i]);
    if (joints[i] == U_HEAT_JOINT) heat += weights[i];
  }
  v_weight_colour = U_COLOURING == COLOURING_GIVEN ? vec3(weights[0], weights[1], weights[2]) : colour;
  v_heat = heat;
  v_uv = a_uv;

  vec4 world = U_PLACEMENT * vec4(position, 1.0);
  v_world_position = world.xyz;
  v_world_normal = mat3(U_PLACEMENT) * normal;
  gl_Position = U_VIEW_PROJECTION * world;
}
