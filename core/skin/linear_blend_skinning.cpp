#include "core/skin/linear_blend_skinning.hpp"

#include <cassert>

#include "core/skin/skinning_spans.hpp"

namespace skinlab {

void skinning_matrices(std::span<const RigidFrame> global, std::span<const glm::mat4> inverse_bind,
                       std::span<glm::mat4> out) {
  assert(global.size() == inverse_bind.size() && global.size() == out.size());
  for (std::size_t j = 0; j < global.size(); ++j) out[j] = to_mat4(global[j]) * inverse_bind[j];
}

bool LinearBlendSkinningJob::validate() const { return skinning_job_valid(*this, skinning_matrices.size()); }

bool LinearBlendSkinningJob::run() const {
  const bool with_normals = !normals.empty();
  return run_per_vertex(*this, [&](std::size_t v, const std::int32_t* joint, const float* weight) {
    const glm::mat4 blended = blend_skinning_matrix(joint, weight, skinning_matrices);
    positions[v] = glm::vec3(blended * glm::vec4(rest_positions[v], 1.0f));
    if (with_normals) {
      const glm::vec3 n3 = glm::mat3(blended) * rest_normals[v];
      const float len = glm::length(n3);
      normals[v] = len > 0.0f ? n3 / len : rest_normals[v];
    }
  });
}

void skin_linear_blend(const Model& model, const Pose& pose, std::vector<glm::vec3>& positions,
                       std::vector<glm::vec3>& normals) {
  positions.resize(model.mesh.vertex_count());
  normals.resize(model.mesh.vertex_count());
  LinearBlendSkinningJob job;
  set_mesh_spans(job, model, positions, normals);
  job.skinning_matrices = pose.skinning;
  job.run();
}

}  // namespace skinlab
