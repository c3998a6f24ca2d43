#pragma once
// CPU skinning with optimized centres of rotation (Le and Hodgins 2016), beside
// linear blend and dual quaternion skinning: each vertex i, with its centre p*_i
// (centres_of_rotation.hpp, computed once from the rest mesh and weights),
//   q_i = normalize(sum_j s_j w_ij q_j)   (s_j = -1 for a q_j in the other
//                                           hemisphere from the most-weighted
//                                           joint's, as for DQS),
//   p   = R(q_i) (p0 - p*_i) + sum_j w_ij S_j p*_i,
//   n   = R(q_i) n0.
// The rotation is blended as a quaternion (no candy wrapper at twists), the
// centre travels by linear blend skinning, which carries no bulge at bends.
// A joint's uniform scale is blended linearly beside the rotations, as DQS does:
// p = (sum_j w_ij s_j) R(q_i) (p0 - p*_i) + sum_j w_ij S_j p*_i; non-uniform
// scale is refused (centres_of_rotation_refusal).
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/anim/pose.hpp"
#include "core/math/dual_quaternion.hpp"
#include "core/model/model.hpp"

namespace skinlab {

// One vertex's blended rotation (unit) and scale: kMaxInfluences (joint, weight)
// pairs, the rotations taken from the real parts of `dual_quaternions` (with
// their scale as their size, core's with_scale).
glm::quat blend_rotations(const std::int32_t* joints, const float* weights,
                          std::span<const DualQuaternion> dual_quaternions, float& scale);

// The skinned position and normal of one vertex: rest position p0, normal n0,
// centre c.
glm::vec3 centre_of_rotation_point(const std::int32_t* joints, const float* weights, const glm::vec3& p0,
                                   const glm::vec3& c, std::span<const DualQuaternion> dual_quaternions,
                                   std::span<const glm::mat4> skinning_matrices, glm::quat& rotation);

// A skinning job in the manner of the others (skinning_spans.hpp): the rest data,
// one centre per vertex, the pose's dual quaternion palette (for the rotations)
// and its skinning matrices S_j. Normals optional. run() allocates nothing.
struct CentresOfRotationSkinningJob {
  std::span<const glm::vec3> rest_positions;
  std::span<const glm::vec3> rest_normals;
  std::span<const std::int32_t> joints;
  std::span<const float> weights;
  std::span<const glm::vec3> centres;
  std::span<const DualQuaternion> dual_quaternions;
  std::span<const glm::mat4> skinning_matrices;
  std::span<glm::vec3> positions;
  std::span<glm::vec3> normals;

  bool validate() const;
  bool run() const;
};

// Why `model` in `pose` cannot be skinned with centres of rotation, or nothing:
// dual_quaternion_refusal's conditions (the rotations come from the same
// palette), worded for this method.
std::optional<std::string> centres_of_rotation_refusal(const Model& model, const Pose& pose);

}  // namespace skinlab
