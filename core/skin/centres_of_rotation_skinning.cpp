#include "core/skin/centres_of_rotation_skinning.hpp"

#include "core/model/skin_weights.hpp"
#include "core/skin/dual_quaternion_skinning.hpp"
#include "core/skin/skinning_spans.hpp"

namespace skinlab {

glm::quat blend_rotations(const std::int32_t* joints, const float* weights,
                          std::span<const DualQuaternion> dual_quaternions, float& scale) {
  int pivot = 0;
  for (int i = 1; i < kMaxInfluences; ++i)
    if (weights[i] > weights[pivot]) pivot = i;
  const glm::quat& pivot_real = dual_quaternions[static_cast<std::size_t>(joints[pivot])].real;
  glm::quat q(0.0f, 0.0f, 0.0f, 0.0f);
  scale = 0.0f;
  for (int i = 0; i < kMaxInfluences; ++i) {
    if (weights[i] == 0.0f) continue;
    const glm::quat& r = dual_quaternions[static_cast<std::size_t>(joints[i])].real;
    const float s = glm::dot(r, r);  // the joint's uniform scale (with_scale)
    scale += weights[i] * s;
    const float w = opposite_hemisphere(glm::dot(r, pivot_real)) ? -weights[i] : weights[i];
    q += (w / std::sqrt(s)) * r;
  }
  return glm::normalize(q);
}

glm::vec3 centre_of_rotation_point(const std::int32_t* joints, const float* weights, const glm::vec3& p0,
                                   const glm::vec3& c, std::span<const DualQuaternion> dual_quaternions,
                                   std::span<const glm::mat4> skinning_matrices, glm::quat& rotation) {
  float scale = 1.0f;
  rotation = blend_rotations(joints, weights, dual_quaternions, scale);
  // sum_j w_j S_j c, as linear blend skinning moves a point.
  glm::mat4 blended(0.0f);
  for (int i = 0; i < kMaxInfluences; ++i)
    if (weights[i] != 0.0f) blended += weights[i] * skinning_matrices[static_cast<std::size_t>(joints[i])];
  const glm::vec3 moved_centre(blended * glm::vec4(c, 1.0f));
  const glm::vec3 arm = p0 - c;  // exactly 0 where the centre is the vertex (LBS)
  return scale * (rotation * arm) + moved_centre;
}

bool CentresOfRotationSkinningJob::validate() const {
  return skinning_job_valid(*this, dual_quaternions.size()) && centres.size() == rest_positions.size() &&
         skinning_matrices.size() == dual_quaternions.size();
}

bool CentresOfRotationSkinningJob::run() const {
  const bool with_normals = !normals.empty();
  return run_per_vertex(*this, [&](std::size_t v, const std::int32_t* joint, const float* weight) {
    glm::quat rotation;
    positions[v] = centre_of_rotation_point(joint, weight, rest_positions[v], centres[v], dual_quaternions,
                                            skinning_matrices, rotation);
    if (with_normals) normals[v] = rotation * rest_normals[v];
  });
}

std::optional<std::string> centres_of_rotation_refusal(const Model& model, const Pose& pose) {
  return rotation_blend_refusal(model, pose, "skinning with centres of rotation");
}

}  // namespace skinlab
