#pragma once
// A model's GPU skinning programs, one per method, sized for its joint count:
// - lbs: mesh.vert with SKINNING_LBS, `uniform mat4 u_skinning[MAX_JOINTS]`, fed
//   straight from Pose::skinning; absent when the joints exceed max_skinning_joints(lbs);
// - dqs: SKINNING_DQS, `uniform vec4 u_dual_quaternions[2 * MAX_JOINTS]` (half the
//   uniforms, so twice the joints fit), fed from the pose's dual quaternion palette
//   (Pose::dual_quaternions);
// - cor: SKINNING_COR, u_skinning and `uniform vec4 u_rotations[MAX_JOINTS]` (the
//   palette's rotations), with each vertex's centre of rotation as one more
//   attribute (MeshBuffers::set_centres); absent beyond max_skinning_joints(cor).
//   All capture tf_position / tf_normal for transform feedback.
#include <optional>
#include <string>
#include <vector>

#include "core/anim/pose.hpp"
#include "core/math/dual_quaternion.hpp"
#include "core/model/model.hpp"
#include "core/skin/skinning_method.hpp"
#include "gpu/mesh_uniforms.hpp"
#include "gpu/shader_program.hpp"

namespace skinlab::gpu {

// The largest joint count the skinning uniform array can hold on the current
// context: (GL_MAX_VERTEX_UNIFORM_COMPONENTS - the shader's other uniforms) / 16
// for lbs (a mat4 per joint), / 8 for dqs (two vec4 per joint).
int max_skinning_joints(SkinningMethod method = SkinningMethod::linear_blend);

// "<model>: N joints are too many for GPU skinning: ..." naming the limit.
std::string too_many_joints(const Model& model, SkinningMethod method);

class SkinningPrograms {
 public:
  SkinningPrograms() = default;
  // Throws Error when the model has more joints than max_skinning_joints(dqs).
  explicit SkinningPrograms(const Model& model);

  bool has(SkinningMethod method) const;
  // Why the GPU cannot skin `model` in `pose` by `method`, or nothing (see
  // Renderer::skinning_refusal).
  std::optional<std::string> refusal(const Model& model, const Pose& pose, SkinningMethod method) const;
  // The program for `method` in use, with the pose's joints uploaded (nothing
  // allocated); its mesh uniforms' locations. Throws Error with refusal().
  const MeshUniformLocations& use(const Model& model, const Pose& pose, SkinningMethod method);

 private:
  int joint_count_ = 0;
  ShaderProgram lbs_;  // may be absent
  GLint lbs_matrices_ = -1;
  MeshUniformLocations lbs_uniforms_{};
  std::string lbs_too_many_joints_;  // why lbs_ is absent, or empty
  ShaderProgram dqs_;
  GLint dqs_array_ = -1;
  MeshUniformLocations dqs_uniforms_{};
  ShaderProgram cor_;  // may be absent
  GLint cor_rotations_ = -1, cor_matrices_ = -1;
  MeshUniformLocations cor_uniforms_{};
  std::string cor_too_many_joints_;
  std::vector<glm::quat> cor_palette_;  // the rotations' upload, sized once
};

}  // namespace skinlab::gpu
