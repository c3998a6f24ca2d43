#pragma once
// CPU linear blend skinning, the reference every other path is held to:
//   p = sum_j w_j S_j p0,   S_j = T_j B_j^-1
// with T_j the animated global frame and B_j the bind-pose global frame.
// Normals go through the blended matrix's linear part and are renormalized.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "core/math/rigid_frame.hpp"

namespace skinlab {

// out[j] = to_mat4(global[j]) * inverse_bind[j]. Allocates nothing.
void skinning_matrices(std::span<const RigidFrame> global, std::span<const glm::mat4> inverse_bind,
                       std::span<glm::mat4> out);

// A skinning job in the manner of ozz-animation: plain input spans, validate(), run().
// Each vertex has kMaxInfluences (joint, weight) pairs. Normals are optional
// (leave both normal spans empty). run() allocates nothing.
struct LinearBlendSkinningJob {
  std::span<const glm::vec3> rest_positions;
  std::span<const glm::vec3> rest_normals;
  std::span<const std::int32_t> joints;  // kMaxInfluences per vertex
  std::span<const float> weights;        // kMaxInfluences per vertex, summing to 1
  std::span<const glm::mat4> skinning_matrices;
  std::span<glm::vec3> positions;
  std::span<glm::vec3> normals;

  // Sizes agree and every joint index is inside skinning_matrices.
  bool validate() const;
  // Returns false (and writes nothing) when validate() fails.
  bool run() const;
};

}  // namespace skinlab
