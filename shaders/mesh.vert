// The mesh vertex shader, in three variants chosen by a #define at link time:
//   SKINNING_LBS: linear blend skinning, p = sum_i w_i S_{j_i} p0, with the
//     skinning matrices S_j = T_j B_j^-1 in one uniform array sized for the model
//     (MAX_JOINTS is defined to the model's joint count);
//   SKINNING_DQS: dual quaternion skinning, the same S_j as unit dual quaternions
//     (a joint's uniform scale, if any, carried as its size, |real|^2: core's
//     with_scale), two vec4 per joint (real, dual; .xyz vector part, .w scalar
//     part: the memory of core's DualQuaternion), blended as
//     core/skin/dual_quaternion_skinning.cpp does;
//   SKINNING_COR: skinning with optimized centres of rotation (Le and Hodgins
//     2016), as core/skin/centres_of_rotation_skinning.cpp does: the rotations
//     (U_ROTATIONS, one vec4 per joint, a joint's uniform scale as its squared
//     length) blended as quaternions about the vertex's centre a_centre, the
//     centre moved by the blended U_SKINNING;
//   neither: the static shader, for positions already skinned on the CPU.
// All compute the weight colours, so the CPU path draws the same picture.
// Attribute locations, uniform names (U_PLACEMENT: u_placement) and other shared
// constants are #defines from gpu/shader_interface.hpp, inserted before this file
// at compile time.

layout(location = A_POSITION) in vec3 a_position;
layout(location = A_NORMAL) in vec3 a_normal;
layout(location = A_UV) in vec2 a_uv;
layout(location = A_JOINTS_A) in ivec4 a_joints_a;  // influences 0-3
layout(location = A_JOINTS_B) in ivec2 a_joints_b;  // influences 4-5
layout(location = A_WEIGHTS_A) in vec4 a_weights_a;
layout(location = A_WEIGHTS_B) in vec2 a_weights_b;
#ifdef SKINNING_COR
layout(location = A_CENTRE) in vec3 a_centre;  // the vertex's centre of rotation
#endif

uniform mat4 U_PLACEMENT;        // model to world (rigid or uniformly scaled)
uniform mat4 U_VIEW_PROJECTION;
uniform int U_HEAT_JOINT;

#if defined(SKINNING_LBS) || defined(SKINNING_COR)
uniform mat4 U_SKINNING[MAX_JOINTS];
#endif
#ifdef SKINNING_DQS
uniform vec4 U_DUAL_QUATERNIONS[2 * MAX_JOINTS];  // joint j: [2j] real, [2j + 1] dual
#endif
#ifdef SKINNING_COR
uniform vec4 U_ROTATIONS[MAX_JOINTS];
#endif
#if defined(SKINNING_DQS) || defined(SKINNING_COR)
// q v q* for a unit quaternion q.
vec3 rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }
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
  int joints[6] = int[6](a_joints_a.x, a_joints_a.y, a_joints_a.z, a_joints_a.w, a_joints_b.x, a_joints_b.y);
  float weights[6] = float[6](a_weights_a.x, a_weights_a.y, a_weights_a.z, a_weights_a.w, a_weights_b.x,
                              a_weights_b.y);

#ifdef SKINNING_LBS
  mat4 blended = weights[0] * U_SKINNING[joints[0]];
  for (int i = 1; i < 6; ++i) blended += weights[i] * U_SKINNING[joints[i]];
  vec3 position = (blended * vec4(a_position, 1.0)).xyz;
  vec3 normal = mat3(blended) * a_normal;
  float len = length(normal);
  normal = len > 0.0 ? normal / len : a_normal;
#elif defined(SKINNING_DQS)
  // Each joint's rotation flipped into the hemisphere of the most-weighted one
  // (the first of the largest weights, as on the CPU), so the blend goes the short way.
  int pivot = 0;
  for (int i = 1; i < 6; ++i)
    if (weights[i] > weights[pivot]) pivot = i;
  vec4 pivot_real = U_DUAL_QUATERNIONS[2 * joints[pivot]];
  // A joint's uniform scale s rides as the dual quaternion's size, |real|^2 = s
  // (core's with_scale; 1 for a rigid one): taken out, and blended on its own.
  vec4 real = vec4(0.0), dual = vec4(0.0);
  float scale = 0.0;
  for (int i = 0; i < 6; ++i) {
    vec4 r = U_DUAL_QUATERNIONS[2 * joints[i]];
    float s = dot(r, r);
    float unit = inversesqrt(s);
    scale += weights[i] * s;
    float w = dot(r, pivot_real) < -HEMISPHERE_TIE ? -weights[i] : weights[i];
    real += (w * unit) * r;
    dual += (w * unit) * U_DUAL_QUATERNIONS[2 * joints[i] + 1];
  }
  // Normalized: real to unit length, then dual made orthogonal to it.
  float inv = 1.0 / length(real);
  real *= inv;
  dual *= inv;
  dual -= dot(real, dual) * real;
  // t = 2 vec(dual real*).
  vec3 translation = 2.0 * (real.w * dual.xyz - dual.w * real.xyz + cross(real.xyz, dual.xyz));
  vec3 position = rotate(real, scale * a_position) + translation;
  vec3 normal = rotate(real, a_normal);
#elif defined(SKINNING_COR)
  // The rotations blended in the most-weighted joint's hemisphere (ties as in DQS),
  // the scales beside them; the centre moved by the blended matrices.
  int pivot = 0;
  for (int i = 1; i < 6; ++i)
    if (weights[i] > weights[pivot]) pivot = i;
  vec4 pivot_rotation = U_ROTATIONS[joints[pivot]];
  vec4 rotation = vec4(0.0);
  float scale = 0.0;
  mat4 blended = mat4(0.0);
  for (int i = 0; i < 6; ++i) {
    if (weights[i] == 0.0) continue;
    vec4 r = U_ROTATIONS[joints[i]];
    float s = dot(r, r);
    scale += weights[i] * s;
    float w = dot(r, pivot_rotation) < -HEMISPHERE_TIE ? -weights[i] : weights[i];
    rotation += (w * inversesqrt(s)) * r;
    blended += weights[i] * U_SKINNING[joints[i]];
  }
  rotation = normalize(rotation);
  vec3 position = scale * rotate(rotation, a_position - a_centre) + (blended * vec4(a_centre, 1.0)).xyz;
  vec3 normal = rotate(rotation, a_normal);
#else
  vec3 position = a_position;
  vec3 normal = a_normal;
#endif
  tf_position = position;
  tf_normal = normal;

  vec3 colour = vec3(0.0);
  float heat = 0.0;
  for (int i = 0; i < 6; ++i) {
    colour += weights[i] * joint_colour(joints[i]);
    if (joints[i] == U_HEAT_JOINT) heat += weights[i];
  }
  v_weight_colour = colour;
  v_heat = heat;
  v_uv = a_uv;

  vec4 world = U_PLACEMENT * vec4(position, 1.0);
  v_world_position = world.xyz;
  v_world_normal = mat3(U_PLACEMENT) * normal;
  gl_Position = U_VIEW_PROJECTION * world;
}
