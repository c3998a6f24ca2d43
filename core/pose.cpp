#include "core/pose.hpp"

#include "core/skinning.hpp"

namespace skinlab {

void Pose::resize(int joint_count) {
  const auto n = static_cast<std::size_t>(joint_count);
  local.resize(n);
  global.resize(n);
  skinning.resize(n);
}

void finish_pose(const Model& model, Pose& pose) {
  local_to_global(model.skeleton.parents, pose.local, pose.global);
  skinning_matrices(pose.global, model.inverse_bind, pose.skinning);
}

void evaluate_pose(const Model& model, int clip, double frame, ClipEnd end, Pose& pose) {
  pose.resize(model.joint_count());
  sample(model.clips[static_cast<std::size_t>(clip)], frame, end, pose.local);
  finish_pose(model, pose);
}

void evaluate_bind_pose(const Model& model, Pose& pose) {
  pose.resize(model.joint_count());
  // Local frames of the bind pose, recovered from the globals: L_j = G_p^-1 G_j.
  for (std::size_t j = 0; j < pose.local.size(); ++j) {
    const int p = model.skeleton.parents[j];
    pose.local[j] = p < 0 ? model.bind_global[j]
                          : inverse(model.bind_global[static_cast<std::size_t>(p)]) * model.bind_global[j];
  }
  pose.global = model.bind_global;
  skinning_matrices(pose.global, model.inverse_bind, pose.skinning);
}

void skin_linear_blend(const Model& model, const Pose& pose, std::vector<glm::vec3>& positions,
                       std::vector<glm::vec3>& normals) {
  positions.resize(model.mesh.vertex_count());
  normals.resize(model.mesh.vertex_count());
  LinearBlendSkinningJob job;
  job.rest_positions = model.mesh.positions;
  job.rest_normals = model.mesh.normals;
  job.joints = model.weights.joints;
  job.weights = model.weights.weights;
  job.skinning_matrices = pose.skinning;
  job.positions = positions;
  job.normals = normals;
  job.run();
}

}  // namespace skinlab
