#pragma once
// A model's GPU skinning programs, one per method (core/skin/skinning_method.hpp's
// rows), sized for its joint count: mesh.vert with SKINNING and MAX_JOINTS (the
// model's joint count) linked with the method's shaders/skin_*.glsl, its skin().
// What a program is fed follows from the method's needs, one uniform array per
// per-joint need (gpu/shader_interface.hpp, skinning_uniform):
// - matrices: `uniform mat4 u_skinning[MAX_JOINTS]`, straight from Pose::skinning;
// - dual_quaternions: `uniform vec4 u_dual_quaternions[2 * MAX_JOINTS]`, the
//   pose's palette (Pose::dual_quaternions): half the uniforms, twice the joints;
// - rotations: `uniform vec4 u_rotations[MAX_JOINTS]`, the palette's rotations;
// - centres: each vertex's centre of rotation as one more attribute
//   (MeshBuffers::set_centres, the renderer's).
// lbs takes the matrices, dqs the dual quaternions, cor the matrices, the
// rotations and the centres. A method's program is absent where its arrays do not
// fit the model's joints (max_skinning_joints). All capture tf_position /
// tf_normal for transform feedback.
// Each program is compiled on its first use(), not at upload: the first frame
// draws by one method, and on llvmpipe a skinning program costs tens of
// milliseconds to build. Which methods a model has a program for is known from
// its joint count alone, before any is built.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/anim/pose.hpp"
#include "core/math/dual_quaternion.hpp"
#include "core/model/model.hpp"
#include "core/skin/skinning_method.hpp"
#include "gpu/mesh_uniforms.hpp"
#include "gpu/shader_interface.hpp"
#include "gpu/shader_program.hpp"

namespace skinlab::gpu {

// The largest joint count the method's skinning arrays can hold on the current
// context: (GL_MAX_VERTEX_UNIFORM_COMPONENTS - the shader's other uniforms) / its
// components per joint (16 for lbs's mat4, 8 for dqs's two vec4, 20 for cor's mat4 and vec4).
int max_skinning_joints(SkinningMethod method = SkinningMethod::linear_blend);

// "<model>: N joints are too many for GPU skinning: ..." naming the limit.
std::string too_many_joints(const Model& model, SkinningMethod method);

class SkinningPrograms {
 public:
  SkinningPrograms() = default;
  // Throws Error when the model has more joints than any method's arrays hold
  // (max_skinning_joints(dqs), the smallest).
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
  // One method's program, its arrays' locations and its mesh uniforms.
  struct MethodProgram {
    bool available = false;                                         // the joints fit: the program can be built
    std::string too_many_joints;                                    // why it is not available, or empty
    ShaderProgram program;                                          // built on first use
    std::array<GLint, std::size(skinning_uniform::kAll)> arrays{};  // by kJointArrays (.cpp), where needed
    MeshUniformLocations uniforms{};
  };

  int joint_count_ = 0;
  PerMethod<MethodProgram> programs_;
  std::vector<glm::quat> rotations_;  // the rotations' upload, sized once (for a method that needs them)
};

}  // namespace skinlab::gpu
