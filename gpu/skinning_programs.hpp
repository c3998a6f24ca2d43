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
// Each program is compiled on its first use(), not at upload: the first frame
// draws by one method, and on llvmpipe a skinning program costs tens of
// milliseconds to build. Which methods a model has a program for is known from
// its joint count alone, before any is built.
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
  // Whether the program for `method` has been built (by use(), or build()).
  bool built(SkinningMethod method) const;
  // Builds the program for `method` now if the model has one (has(method)) and it
  // is not built yet; throws Error when it does not compile or link.
  void build(SkinningMethod method);
  // Why the GPU cannot skin `model` in `pose` by `method`, or nothing (see
  // Renderer::skinning_refusal).
  std::optional<std::string> refusal(const Model& model, const Pose& pose, SkinningMethod method) const;
  // The program for `method` in use, with the pose's joints uploaded (nothing
  // allocated); its mesh uniforms' locations. Throws Error with refusal().
  // Builds the program on its first call.
  const MeshUniformLocations& use(const Model& model, const Pose& pose, SkinningMethod method);

 private:
  // One method's program, its joint array's location and its mesh uniforms.
  struct MethodProgram {
    const char* define = nullptr;  // SKINNING_LBS, SKINNING_DQS, SKINNING_COR
    const char* array = nullptr;   // its joint array uniform
    bool available = false;        // the joints fit: the program can be built
    ShaderProgram program;         // built on first use
    GLint array_location = -1;
    MeshUniformLocations uniforms{};
  };
  MethodProgram& of(SkinningMethod method);
  const MethodProgram& of(SkinningMethod method) const;

  int joint_count_ = 0;
  MethodProgram lbs_;                // not available past max_skinning_joints(lbs)
  std::string lbs_too_many_joints_;  // why lbs_ is not available, or empty
  MethodProgram dqs_;
  MethodProgram cor_;                // not available past max_skinning_joints(cor)
  std::string cor_too_many_joints_;
  GLint cor_matrices_ = -1;              // cor's u_skinning, beside its rotations
  std::vector<glm::quat> cor_palette_;  // the rotations' upload, sized once
};

}  // namespace skinlab::gpu
