#include "gpu/skinning_programs.hpp"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "core/error.hpp"
#include "core/skin/skin.hpp"
#include "gpu/shader_interface.hpp"

namespace skinlab::gpu {

namespace {

// GL_MAX_VERTEX_UNIFORM_COMPONENTS minus what mesh.vert's other uniforms take
// (two mat4 and an int, with room to spare for a driver's padding).
constexpr int kReservedUniformComponents = 64;

// What one upload of a pose's per-joint arrays reads.
struct JointData {
  int joints;
  const Pose& pose;
  std::span<const DualQuaternion> palette;  // the pose's, where the method needs it
  std::vector<glm::quat>& rotations;        // scratch, sized to the joints
};

void upload_matrices(GLint location, const JointData& d) {
  glUniformMatrix4fv(location, d.joints, GL_FALSE, glm::value_ptr(*d.pose.skinning.data()));
}

// Two vec4 per joint, real then dual, each x, y, z, w (core/math/dual_quaternion.hpp).
void upload_dual_quaternions(GLint location, const JointData& d) {
  glUniform4fv(location, 2 * d.joints, &d.palette.data()->real.x);
}

// The palette's real parts, one vec4 a joint, into the scratch sized at construction.
void upload_rotations(GLint location, const JointData& d) {
  for (std::size_t j = 0; j < d.rotations.size(); ++j) d.rotations[j] = d.palette[j].real;
  glUniform4fv(location, d.joints, &d.rotations.data()->x);
}

// The skinning arrays, one per per-joint need of SkinningNeeds (the programs'
// MethodProgram::arrays in this order).
struct JointArray {
  bool SkinningNeeds::*need;
  const char* uniform;  // shader_interface.hpp's skinning_uniform
  const char* what;     // as messages name it: "the vertex shader's matrix array"
  int components;       // uniform components a joint
  void (*upload)(GLint location, const JointData& d);
};
constexpr JointArray kJointArrays[] = {
    {&SkinningNeeds::matrices, skinning_uniform::skinning, "matrix", 16, upload_matrices},
    {&SkinningNeeds::dual_quaternions, skinning_uniform::dual_quaternions, "dual quaternion", 8,
     upload_dual_quaternions},
    {&SkinningNeeds::rotations, skinning_uniform::rotations, "quaternion", 4, upload_rotations},
};
static_assert(std::size(kJointArrays) == std::size(skinning_uniform::kAll), "one entry per skinning array");

int components_per_joint(SkinningMethod method) {
  int components = 0;
  for (const JointArray& a : kJointArrays)
    if (skinning_method_info(method).needs.*a.need) components += a.components;
  return components;
}

// The method whose arrays take the fewest components a joint (dqs): it holds the most joints.
SkinningMethod smallest_method() {
  SkinningMethod smallest = kSkinningMethods[0];
  for (const SkinningMethod m : kSkinningMethods)
    if (components_per_joint(m) < components_per_joint(smallest)) smallest = m;
  return smallest;
}

GLint max_vertex_uniform_components() {
  GLint components = 0;
  glGetIntegerv(GL_MAX_VERTEX_UNIFORM_COMPONENTS, &components);
  return components;
}

}  // namespace

int max_skinning_joints(SkinningMethod method) {
  return std::max(0, (max_vertex_uniform_components() - kReservedUniformComponents) / components_per_joint(method));
}

std::string too_many_joints(const Model& model, SkinningMethod method) {
  const SkinningNeeds& needs = skinning_method_info(method).needs;
  std::string arrays;
  for (const JointArray& a : kJointArrays)
    if (needs.*a.need) arrays += (arrays.empty() ? "" : " and ") + std::string(a.what);
  std::string message = model.name + ": " + std::to_string(model.joint_count()) +
                        " joints are too many for GPU skinning: the vertex shader's " + arrays +
                        " array holds at most " + std::to_string(max_skinning_joints(method)) +
                        " here (GL_MAX_VERTEX_UNIFORM_COMPONENTS = " + std::to_string(max_vertex_uniform_components()) +
                        ", " + std::to_string(components_per_joint(method)) + " per joint)";
  // A method that blends the matrices alone (lbs) takes any pose: the smallest
  // arrays' method may draw the model where it cannot, as the CPU can.
  const SkinningMethod smallest = smallest_method();
  if (!needs.palette() && model.joint_count() <= max_skinning_joints(smallest))
    message += "; --method " + std::string(skinning_method_name(smallest)) + " (" +
               std::to_string(components_per_joint(smallest)) + " per joint) or --skinning cpu can draw it";
  return message;
}

SkinningPrograms::SkinningPrograms(const Model& model) : joint_count_(model.joint_count()) {
  // Beyond the smallest arrays' limit no GPU program fits.
  const SkinningMethod smallest = smallest_method();
  if (joint_count_ > max_skinning_joints(smallest)) throw Error(too_many_joints(model, smallest));
  for (const SkinningMethod method : kSkinningMethods) {
    MethodProgram& p = programs_[method];
    p.available = joint_count_ <= max_skinning_joints(method);
    if (!p.available) p.too_many_joints = too_many_joints(model, method);
    else if (skinning_method_info(method).needs.rotations) rotations_.resize(static_cast<std::size_t>(joint_count_));
  }
}

bool SkinningPrograms::has(SkinningMethod method) const { return programs_[method].available; }

bool SkinningPrograms::built(SkinningMethod method) const { return programs_[method].program.valid(); }

void SkinningPrograms::build(SkinningMethod method) {
  MethodProgram& p = programs_[method];
  if (!p.available || p.program.valid()) return;
  ShaderProgram program = mesh_program(method, joint_count_);
  for (std::size_t i = 0; i < std::size(kJointArrays); ++i) {
    const JointArray& a = kJointArrays[i];
    if (!(skinning_method_info(method).needs.*a.need)) continue;
    p.arrays[i] = program.uniform((std::string(a.uniform) + "[0]").c_str());
    if (p.arrays[i] < 0) throw Error(program.label() + ": no " + a.uniform + " uniform");
  }
  p.uniforms = locate_mesh_uniforms(program);
  p.program = std::move(program);
}

std::optional<std::string> SkinningPrograms::refusal(const Model& model, const Pose& pose,
                                                     SkinningMethod method) const {
  const MethodProgram& p = programs_[method];
  if (!p.available) return p.too_many_joints;
  return method_refusal(model, pose, method);
}

const MeshUniformLocations& SkinningPrograms::use(const Model& model, const Pose& pose, SkinningMethod method) {
  if (auto why = refusal(model, pose, method)) throw Error(*why);
  build(method);
  MethodProgram& p = programs_[method];
  p.program.use();
  const SkinningNeeds& needs = skinning_method_info(method).needs;
  // The pose's own palette, for a method that blends it.
  const std::span<const DualQuaternion> palette =
      needs.palette() ? dual_quaternion_palette(model, pose) : std::span<const DualQuaternion>();
  const JointData data{joint_count_, pose, palette, rotations_};
  for (std::size_t i = 0; i < std::size(kJointArrays); ++i)
    if (needs.*kJointArrays[i].need) kJointArrays[i].upload(p.arrays[i], data);
  return p.uniforms;
}

}  // namespace skinlab::gpu
