#pragma once
// What every skinning method's CPU entry (skinning_method.hpp's table) is given:
// the rest points with their (joint, weight) pairs, the pose's per-joint data and
// each point's centre of rotation, whichever of them the method needs, and where
// to write. skin() (skin.hpp) fills it once per call; the inspector reads one
// vertex of it. Spans only: nothing is owned, nothing allocated.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "core/math/dual_quaternion.hpp"

namespace skinlab {

class ThreadPool;  // core/skin/thread_pool.hpp

struct SkinningInputs {
  std::span<const glm::vec3> rest_positions;
  std::span<const glm::vec3> rest_normals;           // empty (with normals) for positions only
  std::span<const std::int32_t> joints;              // kMaxInfluences per point
  std::span<const float> weights;                    // kMaxInfluences per point, summing to 1
  std::span<const glm::mat4> skinning_matrices;      // the pose's S_j (always given)
  std::span<const DualQuaternion> dual_quaternions;  // the pose's palette, where the method needs it
  std::span<const glm::vec3> centres;                // one per point, where the method needs them
  std::span<glm::vec3> positions;                    // out, sized like rest_positions
  std::span<glm::vec3> normals;                      // out, sized like rest_normals
  ThreadPool* pool = nullptr;                        // null: the calling thread only
};

// A job's spans (the jobs of linear_blend_skinning.hpp, dual_quaternion_skinning.hpp, ...)
// from the inputs: rest data and pairs in, positions and normals out.
template <class Job>
void set_spans(Job& job, const SkinningInputs& in) {
  job.rest_positions = in.rest_positions;
  job.rest_normals = in.rest_normals;
  job.joints = in.joints;
  job.weights = in.weights;
  job.positions = in.positions;
  job.normals = in.normals;
}

}  // namespace skinlab
