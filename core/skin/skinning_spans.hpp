#pragma once
// The checks every skinning job (linear blend, dual quaternion, the optimized
// path) makes of its spans before it runs.
#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "core/model/model.hpp"
#include "core/model/skin_weights.hpp"

namespace skinlab {

// Outputs sized like the rest data, kMaxInfluences (joint, weight) pairs per
// vertex, and normals either given on both sides or on neither.
inline bool skinning_spans_agree(std::span<const glm::vec3> rest_positions, std::span<const glm::vec3> rest_normals,
                                 std::span<const std::int32_t> joints, std::span<const float> weights,
                                 std::span<const glm::vec3> positions, std::span<const glm::vec3> normals) {
  const std::size_t n = rest_positions.size();
  if (positions.size() != n) return false;
  if (joints.size() != n * kMaxInfluences || weights.size() != n * kMaxInfluences) return false;
  if (rest_normals.size() != normals.size()) return false;
  return rest_normals.empty() || rest_normals.size() == n;
}

// Every joint index names one of `joint_count` per-joint transforms.
inline bool joints_in_range(std::span<const std::int32_t> joints, std::size_t joint_count) {
  const auto count = static_cast<std::int64_t>(joint_count);
  for (const std::int32_t j : joints)
    if (j < 0 || j >= count) return false;
  return true;
}

// What every job checks in validate(): the spans agree and every joint index
// names one of its `palette_size` per-joint transforms.
template <class Job>
bool skinning_job_valid(const Job& job, std::size_t palette_size) {
  return skinning_spans_agree(job.rest_positions, job.rest_normals, job.joints, job.weights, job.positions,
                              job.normals) &&
         joints_in_range(job.joints, palette_size);
}

// A job's spans: rest positions, rest normals and (joint, weight) pairs in,
// `positions` and `normals` (sized like the rest data) out.
template <class Job>
void set_spans(Job& job, std::span<const glm::vec3> rest_positions, std::span<const glm::vec3> rest_normals,
               const SkinWeights& weights, std::span<glm::vec3> positions, std::span<glm::vec3> normals) {
  job.rest_positions = rest_positions;
  job.rest_normals = rest_normals;
  job.joints = weights.joints;
  job.weights = weights.weights;
  job.positions = positions;
  job.normals = normals;
}

// A job's mesh spans for the whole of `model`: its rest positions, normals and
// weights in, `positions` and `normals` (sized like the mesh) out.
template <class Job>
void set_mesh_spans(Job& job, const Model& model, std::span<glm::vec3> positions, std::span<glm::vec3> normals) {
  set_spans(job, model.mesh.positions, model.mesh.normals, model.weights, positions, normals);
}

// What the scalar jobs' run() share: nothing unless validate() passes, then
// `skin_vertex(v, joints, weights)` for every vertex v, with pointers to its
// kMaxInfluences joint indices and weights.
template <class Job, class SkinVertex>
bool run_per_vertex(const Job& job, SkinVertex&& skin_vertex) {
  if (!job.validate()) return false;
  const std::size_t n = job.rest_positions.size();
  for (std::size_t v = 0; v < n; ++v) skin_vertex(v, &job.joints[v * kMaxInfluences], &job.weights[v * kMaxInfluences]);
  return true;
}

}  // namespace skinlab
