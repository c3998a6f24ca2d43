#pragma once
// The runtime pipeline from a clip to skinning matrices, in buffers sized once:
//   sample (local frames) -> local_to_global (T_j) -> S_j = T_j B_j^-1.
#include <vector>

#include "core/math/dual_quaternion.hpp"
#include "core/model/model.hpp"

namespace skinlab {

struct Pose {
  std::vector<RigidFrame> local;
  std::vector<RigidFrame> global;        // T_j (for a scaled model: its rotation and position)
  std::vector<glm::mat4> skinning;       // S_j = T_j B_j^-1
  std::vector<glm::vec3> scale;          // local scales, used when the model has_scale
  std::vector<glm::mat4> global_matrix;  // T_j with scale, used when the model has_scale
  // S_j as dual quaternions (with their uniform scale), computed once per pose by
  // finish_pose / evaluate_bind_pose; valid only where the model in this pose can
  // be dual-quaternion skinned (dual_quaternion_skinnable).
  std::vector<DualQuaternion> dual_quaternions;
  bool dual_quaternions_valid = false;

  void resize(int joint_count);
  // Whether dual_quaternions is a palette for every joint: valid and sized like skinning.
  bool has_dual_quaternion_palette() const {
    return dual_quaternions_valid && dual_quaternions.size() == skinning.size();
  }
};

// The model's clip `clip` at `frame`. Allocates nothing once `pose` has the
// model's joint count.
void evaluate_pose(const Model& model, int clip, double frame, ClipEnd end, Pose& pose);

// The bind pose: global = B_j, skinning = identity.
void evaluate_bind_pose(const Model& model, Pose& pose);

// Global frames from the local ones already in `pose`, then the skinning matrices
// and their dual quaternions.
void finish_pose(const Model& model, Pose& pose);

}  // namespace skinlab
