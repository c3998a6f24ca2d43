#include "gpu/skinning_programs.hpp"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "core/error.hpp"
#include "core/skin/centres_of_rotation_skinning.hpp"
#include "core/skin/dual_quaternion_skinning.hpp"
#include "core/skin/skin.hpp"

namespace skinlab::gpu {

namespace {

// GL_MAX_VERTEX_UNIFORM_COMPONENTS minus what mesh.vert's other uniforms take
// (two mat4 and an int, with room to spare for a driver's padding).
constexpr int kReservedUniformComponents = 64;

int components_per_joint(SkinningMethod method) {
  switch (method) {
    case SkinningMethod::linear_blend: return 16;
    case SkinningMethod::dual_quaternion: return 8;
    case SkinningMethod::centres_of_rotation: return 20;  // a mat4 and a quaternion
  }
  return 16;
}

GLint max_vertex_uniform_components() {
  GLint components = 0;
  glGetIntegerv(GL_MAX_VERTEX_UNIFORM_COMPONENTS, &components);
  return components;
}

// A skinning program and the location of its joint array; throws when it has none.
ShaderProgram skinning_program(const char* define, int joints, const char* array, GLint& array_location,
                               MeshUniformLocations& uniforms) {
  ShaderProgram program = mesh_program(define, joints);
  array_location = program.uniform((std::string(array) + "[0]").c_str());
  uniforms = locate_mesh_uniforms(program);
  if (array_location < 0) throw Error(program.label() + ": no " + array + " uniform");
  return program;
}

}  // namespace

int max_skinning_joints(SkinningMethod method) {
  return std::max(0, (max_vertex_uniform_components() - kReservedUniformComponents) / components_per_joint(method));
}

std::string too_many_joints(const Model& model, SkinningMethod method) {
  const bool dqs = method == SkinningMethod::dual_quaternion;
  const bool cor = method == SkinningMethod::centres_of_rotation;
  std::string message = model.name + ": " + std::to_string(model.joint_count()) +
                        " joints are too many for GPU skinning: the vertex shader's " +
                        (dqs ? "dual quaternion" : cor ? "matrix and quaternion" : "matrix") + " array holds at most " +
                        std::to_string(max_skinning_joints(method)) + " here (GL_MAX_VERTEX_UNIFORM_COMPONENTS = " +
                        std::to_string(max_vertex_uniform_components()) + ", " +
                        std::to_string(components_per_joint(method)) + " per joint)";
  if (!dqs && !cor && model.joint_count() <= max_skinning_joints(SkinningMethod::dual_quaternion))
    message += "; --method dqs (8 per joint) or --skinning cpu can draw it";
  return message;
}

SkinningPrograms::SkinningPrograms(const Model& model) : joint_count_(model.joint_count()) {
  // The dual quaternion array is the smaller: beyond its limit no GPU program fits.
  if (joint_count_ > max_skinning_joints(SkinningMethod::dual_quaternion))
    throw Error(too_many_joints(model, SkinningMethod::dual_quaternion));
  lbs_.define = "SKINNING_LBS";
  lbs_.array = kSkinningMatricesUniform;
  lbs_.available = joint_count_ <= max_skinning_joints(SkinningMethod::linear_blend);
  if (!lbs_.available) lbs_too_many_joints_ = too_many_joints(model, SkinningMethod::linear_blend);
  dqs_.define = "SKINNING_DQS";
  dqs_.array = kDualQuaternionsUniform;
  dqs_.available = true;
  cor_.define = "SKINNING_COR";
  cor_.array = kRotationsUniform;
  cor_.available = joint_count_ <= max_skinning_joints(SkinningMethod::centres_of_rotation);
  if (cor_.available) cor_palette_.resize(static_cast<std::size_t>(joint_count_));
  else cor_too_many_joints_ = too_many_joints(model, SkinningMethod::centres_of_rotation);
}

SkinningPrograms::MethodProgram& SkinningPrograms::of(SkinningMethod method) {
  switch (method) {
    case SkinningMethod::dual_quaternion: return dqs_;
    case SkinningMethod::centres_of_rotation: return cor_;
    case SkinningMethod::linear_blend: break;
  }
  return lbs_;
}

const SkinningPrograms::MethodProgram& SkinningPrograms::of(SkinningMethod method) const {
  return const_cast<SkinningPrograms*>(this)->of(method);
}

bool SkinningPrograms::has(SkinningMethod method) const { return of(method).available; }

bool SkinningPrograms::built(SkinningMethod method) const { return of(method).program.valid(); }

void SkinningPrograms::build(SkinningMethod method) {
  MethodProgram& p = of(method);
  if (!p.available || p.program.valid()) return;
  p.program = skinning_program(p.define, joint_count_, p.array, p.array_location, p.uniforms);
  // CoR reads the skinning matrices too (for the centre's linear blend).
  if (method == SkinningMethod::centres_of_rotation)
    cor_matrices_ = p.program.uniform((std::string(kSkinningMatricesUniform) + "[0]").c_str());
}

std::optional<std::string> SkinningPrograms::refusal(const Model& model, const Pose& pose,
                                                     SkinningMethod method) const {
  if (method == SkinningMethod::dual_quaternion) return dual_quaternion_refusal(model, pose);
  if (method == SkinningMethod::centres_of_rotation) {
    if (!cor_.available) return cor_too_many_joints_;
    return centres_of_rotation_refusal(model, pose);
  }
  if (!lbs_.available) return lbs_too_many_joints_;
  return std::nullopt;
}

const MeshUniformLocations& SkinningPrograms::use(const Model& model, const Pose& pose, SkinningMethod method) {
  if (auto why = refusal(model, pose, method)) throw Error(*why);
  build(method);
  MethodProgram& p = of(method);
  p.program.use();
  if (method == SkinningMethod::dual_quaternion) {
    const std::span<const DualQuaternion> palette = dual_quaternion_palette(model, pose);  // the pose's own
    // Two vec4 per joint, real then dual, each x, y, z, w (core/math/dual_quaternion.hpp).
    glUniform4fv(p.array_location, 2 * joint_count_, &palette[0].real.x);
  } else if (method == SkinningMethod::centres_of_rotation) {
    // The rotations: the palette's real parts, one vec4 a joint, into the array sized at construction.
    const std::span<const DualQuaternion> palette = dual_quaternion_palette(model, pose);
    for (std::size_t j = 0; j < cor_palette_.size(); ++j) cor_palette_[j] = palette[j].real;
    glUniform4fv(p.array_location, joint_count_, &cor_palette_[0].x);
    glUniformMatrix4fv(cor_matrices_, joint_count_, GL_FALSE, glm::value_ptr(pose.skinning[0]));
  } else {
    glUniformMatrix4fv(p.array_location, joint_count_, GL_FALSE, glm::value_ptr(pose.skinning[0]));
  }
  return p.uniforms;
}

}  // namespace skinlab::gpu
